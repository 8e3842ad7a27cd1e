#pragma once
// Element kernel for an element with any number of control points: x = sum_I N^I X_I with a basis
// table (N, N_{,alpha}, N_{,alpha beta}) per quadrature point (the Loop subdivision patches; the
// 6-node triangle is the case of 6 nodes, tested equal to its own kernel). It reuses the point
// kernel of the 6-node element unchanged (kinematics.hpp; point_resultants, point_gradient and
// closure_eta of element_kernel.hpp; the laws): the energy density depends on the nodes only
// through the 15 surface quantities q = (a_1, a_2, a_{1,1}, a_{1,2}, a_{2,2}) = B X, so
//   E_e = sum_k w_j Psi(q_k),   F_e = sum_k B_k^T Phi(q_k),   K_e = sum_k B_k^T (dPhi/dq) B_k,
// Phi = w_j (G, H) from point_gradient (eq. 48 with 45-46), dPhi/dq by forward-mode automatic
// differentiation in the 15 directions (as element_tangent_q for the 6-node element).
#include <vector>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include "meshes/loop_patch.hpp"
#include "meshes/triangle_quadrature.hpp"
#include "shell/bending_kernel.hpp"
#include "shell/element_kernel.hpp"

namespace capsflow::shell {

using meshes::PatchTable;  // rows N, N_1, N_2, N_11, N_12, N_22; one column per control point
using PatchNodes = Eigen::Matrix<double, Eigen::Dynamic, 3>;

struct PatchRef {
  const std::vector<PatchTable>* basis = nullptr;  // at the quadrature points (regular patches share one)
  std::vector<RefPoint> points;
  BendingLaw bending;                  // the direct bending term (B1), when `bend` is not empty
  std::vector<BendingPoint> bend;      // one per quadrature point, or none
};

// q at one point: (a_1, a_2, a_{1,1}, a_{1,2}, a_{2,2}), 3 components each.
template <class B, class X>
Eigen::Matrix<double, 15, 1> patch_q(const B& b, const X& x) {
  const Eigen::Matrix<double, 5, 3> Q = b.template bottomRows<5>() * x;
  Eigen::Matrix<double, 15, 1> q;
  for (int r = 0; r < 5; ++r) q.template segment<3>(3 * r) = Q.row(r).transpose();
  return q;
}

// basis must outlive the PatchRef. bending.k_b > 0 adds the direct bending term (B1), its
// stress-free curvature that of Xbar (or -c0 abar_ab with bending.c0).
inline PatchRef make_patch_ref(const PatchNodes& Xbar, const std::vector<PatchTable>& basis,
                               const meshes::TriangleRule& rule, const std::vector<ThicknessPoint>& thick,
                               const BendingLaw& bending = {}) {
  PatchRef ref;
  ref.basis = &basis;
  ref.bending = bending;
  for (std::size_t k = 0; k < rule.points.size(); ++k) {
    const MidSurface<double> s = mid_surface_from_q<double>(patch_q(basis[k], Xbar));
    ref.points.push_back(make_ref_point(s, rule.points[k].w, thick));
    if (bending.k_b > 0) ref.bend.push_back(make_bending_point(s, rule.points[k].w, bending.c0));
  }
  return ref;
}

// Energy of point k: the shell's (element_kernel.hpp) plus the direct bending term, whose
// gradient is added to G and H times w (the point's weight).
template <class T>
T direct_bending(const MidSurface<T>& s, const PatchRef& ref, std::size_t k, Vec3<T> G[2], Vec3<T> H[3]) {
  if (ref.bend.empty()) return T(0);
  const BendingPoint& p = ref.bend[k];
  return p.w * bending_point(s, p, ref.bending, p.w, G, H);
}

// The kernels below take the number of control points N as a template argument: 12 for a regular
// patch (fixed sizes, no allocation), Eigen::Dynamic for the others; same arithmetic either way.
template <int N>
using PatchBasisN = Eigen::Map<const Eigen::Matrix<double, 6, N>>;
template <int N>
using PatchNodesN = Eigen::Matrix<double, N, 3>;

template <int N>
PatchBasisN<N> patch_basis(const PatchTable& b) {
  return PatchBasisN<N>(b.data(), 6, b.cols());
}

template <int N = Eigen::Dynamic, class Law>
double patch_energy(const PatchNodesN<N>& X, const PatchRef& ref, const Law& law) {
  double E = 0;
  for (std::size_t k = 0; k < ref.points.size(); ++k) {
    const MidSurface<double> s = mid_surface_from_q<double>(patch_q(patch_basis<N>((*ref.basis)[k]), X));
    E += ref.points[k].w_j * point_resultants(s, ref.points[k], law, closure_eta(s, ref.points[k])).energy;
    Vec3<double> G[2], H[3];
    for (auto& g : G) g.setZero();
    for (auto& h : H) h.setZero();
    E += direct_bending(s, ref, k, G, H);
  }
  return E;
}

// F = dE/dX (n x 3); returns the element energy.
template <int N = Eigen::Dynamic, class Law>
double patch_force(const PatchNodesN<N>& X, const PatchRef& ref, const Law& law, PatchNodesN<N>& F) {
  F.setZero(X.rows(), 3);
  double E = 0;
  for (std::size_t k = 0; k < ref.points.size(); ++k) {
    const RefPoint& r = ref.points[k];
    const PatchBasisN<N> b = patch_basis<N>((*ref.basis)[k]);
    const MidSurface<double> s = mid_surface_from_q<double>(patch_q(b, X));
    const Resultants<double> R = point_resultants(s, r, law, closure_eta(s, r));
    E += r.w_j * R.energy;
    Vec3<double> G[2], H[3];
    point_gradient(s, R, EtaMode::Closure, G, H);
    for (auto& g : G) g *= r.w_j;
    for (auto& h : H) h *= r.w_j;
    E += direct_bending(s, ref, k, G, H);
    Eigen::Matrix<double, 5, 3> phi;
    phi << G[0].transpose(), G[1].transpose(), H[0].transpose(), H[1].transpose(), H[2].transpose();
    F.noalias() += b.template bottomRows<5>().transpose() * phi;
  }
  return E;
}

// K = d^2E/dX^2 (3n x 3n, dof 3 I + c); optionally F and E.
template <int N = Eigen::Dynamic, class Law>
void patch_tangent(const PatchNodesN<N>& X, const PatchRef& ref, const Law& law, Eigen::MatrixXd& K,
                   PatchNodesN<N>* F = nullptr, double* energy = nullptr) {
  using Dual15 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 15, 1>>;
  constexpr int M = N == Eigen::Dynamic ? Eigen::Dynamic : 3 * N;
  const Eigen::Index n = X.rows();
  Eigen::Matrix<double, M, M> Kl = Eigen::Matrix<double, M, M>::Zero(3 * n, 3 * n);
  if (F) F->setZero(n, 3);
  double E = 0;
  Eigen::Matrix<double, 15, M> JB(15, 3 * n);
  for (std::size_t k = 0; k < ref.points.size(); ++k) {
    const RefPoint& r = ref.points[k];
    const PatchBasisN<N> b = patch_basis<N>((*ref.basis)[k]);
    const Eigen::Matrix<double, 15, 1> q0 = patch_q(b, X);
    Eigen::Matrix<Dual15, 15, 1> q;
    for (int i = 0; i < 15; ++i) q(i) = Dual15(q0(i), 15, i);
    const MidSurface<Dual15> s = mid_surface_from_q<Dual15>(q);
    const Resultants<Dual15> R = point_resultants(s, r, law, closure_eta(s, r));
    Vec3<Dual15> G[2], H[3];
    point_gradient(s, R, EtaMode::Closure, G, H);
    for (auto& g : G) g *= r.w_j;
    for (auto& h : H) h *= r.w_j;
    E += r.w_j * R.energy.value() + direct_bending(s, ref, k, G, H).value();
    Eigen::Matrix<double, 15, 15> J;  // d Phi / d q
    Eigen::Matrix<double, 15, 1> phi;
    for (int rr = 0; rr < 5; ++rr)
      for (int c = 0; c < 3; ++c) {
        const Dual15& g = rr < 2 ? G[rr](c) : H[rr - 2](c);
        J.row(3 * rr + c) = g.derivatives().transpose();
        phi(3 * rr + c) = g.value();
      }
    // JB = J B with B = b (x) I3 (rows 1..5 of the table); K += B^T JB
    JB.setZero();
    for (int sidx = 0; sidx < 5; ++sidx)
      for (Eigen::Index I = 0; I < n; ++I) {
        const double w = b(1 + sidx, I);
        if (w == 0) continue;
        for (int d = 0; d < 3; ++d) JB.col(3 * I + d) += w * J.col(3 * sidx + d);
      }
    for (Eigen::Index I = 0; I < n; ++I)
      for (int rr = 0; rr < 5; ++rr) {
        const double w = b(1 + rr, I);
        if (w == 0) continue;
        for (int c = 0; c < 3; ++c) {
          Kl.row(3 * I + c) += w * JB.row(3 * rr + c);
          if (F) (*F)(I, c) += w * phi(3 * rr + c);
        }
      }
  }
  K = Kl;
  if (energy) *energy = E;
}

}  // namespace capsflow::shell
