#pragma once
// Discrete delta of the immersed boundary, eqs. (50)-(51): the 3-point kernel of Roma, Peskin &
// Berger (1999). In grid units it satisfies, for every shift r,
//   sum_j phi(r - j) = 1,   sum_j (r - j) phi(r - j) = 0,   sum_j phi(r - j)^2 = 1/2,
// and touches exactly the 3 grid points nearest to r (phi(+-1.5) = 0).
// Anisotropic grids: D_h(x) = phi(x/hx) phi(y/hy) phi(z/hz) / (hx hy hz) — a tensor product with
// each direction scaled by its own spacing, so the moment conditions hold per direction.
#include <array>
#include <cmath>

namespace capsflow::coupling {

constexpr double kernel_half_width = 1.5;  // support |r| < 1.5 (in grid units)

// phi(r), eq. (51).
inline double phi3(double r) {
  const double a = std::fabs(r);
  if (a <= 0.5) return (1.0 + std::sqrt(1.0 - 3.0 * a * a)) / 3.0;
  if (a <= 1.5) return (5.0 - 3.0 * a - std::sqrt(std::fmax(0.0, 1.0 - 3.0 * (1.0 - a) * (1.0 - a)))) / 6.0;
  return 0.0;
}

// The 3 nonzero weights for a point at grid coordinate s (grid node j sits at s = j):
// nodes n0, n0+1, n0+2 with n0 = round(s) - 1, w[a] = phi(s - (n0 + a)). Same values as phi3 but
// with one square root, in the form whose sum and first moment cancel algebraically.
struct Weights1D {
  int n0 = 0;
  std::array<double, 3> w{};
};

inline Weights1D kernel_weights(double s) {
  const double n = std::floor(s + 0.5);
  const double d = s - n;  // in [-1/2, 1/2)
  const double q = std::sqrt(std::fmax(0.0, 1.0 - 3.0 * d * d));
  Weights1D k;
  k.n0 = static_cast<int>(n) - 1;
  k.w = {(2.0 - 3.0 * d - q) / 6.0, (1.0 + q) / 3.0, (2.0 + 3.0 * d - q) / 6.0};  // eq. (51) at d+1, d, d-1
  return k;
}

}  // namespace capsflow::coupling
