// The stretching test of a red cell (verification/rbc_stretch/stretch.hpp) on the coarse disc
// (128 six-node elements; 512 Loop subdivision control triangles on the same 258 nodes): the rest state, symmetry, equilibrium, Newton's convergence and the small-load
// response; with the direct bending energy: the stress-free rest state, the stiffening with kappa
// against the membrane and the thick shell, Newton's convergence.
#include <algorithm>
#include <cmath>

#include <doctest/doctest.h>

#include "verification/rbc_stretch/stretch.hpp"

using namespace capsflow;
using verification::StretchCell;
using verification::StretchOptions;

namespace {
StretchOptions coarse(double C = 100) {
  StretchOptions o;
  o.refine = 2;
  o.C = C;
  return o;
}

// The factor by which the last Newton step above round-off (1e-12) cut the residual.
double last_cut(const std::vector<double>& h) {
  for (std::size_t k = h.size() - 1; k >= 1; --k)
    if (h[k - 1] > 1e-12) return h[k] / h[k - 1];
  return 0;
}
}  // namespace

TEST_CASE("stretch: zero force leaves the cell at its rest diameters") {
  StretchCell cell(coarse());
  const shell::Points X = cell.state();
  const verification::StretchPoint p = cell.solve(0.0);
  CHECK(p.converged);
  CHECK(p.iterations == 0);
  CHECK((cell.state() - X).cwiseAbs().maxCoeff() == 0.0);
  // the disc of radius 1: x and y extents 2 (nodes on the axes), z extent the rim's thickness
  CHECK(p.axial == doctest::Approx(2.0).epsilon(1e-14));
  CHECK(p.transverse == doctest::Approx(2.0).epsilon(1e-14));
  CHECK(p.thickness < 0.7);
  CHECK(p.volume == doctest::Approx(cell.volume0()).epsilon(1e-14));
}

TEST_CASE("stretch: both ends move equally and the width stays symmetric") {
  StretchCell cell(coarse());
  const verification::StretchPoint p = cell.solve(2.0);
  REQUIRE(p.converged);
  CHECK(p.u_plus > 0.05);
  CHECK(std::abs(p.u_plus - p.u_minus) < 1e-8 * p.u_plus);
  const shell::Points x = cell.surface_points();
  const Eigen::RowVector3d lo = x.colwise().minCoeff(), hi = x.colwise().maxCoeff();
  CHECK(std::abs(hi(1) + lo(1)) < 1e-8);  // y extent centred: the width is symmetric
  CHECK(std::abs(hi(2) + lo(2)) < 1e-8);
  CHECK(std::abs(hi(0) + lo(0)) < 1e-8);
  CHECK(p.axial > 2.0);
  CHECK(p.transverse < 2.0);  // the cell narrows as it is pulled
}

TEST_CASE("stretch: the loads balance and the supports carry nothing") {
  StretchCell cell(coarse());
  const Eigen::MatrixXd& u = cell.unit_load();
  CHECK(std::abs(u.col(0).sum()) < 1e-14);
  CHECK(u.col(0).cwiseMax(0.0).sum() == doctest::Approx(1.0).epsilon(1e-14));  // unit force on each bead
  const verification::StretchPoint p = cell.solve(2.0);
  REQUIRE(p.converged);
  // Newton leaves at most rtol x (the force scale) per dof; a support holding the cell carries ~F.
  CHECK(p.reaction < 1e-6);
  CHECK(p.volume == doctest::Approx(cell.volume0()).epsilon(1e-9));
}

TEST_CASE("stretch: Newton with the consistent tangent converges quadratically") {
  for (double C : {100.0, 1000.0}) {
    CAPTURE(C);
    StretchCell cell(coarse(C));
    for (double F : {1.0, 2.0, 4.0}) {
      CAPTURE(F);
      const verification::StretchPoint p = cell.solve(F);
      REQUIRE(p.converged);
      REQUIRE(p.history.size() >= 3);
      CHECK(last_cut(p.history) < 1e-3);  // linear convergence cuts by a fixed factor, not by 1e3
    }
  }
}

TEST_CASE("stretch: the response to small loads is linear") {
  StretchCell cell(coarse());
  const double P1 = 1e-4;
  double c[3];
  for (int k = 0; k < 3; ++k) {
    const verification::StretchPoint p = cell.solve(P1 * (1 << k));
    REQUIRE(p.converged);
    c[k] = (p.axial - 2.0) / (P1 * (1 << k));
  }
  // c(P) = c0 + c1 P + O(P^2): c(4P) - c(2P) = 2 (c(2P) - c(P)) to a relative O(P).
  CHECK(c[0] > 0);
  CHECK(std::abs(c[2] - c[0]) < 1e-3 * c[0]);  // measured 2e-5: the quadratic term is small here
  CHECK((c[2] - c[1]) / (c[1] - c[0]) == doctest::Approx(2.0).epsilon(0.02));
}

namespace {
StretchOptions direct(double kappa_factor = 1.0) {
  StretchOptions o = coarse();
  o.direct = true;
  o.kappa *= kappa_factor;
  return o;
}

// The compliance (D_axial - 2 R0) / F at a small load from the rest state.
double compliance(const StretchOptions& o, double F) {
  StretchCell cell(o);
  const verification::StretchPoint p = cell.solve(F);
  REQUIRE(p.converged);
  return (p.axial - 2.0) / F;
}
}  // namespace

TEST_CASE("stretch: with direct bending the rest state carries no force") {
  StretchCell cell(direct());
  shell::Points f;
  cell.body().internal_force(cell.state(), f);
  CHECK(f.cwiseAbs().maxCoeff() < 1e-12);
  CHECK(cell.body().energy(cell.state()) == doctest::Approx(0.0).scale(1.0));
  const verification::StretchPoint p = cell.solve(0.0);
  CHECK(p.converged);
  CHECK(p.axial == doctest::Approx(2.0).epsilon(1e-14));
}

TEST_CASE("stretch: direct bending stiffens the cell with kappa, and the thick shell is stiffer still at small loads") {
  const double F = 1e-3;
  StretchOptions membrane = coarse();
  membrane.layers = 1;
  const double c_membrane = compliance(membrane, F), c_direct = compliance(direct(), F);
  const double c_stiff = compliance(direct(4.0), F), c_thick = compliance(coarse(), F);
  // measured (D - 2) / F: membrane 1.29, direct 0.889, direct 4 kappa 0.576, thickness 0.211
  CHECK(c_direct < 0.9 * c_membrane);  // the bending carries part of the small load
  CHECK(c_stiff < 0.9 * c_direct);
  // the same small-strain bending at the flat state (docs/developer/bending.md), but on the curved
  // disc the thick shell (h = 0.105 R0) is stiffer: its membrane is integrated through h
  CHECK(c_thick < 0.5 * c_direct);
}

TEST_CASE("stretch: Newton converges quadratically with direct bending") {
  StretchCell cell(direct());
  for (double F : {1.0, 2.0, 4.0}) {
    CAPTURE(F);
    const verification::StretchPoint p = cell.solve(F);
    REQUIRE(p.converged);
    REQUIRE(p.history.size() >= 3);
    CHECK(last_cut(p.history) < 1e-3);
  }
}
