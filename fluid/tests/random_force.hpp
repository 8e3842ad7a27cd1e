#pragma once
// A reproducible random force on the MAC grid (zero on the walls' w faces), for the solver tests.
#include <random>

#include "fluid/field.hpp"

namespace capsflow::fluid::testing {

inline MacField random_force(const Grid& g, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1, 1);
  MacField f(g);
  for (int c = 0; c < 3; ++c)
    for (auto& x : f[c]) x = d(rng);
  for (std::size_t n = 0; n < g.plane(); ++n) f.w[n] = f.w[g.cells() + n] = 0;
  return f;
}

}  // namespace capsflow::fluid::testing
