// Reduced inflation benchmark (paper §4.1) as tests: convergence order of the discretisation
// error, the through-thickness model floor and its (h/R)^2 scaling, Newton under pressure and
// volume control reaching the same curve, and volume control passing the neo-Hookean maximum.
#include <doctest/doctest.h>

#include <cmath>

#include "verification/inflation/inflation.hpp"

using namespace capsflow;
using namespace capsflow::verification;

TEST_CASE("prescribed radius: discretisation error converges at order ~4, error <= 1e-3 at 2048 elements") {
  InflationOptions o;  // the paper's case: MR c1 = 20, c2 = 10, h = 0.02, gamma 1..5
  o.meshes = {128, 512, 2048};
  const InflationResult r = run_inflation(o);
  for (const auto& m : r.meshes) MESSAGE(m.elements << ": max error " << m.max_rel_error << ", discretisation " << m.max_disc_error);
  MESSAGE("observed order of the discretisation error " << r.observed_order_disc);
  CHECK(r.meshes[2].max_rel_error <= 1e-3);
  CHECK(r.observed_order_disc >= 3.5);  // measured 4.09 (512 -> 2048)
  // the model floor: the layered thickness model departs from the membrane formula (71)
  CHECK(r.meshes[2].model_floor == doctest::Approx(9.21e-5).epsilon(0.02));
  CHECK(r.meshes[2].max_rel_error <= r.meshes[2].model_floor + 1.5 * r.meshes[2].max_disc_error);
}

TEST_CASE("the thickness-model floor scales as (h/R)^2 and vanishes for a membrane") {
  InflationOptions o;
  o.meshes = {512};
  o.steps = 4;
  const double f1 = run_inflation(o).meshes[0].model_floor;
  o.thickness = 0.002;
  const double f2 = run_inflation(o).meshes[0].model_floor;
  MESSAGE("floor at h = 0.02: " << f1 << ", at h = 0.002: " << f2);
  CHECK(f1 / f2 == doctest::Approx(100.0).epsilon(0.05));
  o.thickness_points = 1;
  const InflationResult m = run_inflation(o);
  CHECK(m.meshes[0].model_floor < 1e-14);
  CHECK(m.meshes[0].max_rel_error == doctest::Approx(m.meshes[0].max_disc_error).epsilon(1e-6));
}

TEST_CASE("Newton under pressure and under volume control reaches the same curve") {
  InflationOptions o;
  o.meshes = {128};
  o.steps = 8;
  const InflationResult radius = run_inflation(o);
  for (InflationMode mode : {InflationMode::Pressure, InflationMode::Volume}) {
    o.mode = mode;
    const InflationResult r = run_inflation(o);
    CAPTURE(to_string(mode));
    REQUIRE(r.meshes[0].converged);
    REQUIRE(r.meshes[0].points.size() == 8);
    for (const auto& p : r.meshes[0].points) CHECK(p.newton_iterations <= 8);
    // the equilibrium of the discrete sphere is the same state as the prescribed-radius one up to
    // its small non-uniformity: errors agree closely
    CHECK(r.meshes[0].max_rel_error == doctest::Approx(radius.meshes[0].max_rel_error).epsilon(0.2));
    CHECK(r.meshes[0].max_rel_error < 1e-3);
  }
}

TEST_CASE("neo-Hookean: volume control follows the pressure past its maximum at gamma = 7^(1/6)") {
  InflationOptions o;
  o.material = shell::MooneyRivlin::neo_hookean(6.0);
  o.meshes = {128};
  o.mode = InflationMode::Volume;
  o.gamma_max = 2.0;
  o.steps = 16;  // gamma = 1.0625 ... 2
  const InflationResult r = run_inflation(o);
  REQUIRE(r.meshes[0].converged);
  const auto& pts = r.meshes[0].points;
  REQUIRE(pts.size() == 16);
  std::size_t imax = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (pts[i].p > pts[imax].p) imax = i;
  const double gmax = std::pow(7.0, 1.0 / 6.0);
  MESSAGE("numerical pressure maximum at gamma = " << pts[imax].gamma << " (exact " << gmax << ")");
  CHECK(std::abs(pts[imax].gamma - gmax) <= 0.0625);  // within one step of the exact maximum
  CHECK(pts.back().p < 0.9 * pts[imax].p);             // well past it, on the falling branch
  CHECK(r.meshes[0].max_rel_error < 1e-3);
}
