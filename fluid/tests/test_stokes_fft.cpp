// Exact uniform-viscosity Stokes solve: discrete equations to round-off, Couette exact.
#include <doctest/doctest.h>

#include <random>

#include "fluid/operators.hpp"
#include "fluid/stokes_fft.hpp"

using namespace capsflow::fluid;

namespace {
MacField random_force(const Grid& g, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1, 1);
  MacField f(g);
  for (int c = 0; c < 3; ++c)
    for (auto& x : f[c]) x = d(rng);
  for (std::size_t n = 0; n < g.plane(); ++n) f.w[n] = f.w[g.cells() + n] = 0;
  return f;
}
// max |alpha u - beta L u + G p - f| and max |D u|
std::pair<double, double> residual(const Grid& g, double alpha, double beta, const MacField& u, const Field& p,
                                   const MacField& f, const Walls& walls) {
  MacField r(g), gp(g);
  viscous(g, nullptr, 1.0, u, walls, r, ViscPart::Grad, -beta);
  gradient(g, p, gp);
  r.axpy(alpha, u);
  r.axpy(1.0, gp);
  r.axpy(-1.0, f);
  for (std::size_t n = 0; n < g.plane(); ++n) r.w[n] = r.w[g.cells() + n] = 0;
  Field div;
  divergence(g, u, div);
  return {r.max_abs(), max_abs(div)};
}
}  // namespace

TEST_CASE("stokes_fft: discrete Stokes equations hold to round-off on random forcing") {
  const Grid g(16, 12, 10, 1.0, 0.8, 1.3);
  for (double alpha : {0.0, 37.0}) {
    StokesFFT s(g, alpha, 1.7, false);
    const MacField f = random_force(g, 7);
    MacField u;
    Field p;
    const Walls walls{-0.3, 0.5};
    s.solve(f, u, p, walls);
    const auto [rm, rc] = residual(g, alpha, 1.7, u, p, f, walls);
    CAPTURE(alpha);
    CHECK(rm < 1e-10 * (1 + f.max_abs()));
    CHECK(rc < 1e-11);
  }
}

TEST_CASE("stokes_fft: Couette flow is exact") {
  const Grid g(8, 8, 16, 2.0, 2.0, 2.0);
  StokesFFT s(g, 0.0, 1.0, false);
  MacField f(g), u;
  Field p;
  s.solve(f, u, p, Walls::shear(1.0, g));
  double e = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) e = std::max(e, std::abs(u.u[g.idx(i, j, k)] - g.pos(Comp::U, i, j, k)[2]));
  CHECK(e < 1e-13);
  CHECK(std::max(u.v.size() ? max_abs(u.v) : 0.0, max_abs(u.w)) < 1e-14);
}
