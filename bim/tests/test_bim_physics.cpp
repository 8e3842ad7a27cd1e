// The boundary-integral capsule run (642 nodes, G = 0.1, short) through the run driver: the initial
// deformation rate is the kinematic one (the membrane carries no tension at t = 0, so D = gammadot
// t / 2 to leading order), the explicit midpoint rule converges at second order in dt, the volume
// is kept, bad input is refused, an unstable step stops the run with its results, and a stopped
// run resumes.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "bim/bim_physics.hpp"
#include "common/error.hpp"

using namespace capsflow;

namespace {

coupling::RunOptions options(const std::string& name) {
  coupling::RunOptions o;
  o.out = (std::filesystem::path(CAPSFLOW_BINARY_DIR) / "bim-test" / name).string();
  std::filesystem::remove_all(o.out);
  o.progress = false;
  return o;
}

coupling::Scene scene(double t_end, int refine = 2) {
  coupling::Scene s;
  s.body().refine = refine;
  s.body().shell.G = 0.1;
  s.time.t_end = t_end;
  s.time.output_every = t_end;
  return s;
}

nlohmann::json run(double dt, double t_end, const std::string& out, const std::string& membrane = "shell") {
  bim::BimOptions b;
  b.membrane = membrane;
  return bim::run_bim(scene(t_end), options(out), b, dt);
}

}  // namespace

TEST_CASE("bim: kinematic initial rate, second order in dt, volume kept") {
  const double D0 = run(0.002, 0.02, "rate")["final"]["D_xz"];
  MESSAGE("D(0.02) = " << D0);
  CHECK(std::abs(D0 / 0.01 - 1) < 0.01);
  const double a = run(0.01, 0.2, "dt1")["final"]["D_xz"], b = run(0.005, 0.2, "dt2")["final"]["D_xz"];
  const nlohmann::json c = run(0.0025, 0.2, "dt3");
  const double d = c["final"]["D_xz"];
  MESSAGE("D(0.2) at dt 0.01, 0.005, 0.0025: " << a << " " << b << " " << d);
  CHECK(std::abs(b - d) < 0.3 * std::abs(a - b));  // ratio 1/4 for second order
  CHECK(std::abs(b - d) < 1e-5);
  CHECK(double(c["max_abs_volume_change"]) < 1e-4);
  std::ifstream ts(std::filesystem::path(CAPSFLOW_BINARY_DIR) / "bim-test" / "dt3" / "timeseries.csv");
  std::string header;
  std::getline(ts, header);
  CHECK(header.find("min_tension_over_Gs,compressed_area_fraction") != std::string::npos);
}

TEST_CASE("bim: the flat-triangle membrane follows the shell's early deformation") {
  // Two discretisations of the same law on the same nodes: at t = 0.2 (D ~ 0.09) they differ by
  // the membranes' discretisation error only (measured 642 nodes: see MESSAGE).
  const double shell = run(0.005, 0.2, "shell")["final"]["D_xz"];
  const double flat = run(0.005, 0.2, "flat", "flat")["final"]["D_xz"];
  MESSAGE("D(0.2): shell " << shell << ", flat membrane " << flat);
  CHECK(std::abs(flat - shell) < 0.01 * shell);
  CHECK(flat < 0.1);  // below the kinematic t / 2: the membrane resists
}

TEST_CASE("bim: viscosity ratio other than 1, subdivision elements and a bad step are refused") {
  coupling::Scene s = scene(0.1, 1);
  bim::BimOptions b;
  s.flow.lambda = 5;
  CHECK_THROWS_WITH_AS(bim::run_bim(s, options("bad"), b, 0.01), doctest::Contains("viscosity ratio 1"), Error);
  s.flow.lambda = 1;
  s.body().shell.element = "subdivision";
  CHECK_THROWS_WITH_AS(bim::run_bim(s, options("bad"), b, 0.01), doctest::Contains("shell.element"), Error);
  s.body().shell.element = "p2";
  s.bodies.push_back(s.body());
  s.body(1).shell.element = "subdivision";
  CHECK_THROWS_WITH_AS(bim::run_bim(s, options("bad"), b, 0.01), doctest::Contains("capsule[1].shell.element"), Error);
  s.bodies.pop_back();
  CHECK_THROWS_WITH_AS(bim::run_bim(s, options("bad"), b, -1), doctest::Contains("--dt"), Error);
}

TEST_CASE("bim: a step too large for the membrane stops the run with a message, results kept") {
  coupling::Scene s = scene(2);
  s.time.output_every = 0.1;
  s.time.dt_min_factor = 1;  // no retries at smaller steps
  const coupling::RunOptions o = options("unstable");
  std::string msg;
  try {
    bim::run_bim(s, o, bim::BimOptions{}, 0.05);  // the explicit limit on 642 nodes at G = 0.1 is 0.01-0.02
  } catch (const Error& e) {
    msg = e.what();
  }
  MESSAGE(msg);
  CHECK(msg.find("went unstable") != std::string::npos);
  std::ifstream in(o.out + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j["status"] == "failed");
  CHECK(j["t"].get<double>() < 2);
  CHECK(std::filesystem::exists(o.out + "/timeseries.csv"));
}

TEST_CASE("bim: an interrupted run resumes bit for bit") {
  const coupling::Scene s = scene(0.1, 1);
  coupling::RunOptions a = options("whole"), b = options("split");
  bim::run_bim(s, a, bim::BimOptions{}, 0.01);
  b.stop_after_steps = 4;
  CHECK_THROWS_WITH_AS(bim::run_bim(s, b, bim::BimOptions{}, 0.01), doctest::Contains("interrupted"), Error);
  b.stop_after_steps = -1;
  b.resume = true;
  bim::run_bim(s, b, bim::BimOptions{}, 0.01);
  const coupling::Points xa = coupling::checkpoint_positions(a.out + "/checkpoint.bin");
  const coupling::Points xb = coupling::checkpoint_positions(b.out + "/checkpoint.bin");
  CHECK((xa - xb).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("bim: two capsules, each the other's image under the half-turn about the pair's centre, far apart alone") {
  // (x, z) -> (-x, -z) about the pair's centre maps the shear and the pair onto themselves, so the
  // two bodies deform alike and move oppositely; the interaction shows against a lone capsule.
  coupling::Scene s = scene(0.5, 1);
  s.time.output_every = 0.25;
  s.bodies = {s.body(), s.body()};
  s.body(0).center = coupling::Vec3{6.5, 5, -0.3};
  s.body(1).center = coupling::Vec3{3.5, 5, 0.3};
  const nlohmann::json r = bim::run_bim(s, options("pair"), bim::BimOptions{}, 0.01);
  const nlohmann::json alone = bim::run_bim(scene(0.5, 1), options("alone"), bim::BimOptions{}, 0.01);
  const nlohmann::json &f0 = r["bodies"][0]["final"], &f1 = r["bodies"][1]["final"];
  const double D0 = f0["D_xz"], D1 = f1["D_xz"], Da = alone["final"]["D_xz"];
  const double dz0 = double(f0["centroid"][2]) + 0.3, dz1 = double(f1["centroid"][2]) - 0.3;
  MESSAGE("D: " << D0 << ", " << D1 << " (alone " << Da << "); z drift " << dz0 << ", " << dz1);
  CHECK(std::abs(D0 - D1) < 0.02 * std::abs(D0 - Da));
  CHECK(std::abs(D0 - Da) > 1e-4);
  CHECK(std::abs(dz0 + dz1) < 0.02 * std::abs(dz0));
  CHECK(double(f1["centroid"][0]) - 5 == doctest::Approx(5 - double(f0["centroid"][0])).epsilon(1e-3));
  CHECK(r["suspension"]["intrinsic_viscosity"].is_number());
  s.body(0).center = coupling::Vec3{25, 5, 0};  // 20 radii apart: nearly alone
  s.body(1).center = coupling::Vec3{5, 5, 0};
  const nlohmann::json far = bim::run_bim(s, options("far"), bim::BimOptions{}, 0.01);
  CHECK(std::abs(double(far["bodies"][1]["final"]["D_xz"]) - Da) < 0.05 * std::abs(D0 - Da));
}
