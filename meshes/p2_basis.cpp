#include "meshes/p2_basis.hpp"

#include <Eigen/LU>

namespace capsflow::meshes {

P2Basis::P2Basis(const std::array<double, 3>& s) : s_(s) {
  nodes_[0] = {0, 0};
  nodes_[1] = {1, 0};
  nodes_[2] = {0, 1};
  nodes_[3] = {s[0], 0};            // on edge 0 -> 1
  nodes_[4] = {1 - s[1], s[1]};     // on edge 1 -> 2
  nodes_[5] = {0, 1 - s[2]};        // on edge 2 -> 0
  Eigen::Matrix<double, 6, 6> V;    // V(I, m) = monomial_m(node I)
  for (int I = 0; I < 6; ++I) {
    const double x = nodes_[I].x(), y = nodes_[I].y();
    V.row(I) << 1, x, y, x * x, x * y, y * y;
  }
  coef_ = V.inverse();  // N^I(node J) = delta_IJ
}

P2Values P2Basis::eval(double x, double y) const {
  P2Values v;
  for (int I = 0; I < 6; ++I) {
    const auto c = coef_.col(I);
    v.N[I] = c(0) + c(1) * x + c(2) * y + c(3) * x * x + c(4) * x * y + c(5) * y * y;
    v.dN[0][I] = c(1) + 2 * c(3) * x + c(4) * y;
    v.dN[1][I] = c(2) + c(4) * x + 2 * c(5) * y;
    v.d2N[0][I] = 2 * c(3);
    v.d2N[1][I] = c(4);
    v.d2N[2][I] = 2 * c(5);
  }
  return v;
}

std::array<double, 3> P2Basis::pozrikidis_params(const Eigen::Matrix<double, 6, 3>& X) {
  std::array<double, 3> s{};
  for (int k = 0; k < 3; ++k) {
    const double da = (X.row(3 + k) - X.row(k)).norm();
    const double db = (X.row(3 + k) - X.row((k + 1) % 3)).norm();
    s[k] = (da + db) > 0 ? da / (da + db) : 0.5;
  }
  return s;
}

}  // namespace capsflow::meshes
