#pragma once
// Element tangent K = d F / d X (18 x 18): forward-mode automatic differentiation of the
// element force kernel, so the tangent is the exact derivative of the force that is used.
#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include "shell/element_kernel.hpp"
#include "shell/element_pattern.hpp"  // ElementMatrix: dofs (node 0: x y z, node 1: ...)

namespace capsflow::shell {

using Dual18 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 18, 1>>;

template <class Law>
void element_tangent(const ElementNodes<double>& X, const ElementRef& ref, const Law& law, ElementMatrix& K,
                     ElementNodes<double>* F = nullptr, double* energy = nullptr) {
  ElementNodes<Dual18> Xd;
  for (int I = 0; I < 6; ++I)
    for (int c = 0; c < 3; ++c) Xd(I, c) = Dual18(X(I, c), 18, 3 * I + c);
  ElementNodes<Dual18> Fd;
  const Dual18 E = element_force(Xd, ref, law, Fd);
  for (int I = 0; I < 6; ++I)
    for (int c = 0; c < 3; ++c) {
      K.row(3 * I + c) = Fd(I, c).derivatives().transpose();
      if (F) (*F)(I, c) = Fd(I, c).value();
    }
  if (energy) *energy = E.value();
}

// The same tangent, faster: at each quadrature point the energy density depends on the nodes only
// through the 15 surface quantities q = (a_1, a_2, a_{1,1}, a_{1,2}, a_{2,2}), linear in the nodes:
// q = B X with B = b (x) I_3, b the 5 x 6 basis-derivative table. So K_e = sum_k B^T (dPhi/dq) B with
// Phi = w_j (G, H) the gradient of the density in q, and dPhi/dq (15 x 15) by automatic
// differentiation in 15 directions. Identical to element_tangent up to round-off (tested).
template <class Law>
void element_tangent_q(const ElementNodes<double>& X, const ElementRef& ref, const Law& law, ElementMatrix& K,
                       ElementNodes<double>* F = nullptr, double* energy = nullptr) {
  using Dual15 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 15, 1>>;
  K.setZero();
  if (F) F->setZero();
  double E = 0;
  for (std::size_t k = 0; k < ref.points.size(); ++k) {
    const RefPoint& r = ref.points[k];
    const meshes::P2Values& Bv = (*ref.basis)[k];
    double b[5][6];
    for (int I = 0; I < 6; ++I) {
      b[0][I] = Bv.dN[0][I];
      b[1][I] = Bv.dN[1][I];
      for (int c = 0; c < 3; ++c) b[2 + c][I] = Bv.d2N[c][I];
    }
    Eigen::Matrix<Dual15, 15, 1> q;
    for (int rr = 0; rr < 5; ++rr)
      for (int c = 0; c < 3; ++c) {
        double v = 0;
        for (int I = 0; I < 6; ++I) v += b[rr][I] * X(I, c);
        q(3 * rr + c) = Dual15(v, 15, 3 * rr + c);
      }
    const MidSurface<Dual15> s = mid_surface_from_q<Dual15>(q);
    const Resultants<Dual15> R = point_resultants(s, r, law, closure_eta(s, r));
    Vec3<Dual15> G[2], H[3];
    point_gradient(s, R, EtaMode::Closure, G, H);
    E += r.w_j * R.energy.value();
    Eigen::Matrix<double, 15, 15> J;  // d Phi / d q
    Eigen::Matrix<double, 15, 1> phi;
    for (int rr = 0; rr < 5; ++rr)
      for (int c = 0; c < 3; ++c) {
        const Dual15& g = rr < 2 ? G[rr](c) : H[rr - 2](c);
        J.row(3 * rr + c) = r.w_j * g.derivatives().transpose();
        phi(3 * rr + c) = r.w_j * g.value();
      }
    // K += B^T J B with B = b (x) I3
    Eigen::Matrix<double, 15, 18> JB = Eigen::Matrix<double, 15, 18>::Zero();
    for (int row = 0; row < 15; ++row)
      for (int sidx = 0; sidx < 5; ++sidx)
        for (int J6 = 0; J6 < 6; ++J6)
          for (int d = 0; d < 3; ++d) JB(row, 3 * J6 + d) += J(row, 3 * sidx + d) * b[sidx][J6];
    for (int I = 0; I < 6; ++I)
      for (int c = 0; c < 3; ++c)
        for (int rr = 0; rr < 5; ++rr) {
          const double w = b[rr][I];
          if (w == 0) continue;
          K.row(3 * I + c) += w * JB.row(3 * rr + c);
          if (F) (*F)(I, c) += w * phi(3 * rr + c);
        }
  }
  if (energy) *energy = E;
}

}  // namespace capsflow::shell
