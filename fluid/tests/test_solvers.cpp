// Poisson, variable-viscosity Krylov, paper's scheme, unsteady fast path: algebraic properties.
#include <doctest/doctest.h>

#include <random>

#include "common/profile.hpp"
#include "fluid/manufactured.hpp"
#include "fluid/poisson.hpp"
#include "fluid/projection.hpp"
#include "fluid/stokes_varmu.hpp"
#include "fluid/unsteady.hpp"
#include "fluid/verify.hpp"

using namespace capsflow::fluid;

TEST_CASE("poisson: DCT and tridiagonal variants invert D G to round-off and agree") {
  for (bool dct : {true, false}) {
    const auto c = verify::poisson_random(12, dct);
    CAPTURE(dct);
    CHECK(c.rows[0].error < 1e-12);
  }
  const Grid g(8, 10, 6, 1, 1, 1);
  Field r(g.cells());
  std::mt19937 rng(2);
  for (auto& x : r) x = std::uniform_real_distribution<double>(-1, 1)(rng);
  PoissonFFT a(g, PoissonFFT::Method::DCT, false), b(g, PoissonFFT::Method::Tridiagonal, false);
  Field pa, pb;
  a.solve(r, pa);
  b.solve(r, pb);
  CHECK(max_abs_diff(pa, pb) < 1e-11 * (1 + max_abs(pa)));
}

TEST_CASE("indicator: a face field G = grad(chi) gives back chi, shifted to 0 at the walls and clamped") {
  const Grid g(16, 16, 16, 1, 1, 1);
  Field chi(g.cells());
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const auto X = g.pos(Comp::P, i, j, k);
        const double r2 = (X[0] - .5) * (X[0] - .5) + (X[1] - .5) * (X[1] - .5) + X[2] * X[2];
        chi[g.idx(i, j, k)] = r2 < 0.09 ? 1.0 : 0.0;
      }
  MacField G;
  gradient(g, chi, G);
  PoissonFFT ps(g, PoissonFFT::Method::DCT, false);
  Field psi, mu;
  indicator(g, ps, G, psi);
  CHECK(max_abs_diff(psi, chi) < 1e-12);
  viscosity_from_indicator(psi, 2.0, 5.0, mu);
  CHECK(mu[g.idx(8, 8, 8)] == doctest::Approx(10.0));
  CHECK(mu[0] == doctest::Approx(2.0));
}

TEST_CASE("stokes_varmu: exact variable-viscosity residual, reported iterations (CG and GMRES)") {
  for (auto method : {KrylovOptions::Method::CG, KrylovOptions::Method::GMRES}) {
  const Grid g(12, 12, 12, 1, 1, 1);
  Manufactured m{g, 1.0, 5.0, 1.0, 0.0, 0.0, 1.0};
  MacField f, u;
  Field p, mu;
  m.sample_force(f);
  m.sample_mu(mu);
  KrylovOptions ko;
  ko.method = method;
  ko.tol = 1e-10;
  StokesVarMu s(g, 0.0, 1.0, ko, false);
  s.set_viscosity(mu);
  const Walls walls = Walls::shear(1.0, g);
  const auto rep = s.solve(f, u, p, walls);
  MESSAGE("Krylov ", std::string(method == KrylovOptions::Method::CG ? "CG" : "GMRES"), " iterations: ", rep.iterations);
  CHECK(rep.converged);
  CHECK(rep.iterations > 1);
  CHECK(rep.iterations < 40);
  MacField r(g), gp;
  viscous(g, &mu, 1.0, u, walls, r, ViscPart::Full, -1.0);
  gradient(g, p, gp);
  r.axpy(1.0, gp);
  r.axpy(-1.0, f);
  for (std::size_t n = 0; n < g.plane(); ++n) r.w[n] = r.w[g.cells() + n] = 0;
  Field div;
  divergence(g, u, div);
  CHECK(r.max_abs() < 1e-8 * f.max_abs());
  CHECK(max_abs(div) < 1e-12);
  }
}

TEST_CASE("paper scheme: projection leaves a round-off divergence; its steady state is the exact Stokes solution") {
  const auto c = verify::projection_divergence(12);
  CHECK(c.rows[0].error < 1e-10);
  const Grid g(8, 8, 8, 1, 1, 1);
  Manufactured m{g, 1.0, 5.0, 1.0, 0.0, 0.0, 1.0};
  MacField f, u;
  Field p, mu;
  m.sample_force(f);
  m.sample_mu(mu);
  KrylovOptions ko;
  ko.tol = 1e-12;
  ko.method = KrylovOptions::Method::GMRES;
  StokesVarMu s(g, 0.0, 1.0, ko, false);
  s.set_viscosity(mu);
  s.solve(f, u, p, Walls::shear(1.0, g));
  ProjectionADI a(g, FlowParams{1.0, 1.0, 1.0, false}, PoissonFFT::Method::DCT, false);
  a.set_viscosity(&mu);
  const double dt = 2.0 * g.hx * g.hx / 5.0;
  for (int n = 0; n < 3000 && a.last_increment() >= 0; ++n) {
    a.step(f, dt);
    if (n > 5 && a.last_increment() < 1e-10 * f.max_abs()) break;
  }
  CHECK(max_abs_diff(a.velocity(), u) < 1e-8);  // delta-form ADI: no factorisation error at steady state
}

TEST_CASE("unsteady fast path: dt change refactorises, Couette preserved, CFL report") {
  const Grid g(8, 8, 8, 1, 1, 1);
  UnsteadyStokes s(g, FlowParams{1.0, 1.0, 1.0, true}, 0.5, {}, false);
  MacField f(g);
  s.step(f, 0.01);
  s.step(f, 0.02);
  MacField c;
  couette(g, 1.0, c);
  CHECK(max_abs_diff(s.velocity(), c) < 1e-13);
  CHECK(s.cfl_dt(0.5) == doctest::Approx(0.5 * g.hx / (0.5 - 0.5 * g.hz)));
}

TEST_CASE("unsteady: the Krylov path with a uniform viscosity field reproduces the FFT path") {
  const Grid g(8, 8, 8, 1, 1, 1);
  Manufactured m{g, 1.0, 1.0, 1.0, 2.0, 1.0, 1.0};
  FlowParams prm{2.0, 1.0, 1.0, true};
  KrylovOptions ko;
  ko.method = KrylovOptions::Method::GMRES;
  ko.tol = 1e-12;
  UnsteadyStokes a(g, prm, 0.5, ko, false), b(g, prm, 0.5, ko, false);
  const Field mu(g.cells(), 1.0);
  b.set_viscosity(&mu);
  m.sample_velocity(a.velocity());
  m.sample_velocity(b.velocity());
  MacField f;
  for (int n = 0; n < 4; ++n) {
    m.sample_force(f, (n + 0.5) * 0.01);
    a.step(f, 0.01);
    b.step(f, 0.01);
  }
  CHECK(b.last_krylov().converged);
  CHECK(max_abs_diff(a.velocity(), b.velocity()) < 1e-10);
}

TEST_CASE("profile: a time step counts once in the fluid phase (the solve inside it is nested)") {
  const Grid g(8, 8, 8, 1.0, 1.0, 1.0);
  UnsteadyStokes t(g, FlowParams{1.0, 1.0, 1.0, false}, 1.0, {}, false);
  MacField f(g);
  capsflow::profile::reset();
  t.step(f, 1e-3);
  t.step(f, 1e-3);
  const capsflow::profile::Totals tot = capsflow::profile::totals();
  CHECK(tot.calls[capsflow::profile::kFluid] == 2);
  CHECK(tot.seconds[capsflow::profile::kFluid] > 0);
  CHECK(tot.calls[capsflow::profile::kIO] == 0);
  capsflow::profile::reset();
  CHECK(capsflow::profile::totals().calls[capsflow::profile::kFluid] == 0);
}
