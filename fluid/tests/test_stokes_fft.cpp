// Exact uniform-viscosity Stokes solve: discrete equations to round-off, the same solution as the
// coupled banded LU (StokesBanded), Couette exact.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <random>

#include "common/error.hpp"
#include "fluid/operators.hpp"
#include "fluid/stokes_banded.hpp"
#include "fluid/stokes_fft.hpp"
#include "fluid/stokes_window.hpp"
#include "fluid/tests/random_force.hpp"
#include "fluid/threads.hpp"

#include <algorithm>
#include <cmath>

using namespace capsflow::fluid;
using capsflow::fluid::testing::random_force;

namespace {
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

TEST_CASE("stokes window: a force on a slab of planes gives the full solve's solution there, to round-off") {
  const Grid g(12, 10, 20, 1.3, 1.1, 2.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  StokesFFT full(g, 0.0, 0.7, false);
  StokesWindow win(g, 0.7);
  const int windows[][2] = {{6, 13}, {0, 5}, {15, 20}, {0, 20}, {9, 10}, {1, 19}};
  for (const auto& w : windows) {
    const int k0 = w[0], k1 = w[1];
    CAPTURE(k0);
    CAPTURE(k1);
    MacField f(g);
    for (int k = k0; k < k1; ++k)
      for (std::size_t n = 0; n < g.plane(); ++n) {
        f.u[k * g.plane() + n] = U(rng);
        f.v[k * g.plane() + n] = U(rng);
      }
    for (int k = std::max(k0, 1); k <= std::min(k1, g.nz - 1); ++k)
      for (std::size_t n = 0; n < g.plane(); ++n) f.w[k * g.plane() + n] = U(rng);
    MacField uf, uw(g);
    Field pf, pw(g.cells(), 123.0);
    full.solve(f, uf, pf);
    win.set_window(k0, k1);
    win.solve(f, uw, pw);
    double du = 0, dp = 0, scale = uf.max_abs(), pscale = max_abs(pf);
    for (int c = 0; c < 3; ++c)
      for (int k = k0; k < (c == 2 ? k1 + 1 : k1); ++k)
        for (std::size_t n = 0; n < g.plane(); ++n)
          du = std::max(du, std::abs(uw[c][k * g.plane() + n] - uf[c][k * g.plane() + n]));
    for (int k = k0; k < k1; ++k)
      for (std::size_t n = 0; n < g.plane(); ++n) dp = std::max(dp, std::abs(pw[k * g.plane() + n] - pf[k * g.plane() + n]));
    CHECK(du < 1e-12 * scale);
    CHECK(dp < 1e-12 * pscale);
    if (k0 > 0) CHECK(pw[0] == 123.0);  // planes outside the window are not touched
  }
  // moving walls: the Couette flow plus the window's solve is the full solve with the walls
  const Walls walls = Walls::shear(1.0, g);
  MacField f(g), uf, uw(g), uc(g);
  for (int k = 8; k < 12; ++k)
    for (std::size_t n = 0; n < g.plane(); ++n) f.u[k * g.plane() + n] = U(rng);
  Field pf, pw, pc;
  full.solve(f, uf, pf, walls);
  win.set_window(7, 13);
  win.solve(f, uw, pw);
  win.couette(walls, uc, pc);
  uw.axpy(1.0, uc);
  double du = 0;
  for (int k = 7; k < 13; ++k)
    for (std::size_t n = 0; n < g.plane(); ++n) du = std::max(du, std::abs(uw.u[k * g.plane() + n] - uf.u[k * g.plane() + n]));
  CHECK(du < 1e-12 * uf.max_abs());
}

TEST_CASE("stokes_fft: the same discrete solution as the coupled banded LU, with and without q") {
  const Grid g(16, 10, 12, 1.0, 0.7, 1.1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1, 1);
  Field q(g.cells());
  for (auto& x : q) x = d(rng);
  double mean = 0;
  for (double x : q) mean += x;
  for (auto& x : q) x -= mean / double(q.size());
  for (double alpha : {0.0, 37.0}) {
    for (const Field* qq : std::vector<const Field*>{nullptr, &q}) {
      StokesFFT s(g, alpha, 1.7, false);
      StokesBanded r(g, alpha, 1.7, false);
      MacField f = random_force(g, 11);
      if (qq) {  // a force on a few planes only (the zero planes' transforms are skipped)
        for (int c = 0; c < 3; ++c)
          for (std::size_t n = 0; n < f[c].size(); ++n)
            if (n / g.plane() < 3 || n / g.plane() > 6) f[c][n] = 0.0;
      }
      const Walls walls{-0.3, 0.5};
      MacField u, ur;
      Field p, pr;
      s.solve(f, u, p, walls, qq);
      r.solve(f, ur, pr, walls, qq);
      double du = 0, dp = 0;
      for (int c = 0; c < 3; ++c)
        for (std::size_t n = 0; n < u[c].size(); ++n) du = std::max(du, std::abs(u[c][n] - ur[c][n]));
      for (std::size_t n = 0; n < p.size(); ++n) dp = std::max(dp, std::abs(p[n] - pr[n]));
      CAPTURE(alpha);
      CAPTURE(qq != nullptr);
      CHECK(du < 1e-12 * ur.max_abs());
      CHECK(dp < 1e-12 * max_abs(pr));
      Field div;
      divergence(g, u, div);
      double e = 0;
      for (std::size_t n = 0; n < div.size(); ++n) e = std::max(e, std::abs(div[n] - (qq ? q[n] : 0.0)));
      CHECK(e < 1e-11);
    }
  }
}

TEST_CASE("stokes_fft: bitwise the same solution on 1 and 2 threads") {
  const Grid g(12, 10, 9, 1.0, 0.9, 1.2);  // 9 planes: a shorter last FFT chunk
  const MacField f = random_force(g, 9);
  MacField u[2];
  Field p[2];
  const int saved = threads();
  for (int t = 0; t < 2; ++t) {
    set_threads(t + 1);
    StokesFFT s(g, 2.0, 0.7, false);
    s.solve(f, u[t], p[t], Walls{0.3, -0.2});
  }
  set_threads(saved);
  for (int c = 0; c < 3; ++c) CHECK(u[0][c] == u[1][c]);
  CHECK(p[0] == p[1]);
}

TEST_CASE("stokes window: bitwise the same solution on 1 and 2 threads") {
  const Grid g(12, 10, 14, 1.0, 0.9, 1.2);  // 7 modes per row: the one-mode tail too
  for (const auto& w : {std::array<int, 2>{3, 8}, std::array<int, 2>{0, 6}, std::array<int, 2>{9, 14}}) {
    CAPTURE(w[0]);
    CAPTURE(w[1]);
    MacField f = random_force(g, 11);
    const std::size_t pl = g.plane();
    for (int c = 0; c < 3; ++c)  // the window's force only
      for (std::size_t n = 0; n < f[c].size(); ++n) {
        const int k = int(n / pl);
        if (k < w[0] || k > (c == 2 ? w[1] : w[1] - 1)) f[c][n] = 0.0;
      }
    MacField u[2];
    Field p[2];
    const int saved = threads();
    for (int r = 0; r < 2; ++r) {
      set_threads(r + 1);
      StokesWindow s(g, 0.8, false);
      s.set_window(w[0], w[1]);
      s.solve(f, u[r], p[r]);
    }
    set_threads(saved);
    for (int c = 0; c < 3; ++c) CHECK(u[0][c] == u[1][c]);
    CHECK(p[0] == p[1]);
  }
}

TEST_CASE("stokes window on rows: a force on a band of rows gives the full solve's solution on the output rows") {
  const Grid g(12, 16, 20, 1.3, 1.1, 2.0);
  const int ny = g.ny;
  const int k0 = 5, k1 = 13;
  struct Rows {
    int in0, in1, out0, out1;
  };
  // a band inside the plane, and one across the periodic seam (rows 13..15, 0..2 in; 12..15, 0..3 out)
  for (const Rows r : {Rows{4, 9, 3, 11}, Rows{13, 19, 12, 20}}) {
    CAPTURE(r.in0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-1, 1);
    StokesFFT full(g, 0.0, 0.7, false);
    StokesWindow win(g, 0.7, false);
    win.set_window(k0, k1);
    win.set_rows(r.in0, r.in1, r.out0, r.out1);
    MacField f(g);
    for (int c = 0; c < 3; ++c)
      for (int k = (c == 2 ? std::max(k0, 1) : k0); k < (c == 2 ? k1 + 1 : k1); ++k)
        for (int j = r.in0; j < r.in1; ++j)
          for (int i = 0; i < g.nx; ++i) f[c][g.idx(i, j % ny, k)] = U(rng);
    MacField uf, uw(g);
    Field pf, pw(g.cells(), 123.0);
    full.solve(f, uf, pf);
    for (int hint = 0; hint < 2; ++hint) {  // without and with the force's planes named
      CAPTURE(hint);
      std::fill(pw.begin(), pw.end(), 123.0);
      win.solve(f, uw, pw, hint ? k0 : 0, hint ? k1 : 0, true);
      double du = 0, dp = 0;
      for (int c = 0; c < 3; ++c)
        for (int k = k0; k < (c == 2 ? k1 + 1 : k1); ++k)
          for (int j = r.out0; j < r.out1; ++j)
            for (int i = 0; i < g.nx; ++i)
              du = std::max(du, std::abs(uw[c][g.idx(i, j % ny, k)] - uf[c][g.idx(i, j % ny, k)]));
      for (int k = k0; k < k1; ++k)
        for (int j = r.out0; j < r.out1; ++j)
          for (int i = 0; i < g.nx; ++i) dp = std::max(dp, std::abs(pw[g.idx(i, j % ny, k)] - pf[g.idx(i, j % ny, k)]));
      CHECK(du < 1e-12 * uf.max_abs());
      CHECK(dp < 1e-12 * max_abs(pf));
      CHECK(pw[g.idx(0, r.out1 % ny, k0)] == 123.0);  // rows outside the output rows are not written
      CHECK(pw[g.idx(0, r.out0 - 1, k0)] == 123.0);
    }
  }
  StokesWindow win(g, 0.7, false);
  CHECK_THROWS_WITH_AS(win.set_rows(3, 20, 3, 8), doctest::Contains("bad rows"), capsflow::Error);  // longer than ny
}

TEST_CASE("stokes_fft, stokes window: the velocity-only solves give the full solves' velocity bit for bit") {
  // 12 x 10 x 14: aligned chunks; 10 x 6 x 13: a plane of 480 bytes (plans without the alignment
  // assumption) and a short last chunk of 60 doubles (the copy's scalar tail)
  for (const Grid& g : {Grid(12, 10, 14, 1.0, 0.9, 1.2), Grid(10, 6, 13, 1.0, 0.9, 1.2)}) {
    CAPTURE(g.nx);
    const MacField f = random_force(g, 5);
    const Walls walls{0.4, -0.1};
    StokesFFT full(g, 1.5, 0.6, false);
    MacField u0, u1;
    Field p;
    full.solve(f, u0, p, walls);
    full.solve_velocity(f, u1, walls);
    for (int c = 0; c < 3; ++c) CHECK(u0[c] == u1[c]);
    MacField fw = f;
    const std::size_t pl = g.plane();
    for (int c = 0; c < 3; ++c)  // the window's force only
      for (std::size_t n = 0; n < fw[c].size(); ++n) {
        const int k = int(n / pl);
        if (k < 3 || k > (c == 2 ? 9 : 8)) fw[c][n] = 0.0;
      }
    StokesWindow win(g, 0.8, false);
    win.set_window(3, 9);
    MacField w0(g), w1(g);
    win.solve(fw, w0, p);
    win.solve_velocity(fw, w1);
    for (int c = 0; c < 3; ++c) CHECK(w0[c] == w1[c]);
  }
}
