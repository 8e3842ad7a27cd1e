#pragma once
// Element kernel of the Kirchhoff-Love shell: strain energy, resultants and internal force of one
// 6-node element. No global indices here. Templated on the scalar T so that the tangent is the
// exact derivative of the force by forward-mode automatic differentiation.
//
// Thickness stretch: eta = sqrt(det abar / det a), the closure (33) evaluated on the middle
// surface; its surface gradient eta_{,alpha} is neglected in g_alpha (13) (as in Cirak & Ortiz
// 2001). The through-thickness g_33 used by the law is the pointwise closure (33). The energy is
// then an explicit function of the nodal positions, and the force below is its exact gradient:
//   dE = n^a . da_a + eta m^a . da_{3,a} + (m^a . a_{3,a}) d eta        (48) with (45)-(46)
// The last term is what (64) omits when eta is held fixed (EtaMode::Frozen gives (64) exactly).
#include "shell/kinematics.hpp"
#include "shell/material.hpp"
#include "shell/reference_geometry.hpp"

namespace capsflow::shell {

enum class EtaMode {
  Closure,  // eta = eta(x) from the mid-surface closure; force = exact gradient of the energy
  Frozen    // eta held at a given value; force = eq. (64) at that eta
};

template <class T>
struct Resultants {
  T energy = T(0);   // strain energy per unit reference middle-surface area
  T eta = T(1);      // thickness stretch
  Vec3<T> n[2];      // stress resultants n^alpha            eq. (45)
  Vec3<T> m[2];      // moment resultants m^alpha            eq. (46)
};

// Energy density and resultants at one quadrature point for a given eta.
template <class T, class Law>
Resultants<T> point_resultants(const MidSurface<T>& s, const RefPoint& r, const Law& law, const T& eta) {
  Resultants<T> R;
  R.eta = eta;
  for (int a = 0; a < 2; ++a) R.n[a].setZero(), R.m[a].setZero();
  for (int l = 0; l < r.layers; ++l) {
    const RefLayer& L = r.layer[l];
    const T zeta = L.xi3 * eta;
    const Vec3<T> g1 = s.a[0] + zeta * s.a3_b[0];  // eq. (13), eta_{,alpha} neglected
    const Vec3<T> g2 = s.a[1] + zeta * s.a3_b[1];
    const T g11 = g1.dot(g1), g12 = g1.dot(g2), g22 = g2.dot(g2);
    const T det = g11 * g22 - g12 * g12;
    const T t = L.gi11 * g11 + 2.0 * L.gi12 * g12 + L.gi22 * g22;
    const T d = det / L.det_g;  // 1/g_33 by the closure (33)
    const StrainEnergy<T> e = law.reduced(t, d);
    R.energy += L.w_nu * e.W;
    // tau^{ab} = 2 (W_t gbar^{ab} + W_d d g^{ab}), eqs. (26)-(31); g^{ab} = adj(g)/det
    const T c = 2.0 * e.W_d * d / det;
    const T t11 = 2.0 * e.W_t * L.gi11 + c * g22;
    const T t12 = 2.0 * e.W_t * L.gi12 - c * g12;
    const T t22 = 2.0 * e.W_t * L.gi22 + c * g11;
    const Vec3<T> tg1 = L.w_nu * (t11 * g1 + t12 * g2);  // tau . g^1 nu-bar = tau^{1b} g_b nu-bar
    const Vec3<T> tg2 = L.w_nu * (t12 * g1 + t22 * g2);
    R.n[0] += tg1;
    R.n[1] += tg2;
    R.m[0] += L.xi3 * tg1;
    R.m[1] += L.xi3 * tg2;
  }
  return R;
}

template <class T>
T closure_eta(const MidSurface<T>& s, const RefPoint& r) {
  using std::sqrt;
  return sqrt(r.det_a) / s.j;
}

// Gradient of the energy density with respect to a_alpha (G) and a_{alpha,beta} (H: 11, 12, 22).
template <class T>
void point_gradient(const MidSurface<T>& s, const Resultants<T>& R, EtaMode mode, Vec3<T> G[2], Vec3<T> H[3]) {
  Vec3<T> n0 = R.n[0], n1 = R.n[1];
  if (mode == EtaMode::Closure) {
    // d eta = -eta a^{ab} a_b . da_a
    const T k = R.eta * (R.m[0].dot(s.a3_b[0]) + R.m[1].dot(s.a3_b[1]));
    const T det = s.j * s.j;
    const T ai11 = s.m22 / det, ai12 = -s.m12 / det, ai22 = s.m11 / det;
    n0 -= k * (ai11 * s.a[0] + ai12 * s.a[1]);
    n1 -= k * (ai12 * s.a[0] + ai22 * s.a[1]);
  }
  // eta m^b . d a_{3,b}, with a_{3,b} = P v_{,b} / j, P = I - a3 a3
  Vec3<T> rv = Vec3<T>::Zero(), q[2];
  const T j2 = s.j * s.j;
  for (int b = 0; b < 2; ++b) {
    const Vec3<T> M = R.eta * R.m[b];
    const Vec3<T>& w = s.v_b[b];
    const T aw = s.a3.dot(w), aM = s.a3.dot(M);
    q[b] = (M - aM * s.a3) / s.j;
    rv += (-(M.dot(w)) * s.a3 - aw * M - aM * w + 3.0 * aM * aw * s.a3) / j2;
  }
  G[0] = n0 + s.a[1].cross(rv) + s.a_ab[1].cross(q[0]) + s.a_ab[2].cross(q[1]);
  G[1] = n1 + rv.cross(s.a[0]) + q[0].cross(s.a_ab[0]) + q[1].cross(s.a_ab[1]);
  H[0] = s.a[1].cross(q[0]);
  H[1] = q[0].cross(s.a[0]) + s.a[1].cross(q[1]);
  H[2] = q[1].cross(s.a[0]);
}

template <class T>
using ElementNodes = Eigen::Matrix<T, 6, 3>;

// Element strain energy. eta_fixed (one per quadrature point) is used in EtaMode::Frozen.
template <class T, class Law>
T element_energy(const ElementNodes<T>& X, const ElementRef& ref, const Law& law,
                 EtaMode mode = EtaMode::Closure, const double* eta_fixed = nullptr) {
  T E(0);
  for (std::size_t k = 0; k < ref.points.size(); ++k) {
    const RefPoint& r = ref.points[k];
    const MidSurface<T> s = mid_surface<T>(X, (*ref.basis)[k]);
    const T eta = mode == EtaMode::Frozen ? T(eta_fixed[k]) : closure_eta(s, r);
    E += r.w_j * point_resultants(s, r, law, eta).energy;
  }
  return E;
}

// Element internal force F = dE/dX (the paper's f^int, eq. 64-65); returns the element energy.
template <class T, class Law>
T element_force(const ElementNodes<T>& X, const ElementRef& ref, const Law& law, ElementNodes<T>& F,
                EtaMode mode = EtaMode::Closure, const double* eta_fixed = nullptr) {
  F.setZero();
  T E(0);
  Vec3<T> Hsum[3];
  for (auto& h : Hsum) h.setZero();
  for (std::size_t k = 0; k < ref.points.size(); ++k) {
    const RefPoint& r = ref.points[k];
    const meshes::P2Values& B = (*ref.basis)[k];
    const MidSurface<T> s = mid_surface<T>(X, B);
    const T eta = mode == EtaMode::Frozen ? T(eta_fixed[k]) : closure_eta(s, r);
    const Resultants<T> R = point_resultants(s, r, law, eta);
    E += r.w_j * R.energy;
    Vec3<T> G[2], H[3];
    point_gradient(s, R, mode, G, H);
    for (int I = 0; I < 6; ++I) F.row(I) += (r.w_j * (B.dN[0][I] * G[0] + B.dN[1][I] * G[1])).transpose();
    for (int c = 0; c < 3; ++c) Hsum[c] += r.w_j * H[c];
  }
  // second derivatives of the quadratic basis are constant on the element
  const meshes::P2Values& B0 = (*ref.basis)[0];
  for (int I = 0; I < 6; ++I)
    F.row(I) += (B0.d2N[0][I] * Hsum[0] + B0.d2N[1][I] * Hsum[1] + B0.d2N[2][I] * Hsum[2]).transpose();
  return E;
}

}  // namespace capsflow::shell
