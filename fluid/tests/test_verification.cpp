// Reduced verification runs (label: verification): observed orders on small grids.
#include <doctest/doctest.h>

#include "fluid/verify.hpp"

using namespace capsflow::fluid::verify;

namespace {
void check_order(const Case& c, double min_order) {
  CAPTURE(c.name);
  CAPTURE(c.scheme);
  REQUIRE(c.rows.size() >= 2);
  for (const auto& r : c.rows) MESSAGE(c.name, " ", c.scheme, " n=", r.n, " err=", r.error, " order=", r.order, " it=", r.iterations);
  CHECK(c.rows.back().order >= min_order);
  CHECK(c.rows.back().order <= 2.6);
}
}  // namespace

TEST_CASE("verify: Couette exact for every scheme") {
  for (const char* s : {"stokes", "stokes-varmu", "paper", "unsteady"}) {
    const auto c = couette(s);
    CAPTURE(s);
    CHECK(c.rows[0].error < 1e-12);
  }
}
TEST_CASE("verify: manufactured steady Stokes, uniform viscosity, order 2") { check_order(mms_steady("stokes", 1.0, {16, 32}), 1.75); }
TEST_CASE("verify: manufactured steady Stokes, lambda = 5, order 2") { check_order(mms_steady("stokes-varmu", 5.0, {16, 32}), 1.75); }
TEST_CASE("verify: manufactured steady Stokes, lambda = 0.2, order 2") { check_order(mms_steady("stokes-varmu", 0.2, {16, 32}), 1.75); }
TEST_CASE("verify: paper scheme steady state, lambda = 5, order 2") { check_order(mms_steady("paper", 5.0, {16, 32}), 1.75); }
TEST_CASE("verify: Couette start-up vs series, CN fast path") { check_order(couette_startup("unsteady", {16, 32, 64}), 1.75); }
TEST_CASE("verify: Couette start-up vs series, paper scheme") { check_order(couette_startup("paper", {16, 32, 64}), 1.75); }
TEST_CASE("verify: decaying vortex at Re = 10, order 2 in space and time") { check_order(vortex_decay({16, 32}), 1.75); }
