#pragma once
// Direct bending term of the Kirchhoff-Love shell at one point (docs/developer/bending.md): a
// bending energy with its own modulus, added to a pure membrane (no thickness bending),
//   W_b = (k_b / 2) [ (1 - nu_b) db_ab db^ab + nu_b (db^a_a)^2 ],   db_ab = b_ab - b0_ab,    (B1)
// per unit reference area, indices raised with the reference metric abar^{ab}, b_ab = a_{a,b} . a_3
// the second fundamental form (Cirak & Ortiz 2001) and b0_ab the stress-free curvature: the
// reference surface's, or the isotropic spontaneous curvature b0_ab = -c0 abar_ab (B4; c0 > 0 for
// a convex surface with the outward normal: a sphere of radius 1/c0). It depends on the nodes
// only through q = (a_1, a_2, a_{1,1}, a_{1,2}, a_{2,2}), like the point energy of
// element_kernel.hpp, so it enters the same F = B^T Phi and K = B^T (dPhi/dq) B; templated on the
// scalar for the forward-mode tangent. No global indices.
#include <optional>

#include "shell/kinematics.hpp"

namespace capsflow::shell {

struct BendingLaw {
  double k_b = 0;   // bending modulus (energy units: E h a^2 x the scene's K_b)
  double nu_b = 0.5;  // bending Poisson ratio: 1/2 the incompressible shell's, 0 m^ab = k_b db^ab, 1 mean curvature only
  std::optional<double> c0;  // spontaneous curvature (1/length): b0_ab = -c0 abar_ab; unset: the reference's b_ab
};

// Reference data of one point: contravariant metric abar^{ab} and the stress-free curvature b0_ab.
struct BendingPoint {
  double w = 0;                  // quadrature weight times jbar (reference area element)
  double ai11 = 0, ai12 = 0, ai22 = 0;  // abar^{11}, abar^{12}, abar^{22}
  double b011 = 0, b012 = 0, b022 = 0;  // b0_11, b0_12, b0_22
};

template <class T>
void curvature(const MidSurface<T>& s, T& b11, T& b12, T& b22) {
  b11 = s.a_ab[0].dot(s.a3);  // b_ab = a_{a,b} . a_3
  b12 = s.a_ab[1].dot(s.a3);
  b22 = s.a_ab[2].dot(s.a3);
}

// The reference point: b0 the reference curvature (the reference surface is stress-free), or the
// isotropic -c0 abar_ab when c0 is given.
inline BendingPoint make_bending_point(const MidSurface<double>& s, double w, const std::optional<double>& c0 = {}) {
  BendingPoint p;
  p.w = w * s.j;
  const double det = s.j * s.j;
  p.ai11 = s.m22 / det;
  p.ai12 = -s.m12 / det;
  p.ai22 = s.m11 / det;
  curvature(s, p.b011, p.b012, p.b022);
  if (c0) p.b011 = -*c0 * s.m11, p.b012 = -*c0 * s.m12, p.b022 = -*c0 * s.m22;
  return p;
}

// Energy density W_b (B1) per unit reference area; adds its gradient with respect to a_a (G) and
// a_{a,b} (H: 11, 12, 22) times `scale` to G and H:
//   dW_b = m^ab db_ab,  db_ab = a_3 . da_{a,b} + a_{a,b} . P dv / j,  dv = da_1 x a_2 + a_1 x da_2.
template <class T>
T bending_point(const MidSurface<T>& s, const BendingPoint& p, const BendingLaw& law, double scale, Vec3<T> G[2],
                Vec3<T> H[3]) {
  T b11, b12, b22;
  curvature(s, b11, b12, b22);
  const T d11 = b11 - p.b011, d12 = b12 - p.b012, d22 = b22 - p.b022;
  // db^ab = abar^ac abar^bd db_cd
  const T u11 = p.ai11 * d11 + p.ai12 * d12, u12 = p.ai11 * d12 + p.ai12 * d22;  // (abar db)^1_b
  const T u21 = p.ai12 * d11 + p.ai22 * d12, u22 = p.ai12 * d12 + p.ai22 * d22;  // (abar db)^2_b
  const T up11 = u11 * p.ai11 + u12 * p.ai12, up12 = u11 * p.ai12 + u12 * p.ai22;
  const T up22 = u21 * p.ai12 + u22 * p.ai22;
  const T tr = u11 + u22;  // db^a_a
  // moments m^ab = dW_b / db_ab                                                              (B2)
  const T m11 = law.k_b * ((1 - law.nu_b) * up11 + law.nu_b * tr * p.ai11);
  const T m12 = law.k_b * ((1 - law.nu_b) * up12 + law.nu_b * tr * p.ai12);
  const T m22 = law.k_b * ((1 - law.nu_b) * up22 + law.nu_b * tr * p.ai22);
  const T W = 0.5 * (m11 * d11 + 2.0 * m12 * d12 + m22 * d22);  // W_b is quadratic in db
  const Vec3<T> r = m11 * s.a_ab[0] + 2.0 * m12 * s.a_ab[1] + m22 * s.a_ab[2];
  const Vec3<T> c = (r - s.a3 * s.a3.dot(r)) / s.j;  // P r / j
  G[0] += scale * s.a[1].cross(c);
  G[1] += scale * c.cross(s.a[0]);
  H[0] += (scale * m11) * s.a3;
  H[1] += (scale * 2.0 * m12) * s.a3;
  H[2] += (scale * m22) * s.a3;
  return W;
}

}  // namespace capsflow::shell
