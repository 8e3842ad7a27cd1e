#pragma once
// Element tangent K = d F / d X (18 x 18): forward-mode automatic differentiation of the
// element force kernel, so the tangent is the exact derivative of the force that is used.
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

}  // namespace capsflow::shell
