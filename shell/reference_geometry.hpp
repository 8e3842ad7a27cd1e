#pragma once
// Reference (undeformed) geometry of one element, precomputed at its quadrature points and
// through-thickness layers: everything the kernel needs that does not change with deformation.
#include <array>
#include <vector>

#include "meshes/p2_basis.hpp"
#include "meshes/triangle_quadrature.hpp"
#include "shell/thickness_rule.hpp"

namespace capsflow::shell {

constexpr int kMaxLayers = 5;

struct RefLayer {
  double xi3;                 // reference thickness coordinate
  double w_nu;                // Simpson weight times nu-bar (44)
  double gi11, gi12, gi22;    // contravariant reference metric gbar^{ab}(xi3)      eqs. (11), (17)
  double det_g;               // det gbar_{ab}(xi3)
};

struct RefPoint {
  double w_j;                 // Gauss weight times jbar = |abar_1 x abar_2|  (65)
  double det_a;               // det abar_{ab} = jbar^2
  int layers = 0;
  std::array<RefLayer, kMaxLayers> layer;
};

struct ElementRef {
  const std::vector<meshes::P2Values>* basis = nullptr;  // basis at the quadrature points
  std::vector<RefPoint> points;
};

// Builds the reference data of an element from its 6 reference node positions.
template <class Nodes>
ElementRef make_element_ref(const Nodes& Xbar, const std::vector<meshes::P2Values>& basis,
                            const meshes::TriangleRule& rule, const std::vector<ThicknessPoint>& thick);

}  // namespace capsflow::shell

#include "shell/kinematics.hpp"

namespace capsflow::shell {

// Reference data at one point from the reference middle surface s and the quadrature weight w
// (any element family: the kernel sees only a_alpha, a_{alpha,beta} and these).
inline RefPoint make_ref_point(const MidSurface<double>& s, double w, const std::vector<ThicknessPoint>& thick) {
  RefPoint r{};
  r.w_j = w * s.j;
  r.det_a = s.j * s.j;
  r.layers = static_cast<int>(thick.size());
  for (int l = 0; l < r.layers; ++l) {
    const double z = thick[l].xi3;
    const Vec3<double> g1 = s.a[0] + z * s.a3_b[0], g2 = s.a[1] + z * s.a3_b[1];  // eq. (11)
    const double g11 = g1.dot(g1), g12 = g1.dot(g2), g22 = g2.dot(g2);
    const double det = g11 * g22 - g12 * g12;
    RefLayer& L = r.layer[l];
    L.xi3 = z;
    L.det_g = det;
    L.gi11 = g22 / det;
    L.gi12 = -g12 / det;
    L.gi22 = g11 / det;
    L.w_nu = thick[l].w * std::sqrt(det / r.det_a);  // eq. (44)
  }
  return r;
}

template <class Nodes>
ElementRef make_element_ref(const Nodes& Xbar, const std::vector<meshes::P2Values>& basis,
                            const meshes::TriangleRule& rule, const std::vector<ThicknessPoint>& thick) {
  ElementRef ref;
  ref.basis = &basis;
  ref.points.resize(rule.points.size());
  for (std::size_t k = 0; k < rule.points.size(); ++k)
    ref.points[k] = make_ref_point(mid_surface<double>(Xbar, basis[k]), rule.points[k].w, thick);
  return ref;
}

}  // namespace capsflow::shell
