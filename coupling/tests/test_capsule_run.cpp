// Coupled capsule runs at a tiny size: the four integrators agree, the preconditioned implicit
// update needs fewer fluid solves than plain JFNK, a resumed run continues bit for bit, and every
// shipped scene (each shape and law of the paper) runs.
#include <doctest/doctest.h>

#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "coupling/ib/spreading.hpp"
#include "coupling/run/ib_physics.hpp"
#include "coupling/run/simulation.hpp"
#include "fluid/fft.hpp"

using namespace capsflow;
using namespace capsflow::coupling;
namespace fs = std::filesystem;

namespace {
Scene tiny(const std::string& integrator, double t_end = 0.2) {
  Scene s;
  s.body().refine = 1;
  s.flow.n = 16;
  s.body().shell.G = 0.1;
  s.time.dt = 0.02;
  s.time.t_end = t_end;
  s.time.output_every = 0.1;
  s.time.vtk_every = 0;
  s.time.integrator = integrator;
  return s;
}
std::string tmpdir(const std::string& name) {
  const fs::path p = fs::path(CAPSFLOW_BINARY_DIR) / "test-runs" / name;
  fs::remove_all(p);
  return p.string();
}
RunOptions quiet(const std::string& dir) {
  RunOptions o;
  o.out = dir;
  o.progress = false;
  return o;
}
// Runs the scene into dir stopping at t_stop (with a checkpoint), resumes to the end, and returns
// the final positions.
Points run_split(const Scene& s, const std::string& dir, double t_stop) {
  RunOptions o = quiet(dir);
  o.stop_at = t_stop;
  run_capsule(s, o);
  o.stop_at = -1;
  o.resume = true;
  run_capsule(s, o);
  return checkpoint_positions(dir + "/checkpoint.bin");
}
// Runs the scene into dir, interrupted (as by Ctrl-C) after `steps` steps, then resumed to the end;
// returns the final positions.
Points run_interrupted(const Scene& s, const std::string& dir, int steps) {
  RunOptions o = quiet(dir);
  o.stop_after_steps = steps;
  CHECK_THROWS_WITH_AS(run_capsule(s, o), doctest::Contains("interrupted"), Error);
  o.stop_after_steps = -1;
  o.resume = true;
  run_capsule(s, o);
  return checkpoint_positions(dir + "/checkpoint.bin");
}
// The tiny scene with `integrator` at dt = 0.02 and 0.01: the max position errors against rk2 at
// dt = 0.0025 (a second-order update gives a ratio of 4) and the summaries of the two runs.
struct OrderRuns {
  double err[2];
  nlohmann::json summary[2];
};
OrderRuns order_runs(const std::string& integrator) {
  Scene r = tiny("rk2");
  r.time.dt = 0.0025;
  const std::string dr = tmpdir(integrator + "_order_ref");
  run_capsule(r, quiet(dr));
  const Points xr = checkpoint_positions(dr + "/checkpoint.bin");
  OrderRuns o;
  for (int i = 0; i < 2; ++i) {
    Scene s = tiny(integrator);
    s.time.dt = 0.02 / (1 << i);
    const std::string d = tmpdir(integrator + "_order" + std::to_string(i));
    o.summary[i] = run_capsule(s, quiet(d));
    o.err[i] = (checkpoint_positions(d + "/checkpoint.bin") - xr).cwiseAbs().maxCoeff();
  }
  MESSAGE(integrator << ": max position error " << o.err[0] << " (dt = 0.02), " << o.err[1] << " (dt = 0.01), ratio "
                     << o.err[0] / o.err[1]);
  return o;
}
}  // namespace

TEST_CASE("integrators agree: explicit to first/second order, JFNK and preconditioned to the Newton tolerance") {
  std::map<std::string, Points> x;
  std::map<std::string, double> solves;
  for (const std::string k : {"euler", "rk2", "jfnk", "preconditioned"}) {
    const std::string dir = tmpdir("integ_" + k);
    const nlohmann::json s = run_capsule(tiny(k), quiet(dir));
    x[k] = checkpoint_positions(dir + "/checkpoint.bin");
    solves[k] = s["cost"]["fluid_solves_per_step"];
    MESSAGE(k << ": " << solves[k] << " fluid solves/step, D = " << s["final"]["D_xz"]);
  }
  const double scale = x["rk2"].cwiseAbs().maxCoeff();
  auto diff = [&](const char* a, const char* b) { return (x[a] - x[b]).cwiseAbs().maxCoeff() / scale; };
  MESSAGE("max difference rk2-jfnk " << diff("rk2", "jfnk") << ", jfnk-preconditioned " << diff("jfnk", "preconditioned")
                                     << ", euler-rk2 " << diff("euler", "rk2"));
  CHECK(diff("jfnk", "preconditioned") < 1e-5);  // same implicit midpoint update, Newton tolerance 1e-7
  CHECK(diff("rk2", "jfnk") < 1e-3);             // both second order
  CHECK(diff("euler", "rk2") < 1e-2);            // first order
  // cost per step (reported, compared in capsflow bench): explicit 1 or 2, implicit a few
  CHECK(solves["euler"] == 1);
  CHECK(solves["rk2"] == 2);
  CHECK(solves["jfnk"] < 12);
  CHECK(solves["preconditioned"] < 12);
}

TEST_CASE("a resumed run continues bit for bit") {
  const std::string a = tmpdir("resume_full"), b = tmpdir("resume_split");
  run_capsule(tiny("preconditioned", 0.3), quiet(a));
  const Points xb = run_split(tiny("preconditioned", 0.3), b, 0.14);
  const Points xa = checkpoint_positions(a + "/checkpoint.bin");
  REQUIRE(xa.rows() == xb.rows());
  CHECK((xa - xb).cwiseAbs().maxCoeff() == 0.0);
  // the time series has one row per output time, none duplicated by the restart
  std::ifstream in(b + "/timeseries.csv");
  int lines = 0;
  for (std::string l; std::getline(in, l);) ++lines;
  CHECK(lines == 1 + 4);  // header + t = 0, 0.1, 0.2, 0.3
}

TEST_CASE("measured FFT plans: a resumed run takes its plans from the run's wisdom, close to the estimated plans") {
  Scene s = tiny("rk2", 0.3);
  s.flow.fft_planning = "measure";
  const std::string a = tmpdir("measure_full"), b = tmpdir("measure_split"), c = tmpdir("estimate_full");
  run_capsule(s, quiet(a));
  CHECK(fs::file_size(a + "/fftw_wisdom.txt") > 0);  // written with the checkpoint
  // the first half, then two resumes of copies of it: each imports the same wisdom (the run forgets
  // the process's own first), so both continue identically
  RunOptions o = quiet(b);
  o.stop_at = 0.14;
  run_capsule(s, o);
  const std::string b2 = tmpdir("measure_split_copy");
  fs::remove_all(b2);
  fs::copy(b, b2, fs::copy_options::recursive);
  o.stop_at = -1;
  o.resume = true;
  run_capsule(s, o);
  RunOptions o2 = quiet(b2);
  o2.resume = true;
  run_capsule(s, o2);
  const Points xb = checkpoint_positions(b + "/checkpoint.bin"), xb2 = checkpoint_positions(b2 + "/checkpoint.bin");
  CHECK((xb - xb2).cwiseAbs().maxCoeff() == 0.0);
  CHECK(fluid::import_fftw_wisdom(fluid::fftw_wisdom()));  // the text form round-trips
  // against the uninterrupted run (its own measurement) and estimated plans: round-off
  const Points xa = checkpoint_positions(a + "/checkpoint.bin");
  const double scale = xa.cwiseAbs().maxCoeff();
  CHECK((xa - xb).cwiseAbs().maxCoeff() <= 1e-12 * scale);
  s.flow.fft_planning = "estimate";
  run_capsule(s, quiet(c));
  CHECK(!fs::exists(c + "/fftw_wisdom.txt"));
  CHECK((xa - checkpoint_positions(c + "/checkpoint.bin")).cwiseAbs().maxCoeff() <= 1e-12 * scale);
  // measured plans are for the steady uniform-viscosity solve only
  s.flow.fft_planning = "measure";
  s.flow.lambda = 2.0;
  CHECK_THROWS_WITH_AS(run_capsule(s, quiet(tmpdir("measure_lambda"))), doctest::Contains("flow.fft_planning"), Error);
}

TEST_CASE("bad runs stop with clear messages") {
  Scene s = tiny("preconditioned");
  s.flow.box = 2.6;  // capsule radius 1 within the kernel's reach (1.5 h) of the walls
  s.flow.n = 8;
  CHECK_THROWS_WITH_AS(run_capsule(s, quiet(tmpdir("wall"))), doctest::Contains("wall"), Error);
  RunOptions o = quiet(tmpdir("noresume"));
  o.resume = true;
  CHECK_THROWS_WITH_AS(run_capsule(tiny("euler"), o), doctest::Contains("checkpoint"), Error);
}

TEST_CASE("every shipped scene runs (tiny size)") {
  for (const auto& entry : fs::directory_iterator(fs::path(CAPSFLOW_SOURCE_DIR) / "apps" / "scenes")) {
    if (entry.path().extension() != ".toml") continue;
    CAPTURE(entry.path().string());
    Scene s = load_scene(entry.path().string());
    if (s.num_bodies() == 1) apply_override(s, "flow.n=16");  // (several bodies: their grid, placed for it)
    for (const char* o : {"capsule.refine=1", "time.t_end=0.06", "time.output_every=0.02", "time.vtk_every=0.04"})
      apply_override(s, o);
    const nlohmann::json r = run_capsule(s, quiet(tmpdir("scene_" + entry.path().stem().string())));
    CHECK(double(r["t"]) == doctest::Approx(0.06));
    CHECK(std::abs(double(r["max_abs_volume_change"])) < 0.01);
  }
}

TEST_CASE("reduced validation: the G = 0.1 sphere approaches the published steady deformation") {
  // 32^3 grid, 642 nodes (the main job's resolution), to t = 5: measured D = 0.394 (t = 10: 0.395),
  // Ramanujan & Pozrikidis 0.385, Doddi & Bagchi 0.392 (digitised, +-0.005).
  Scene s = load_scene((fs::path(CAPSFLOW_SOURCE_DIR) / "apps" / "scenes" / "sphere_nh_G0.1.toml").string());
  apply_override(s, "time.t_end=5");
  apply_override(s, "time.vtk_every=0");
  const nlohmann::json r = run_capsule(s, quiet(tmpdir("validation_g01")));
  const double D = r["final"]["D_xz"], theta = r["final"]["theta_rad"];
  MESSAGE("D = " << D << ", theta/pi = " << theta / M_PI << ", max |dV/V| = " << r["max_abs_volume_change"]);
  CHECK(D == doctest::Approx(0.39).epsilon(0.04));     // within +-0.016 of the published band's centre
  CHECK(theta / M_PI == doctest::Approx(0.135).epsilon(0.1));
  CHECK(double(r["max_abs_volume_change"]) < 0.005);
}

TEST_CASE("viscosity contrast: a more viscous interior deforms more slowly (lambda = 5 vs 1)") {
  Scene s = tiny("jfnk", 0.1);
  const nlohmann::json r1 = run_capsule(s, quiet(tmpdir("lambda1")));
  s.flow.lambda = 5.0;
  const nlohmann::json r5 = run_capsule(s, quiet(tmpdir("lambda5")));
  const double d1 = r1["final"]["D_xz"], d5 = r5["final"]["D_xz"];
  MESSAGE("D at t = 0.1: lambda = 1: " << d1 << ", lambda = 5: " << d5);
  CHECK(d5 < 0.8 * d1);
  CHECK(d5 > 0.0);
}

TEST_CASE("viscosity contrast: warm-started variable-viscosity solves resume bit for bit") {
  Scene s = tiny("rk2", 0.3);
  s.flow.lambda = 5.0;
  s.time.adaptive = true;
  s.time.tolerance = 1e-3;
  const std::string a = tmpdir("lambda5_full"), b = tmpdir("lambda5_split");
  const nlohmann::json r = run_capsule(s, quiet(a));
  MESSAGE("lambda = 5: " << r["cost"]["uniform_solves_this_process"] << " uniform solves for " << r["cost"]["fluid_solves"]
                         << " evaluations");
  // interrupted (as by Ctrl-C) after 5 steps and resumed: bit for bit (a --stop-at split lands a
  // step exactly on the stop time, so an adaptive run takes other steps)
  CHECK((checkpoint_positions(a + "/checkpoint.bin") - run_interrupted(s, b, 5)).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("finite Reynolds number: Re = 0.01 matches Stokes, Re = 1 resumes bit for bit") {
  // near steady state (t = 3); in the transient the time-centred u^{n+1/2} lags the Stokes
  // response by O(dt) (1 % at t = 0.3)
  Scene s = tiny("jfnk", 3.0);
  const nlohmann::json r0 = run_capsule(s, quiet(tmpdir("re0")));
  s.flow.Re = 0.01;
  const nlohmann::json r1 = run_capsule(s, quiet(tmpdir("re001")));
  const double d0 = r0["final"]["D_xz"], d1 = r1["final"]["D_xz"];
  MESSAGE("D at t = 3: Re = 0: " << d0 << ", Re = 0.01: " << d1);
  CHECK(std::abs(d1 - d0) < 3e-3 * d0);
  s = tiny("jfnk", 0.3);
  s.flow.Re = 1.0;
  const std::string a = tmpdir("re1_full"), b = tmpdir("re1_split");
  run_capsule(s, quiet(a));
  CHECK((checkpoint_positions(a + "/checkpoint.bin") - run_split(s, b, 0.14)).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("the paper's projection/ADI scheme as the flow solver runs and agrees with the fast path") {
  Scene s = tiny("jfnk", 1.0);
  s.flow.Re = 0.01;
  const nlohmann::json fast = run_capsule(s, quiet(tmpdir("scheme_fast")));
  s.flow.scheme = "paper";
  const nlohmann::json paper = run_capsule(s, quiet(tmpdir("scheme_paper")));
  const double df = fast["final"]["D_xz"], dp = paper["final"]["D_xz"];
  MESSAGE("D at t = 1: fast path " << df << ", paper's scheme " << dp);
  CHECK(std::abs(dp - df) < 0.05 * df);  // the projection's splitting error at this coarse grid
  s.flow.Re = 0;
  CHECK_THROWS_WITH_AS(validate(s), doctest::Contains("needs Re > 0"), Error);
}

TEST_CASE("adaptive steps: fewer steps than the fixed step of equal accuracy, resumed bit for bit") {
  // reference: rk2 at a small fixed step
  Scene ref = tiny("rk2", 0.6);
  ref.time.dt = 0.0025;
  const std::string r = tmpdir("adapt_ref");
  run_capsule(ref, quiet(r));
  const Points xr = checkpoint_positions(r + "/checkpoint.bin");
  Scene s = tiny("rk2", 0.6);
  s.time.adaptive = true;
  s.time.tolerance = 1e-4;
  s.time.dt = 0.005;  // the first step; the controller takes it from there
  const std::string a = tmpdir("adapt_full"), b = tmpdir("adapt_split");
  const nlohmann::json sa = run_capsule(s, quiet(a));
  const Points xa = checkpoint_positions(a + "/checkpoint.bin");
  const double err = (xa - xr).cwiseAbs().maxCoeff();
  MESSAGE("adaptive rk2: " << sa["steps"] << " steps (" << sa["rejected"] << " rejected), mean dt " << sa["mean_dt"]
                           << ", max position difference to dt = 0.0025: " << err);
  CHECK(double(sa["mean_dt"]) > 2 * s.time.dt);  // the controller grew the step
  CHECK(err < 1e-3);                        // and kept the accumulated error near the tolerance scale
  {  // the cost counts every attempt: two solves per rk2 attempt, accepted or rejected
    Scene big = s;
    big.time.t_end = 0.3;
    big.time.dt = 0.2;  // a first step far above the tolerance's: rejected
    big.time.dt_max = 0.2;
    const nlohmann::json sb = run_capsule(big, quiet(tmpdir("adapt_reject")));
    CHECK(long(sb["rejected"]) > 0);
    CHECK(long(sb["cost"]["fluid_solves"]) ==
          2 * (long(sb["steps"]) + long(sb["rejected"]) + long(sb["retries"])));
  }
  {  // interrupted (as by Ctrl-C) after 7 steps and resumed: bit for bit
    CHECK((run_interrupted(s, b, 7) - xa).cwiseAbs().maxCoeff() == 0.0);
  }
  // an impossible tolerance stops the run with a message naming it (and a checkpoint)
  Scene strict = s;
  strict.time.tolerance = 1e-14;
  strict.time.dt_min_factor = 0.25;
  CHECK_THROWS_WITH_AS(run_capsule(strict, quiet(tmpdir("adapt_strict"))), doctest::Contains("time.tolerance"), Error);
  // euler has no error estimate: refused, naming the key
  s.time.integrator = "euler";
  CHECK_THROWS_WITH_AS(run_capsule(s, quiet(tmpdir("adapt_euler"))), doctest::Contains("time.adaptive"), Error);
}

TEST_CASE("volume correction holds the enclosed volume and records the leak it removed") {
  Scene s = tiny("jfnk", 0.6);
  const nlohmann::json plain = run_capsule(s, quiet(tmpdir("vc_off")));
  s.time.volume_correction = true;
  const nlohmann::json corr = run_capsule(s, quiet(tmpdir("vc_on")));
  const double leak = plain["final"]["volume_change"], removed = corr["volume_corrected"];
  MESSAGE("volume change without correction " << leak << ", with " << corr["final"]["volume_change"]
                                              << ", leak removed " << removed);
  CHECK(std::abs(double(corr["final"]["volume_change"])) < 1e-12);
  CHECK(std::abs(leak) > 1e-6);                                 // there is a leak to correct at 16^3
  CHECK(removed == doctest::Approx(leak).epsilon(0.2));         // and the correction saw about that much
  CHECK(std::abs(double(corr["final"]["D_xz"]) - double(plain["final"]["D_xz"])) < 0.01);
}

namespace {
nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}
std::vector<std::string> csv_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}
double first_number(const std::string& row) { return std::stod(row.substr(0, row.find(','))); }
}  // namespace

TEST_CASE("runs end exactly at t_end and --stop-at, the final state is in the time series and the summary") {
  Scene s = tiny("rk2", 0.55);
  s.time.output_every = 0.25;
  s.time.dt = 0.03;  // 0.55 is not a multiple of it: the last step is clipped
  const std::string a = tmpdir("end_exact"), b = tmpdir("end_split");
  const nlohmann::json r = run_capsule(s, quiet(a));
  CHECK(double(r["t"]) == 0.55);
  CHECK(r["status"] == "completed");
  std::vector<std::string> l = csv_lines(a + "/timeseries.csv");
  REQUIRE(l.size() == 1 + 4);  // t = 0, 0.25, 0.5 and the final 0.55
  CHECK(first_number(l.back()) == 0.55);
  CHECK(double(r["max_abs_volume_change"]) > 0);  // measured up to the end
  RunOptions o = quiet(b);
  o.stop_at = 0.33;
  const nlohmann::json p = run_capsule(s, o);
  CHECK(double(p["t"]) == 0.33);
  CHECK(p["status"] == "stopped");
  CHECK(first_number(csv_lines(b + "/timeseries.csv").back()) == 0.33);
  o.stop_at = -1;
  o.resume = true;
  const nlohmann::json q = run_capsule(s, o);
  CHECK(double(q["t"]) == 0.55);
  l = csv_lines(b + "/timeseries.csv");
  REQUIRE(l.size() == 1 + 4);  // the stop row is gone: the run went on past it
  CHECK(first_number(l[3]) == 0.5);
  CHECK(double(q["final"]["D_xz"]) == doctest::Approx(double(r["final"]["D_xz"])).epsilon(1e-3));
}

TEST_CASE("resume refuses a checkpoint of another run, --force for changed time settings, saying what changed") {
  const Scene s = tiny("rk2", 0.1);
  const std::string d = tmpdir("resume_guard");
  run_capsule(s, quiet(d));
  RunOptions o = quiet(d);
  o.resume = true;
  Scene g = s;
  g.body().shell.G = 0.2;
  CHECK_THROWS_WITH_AS(run_capsule(g, o), doctest::Contains("belongs to another run (shell.G = 0.1 there, 0.2 here)"), Error);
  Scene n = s;
  n.flow.n = 24;
  CHECK_THROWS_WITH_AS(run_capsule(n, o), doctest::Contains("flow.n"), Error);
  Scene sph = s;
  sph.body().shape = "spheroid", sph.body().ratio = 0.5;
  CHECK_THROWS_WITH_AS(run_capsule(sph, o), doctest::Contains("capsule.shape"), Error);
  Scene t = s;
  t.time.dt = 0.01, t.time.t_end = 0.2;
  CHECK_THROWS_WITH_AS(run_capsule(t, o), doctest::Contains("add --force"), Error);
  o.force = true;
  const nlohmann::json r = run_capsule(t, o);  // continues with dt = 0.01 to the new t_end
  CHECK(double(r["t"]) == 0.2);
  CHECK(int(r["steps"]) == 5 + 10);
  o.force = false;
  Scene e = t;
  e.time.t_end = 0.3;  // t_end is free
  CHECK(double(run_capsule(e, o)["t"]) == 0.3);
}

TEST_CASE("a damaged time series is restored from the checkpoint on resume") {
  const Scene s = tiny("rk2", 0.3);
  const std::string a = tmpdir("ts_full"), b = tmpdir("ts_damaged");
  run_capsule(s, quiet(a));
  RunOptions o = quiet(b);
  o.stop_at = 0.2;
  run_capsule(s, o);
  {
    std::ofstream(b + "/timeseries.csv") << "t,D_xz\n0,zzz\n";  // garbage
  }
  o.stop_at = -1;
  o.resume = true;
  run_capsule(s, o);
  std::vector<std::string> x = csv_lines(a + "/timeseries.csv"), y = csv_lines(b + "/timeseries.csv");
  REQUIRE(x.size() == y.size());
  auto no_wall = [](const std::string& row) {  // the rows without the wall clock (column 13)
    std::string out, cell;
    std::stringstream in(row);
    for (int k = 0; std::getline(in, cell, ','); ++k)
      if (k != 12) out += cell + ",";
    return out;
  };
  for (std::size_t i = 0; i < x.size(); ++i) CHECK(no_wall(x[i]) == no_wall(y[i]));
}

TEST_CASE("an exploding step is detected and retried smaller, failing that the run stops with a summary") {
  Scene s = tiny("euler", 3.0);  // forward Euler far above its stable step
  s.body().shell.G = 0.003;
  s.time.dt = 0.1;
  s.time.dt_min_factor = 1;  // no smaller step allowed: the first explosion ends the run
  const std::string d = tmpdir("explode");
  CHECK_THROWS_WITH_AS(run_capsule(s, quiet(d)), doctest::Contains("try a smaller time.dt"), Error);
  const nlohmann::json j = read_json(d + "/summary.json");
  CHECK(j["status"] == "failed");
  CHECK((j["failure"]["cause"] == "exploding state" || j["failure"]["cause"] == "broken state"));
  CHECK(std::string(j["failure"]["hint"]).find("jfnk") != std::string::npos);
  CHECK(checkpoint_positions(d + "/checkpoint.bin").allFinite());
  // with room to retry: back to the last sound state, smaller steps, the run completes
  s.time.dt_min_factor = 1.0 / 64;
  const nlohmann::json r = run_capsule(s, quiet(tmpdir("explode_retry")));
  CHECK(int(r["retries"]) > 0);
  CHECK(double(r["t"]) == 3.0);
  CHECK(r["checks"]["passed"] == false);  // and it says the result is not to be trusted
}

TEST_CASE("viscosity contrast: after a rollback the next solve starts cold, and the run completes") {
  Scene s = tiny("euler", 3.0);  // as above: explodes, rolls back (the rollback point holds no warm start)
  s.body().shell.G = 0.003;
  s.time.dt = 0.1;
  s.time.dt_min_factor = 1.0 / 64;
  s.flow.lambda = 5.0;
  const nlohmann::json r = run_capsule(s, quiet(tmpdir("explode_retry_lambda5")));
  CHECK(int(r["retries"]) > 0);
  CHECK(double(r["t"]) == 3.0);
  const nlohmann::json& v = r["cost"]["viscous"];
  CHECK(long(v["warm_solves"]) < long(v["solves"]));       // the first solve and those after a rollback
  CHECK(long(v["warm_solves"]) >= long(v["solves"]) - 1 - int(r["retries"]));
  CHECK(double(v["warm_first_residual_mean"]) < 1.0);
}

TEST_CASE("--strict turns a failed run check into a failure exit naming the check") {
  Scene s = tiny("rk2", 0.2);
  s.checks.volume_change = 1e-9;
  const nlohmann::json r = run_capsule(s, quiet(tmpdir("checks_warn")));
  CHECK(r["checks"]["passed"] == false);
  CHECK(r["checks"]["failed"][0]["check"] == "volume_change");
  RunOptions o = quiet(tmpdir("checks_strict"));
  o.strict = true;
  CHECK_THROWS_WITH_AS(run_capsule(s, o), doctest::Contains("run check volume_change failed"), Error);
  CHECK(read_json(o.out + "/summary.json")["failure"]["cause"] == "check");
}

TEST_CASE("dense output: the steps do not depend on the output times, outputs match a state the run passes") {
  Scene s = tiny("rk2", 1.0);
  s.time.adaptive = true;
  s.time.tolerance = 1e-3;
  s.time.output_every = 0.05;
  const std::string a = tmpdir("dense_often"), b = tmpdir("dense_rare");
  const nlohmann::json d = run_capsule(s, quiet(a));
  s.time.output_every = 0.5;
  const nlohmann::json r = run_capsule(s, quiet(b));
  MESSAGE("steps: outputs every 0.05 " << d["steps"] << ", every 0.5 " << r["steps"]);
  CHECK(d["steps"] == r["steps"]);  // steps are not cut to land on output times
  CHECK((checkpoint_positions(a + "/checkpoint.bin") - checkpoint_positions(b + "/checkpoint.bin")).cwiseAbs().maxCoeff() == 0.0);
  CHECK(double(d["final"]["D_xz"]) == double(r["final"]["D_xz"]));
}

TEST_CASE("rkc: second order on the capsule, fewer solves than rk2 on a stiff membrane, adaptive resume bit for bit") {
  // against rk2 at dt / 8 (tiny scene): the error ratio of dt = 0.02 / 0.01 is that of second order
  const OrderRuns ord = order_runs("rkc");
  CHECK(ord.err[0] / ord.err[1] > 3.0);  // second order: 4
  CHECK(ord.err[0] / ord.err[1] < 5.5);
  // a stiff membrane (small G): the explicit midpoint rule is held by stability, rkc is not
  Scene stiff = tiny("rk2", 1.0);
  stiff.body().shell.G = 0.0005;
  stiff.time.adaptive = true;
  stiff.time.tolerance = 1e-4;
  const nlohmann::json s2 = run_capsule(stiff, quiet(tmpdir("rkc_stiff_rk2")));
  stiff.time.integrator = "rkc";
  const std::string a = tmpdir("rkc_stiff_full"), b = tmpdir("rkc_stiff_split");
  const nlohmann::json sc = run_capsule(stiff, quiet(a));
  MESSAGE("stiff, adaptive, tol 1e-4: rk2 " << s2["cost"]["uniform_solves_this_process"] << " solves, rkc "
                                             << sc["cost"]["uniform_solves_this_process"] << " (D " << s2["final"]["D_xz"]
                                             << " / " << sc["final"]["D_xz"] << ")");
  CHECK(long(sc["cost"]["uniform_solves_this_process"]) * 3 < 2 * long(s2["cost"]["uniform_solves_this_process"]));
  Scene fine = stiff;  // reference: rk2 at a fixed step well inside its stability limit
  fine.time.integrator = "rk2";
  fine.time.adaptive = false;
  fine.time.dt = 0.001;
  const nlohmann::json sf = run_capsule(fine, quiet(tmpdir("rkc_stiff_ref")));
  const double D = sf["final"]["D_xz"], e2 = std::fabs(double(s2["final"]["D_xz"]) - D),
               ec = std::fabs(double(sc["final"]["D_xz"]) - D);
  MESSAGE("|D - D_ref|: rk2 " << e2 << ", rkc " << ec << " (D_ref " << D << ")");
  CHECK(ec < 1e-5);
  // interrupted after 4 steps and resumed: bit for bit (the spectral radius and its vector are in
  // the checkpoint; the kept end-of-step velocity is recomputed, to the same bits)
  stiff.time.refresh_every = 3;
  RunOptions again = quiet(a);
  again.overwrite = true;  // (a new run into a directory that holds one)
  run_capsule(stiff, again);
  CHECK((run_interrupted(stiff, b, 4) - checkpoint_positions(a + "/checkpoint.bin")).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("several bodies: two capsules a half box apart are images of each other, per-body outputs") {
  // periodic in x with period 10: capsules at x = 2.5 and 7.5 see the same surroundings
  Scene s = tiny("rk2");
  s.bodies = {s.body(), s.body()};
  s.body(0).center = Vec3{2.5, 5, 0};
  s.body(1).center = Vec3{7.5, 5, 0};
  const std::string d = tmpdir("two_bodies");
  const nlohmann::json r = run_capsule(s, quiet(d));
  REQUIRE(r["bodies"].size() == 2);
  const double D0 = r["bodies"][0]["final"]["D_xz"], D1 = r["bodies"][1]["final"]["D_xz"];
  MESSAGE("D of the two bodies: " << D0 << ", " << D1);
  CHECK(std::abs(D0 - D1) < 1e-12 * D0);
  CHECK(double(r["bodies"][1]["final"]["centroid"][0]) - double(r["bodies"][0]["final"]["centroid"][0]) ==
        doctest::Approx(5.0).epsilon(1e-10));
  CHECK(r["markers"] == 2 * 162);
  std::ifstream ts(d + "/timeseries.csv");
  std::string header, row;
  std::getline(ts, header);
  std::getline(ts, row);
  CHECK(header.rfind("t,body,D_xz", 0) == 0);
  CHECK(row.rfind("0,0,", 0) == 0);
  // resumed bit for bit, each body's section from the checkpoint
  const std::string b = tmpdir("two_bodies_split");
  CHECK((run_interrupted(s, b, 3) - checkpoint_positions(d + "/checkpoint.bin")).cwiseAbs().maxCoeff() == 0.0);
}

// The last row's value of a column of a CSV file.
static double last_value(const std::string& path, const std::string& column) {
  std::ifstream in(path);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line)) last = line;
  std::stringstream h(header), r(last);
  std::string name, value;
  while (std::getline(h, name, ',') && std::getline(r, value, ','))
    if (name == column) return std::stod(value);
  FAIL("no column " << column << " in " << path);
  return 0;
}

TEST_CASE("particle stress: a stiff capsule's intrinsic viscosity falls towards Einstein's 5/2 under refinement") {
  // G = 0.02: nearly rigid, [eta] -> 5/2 as G -> 0 (the boundary integrals: 2.49 + O(G^2)); the
  // regularised force's stresslet lies above it and converges at about first order in the grid
  // spacing (docs/validation/suspension.md): the gap to 5/2 must shrink at least as h
  double S[2];
  const int n[2] = {32, 48};
  for (int i = 0; i < 2; ++i) {
    Scene s = tiny("rk2", 1.0);
    s.flow.n = n[i];
    s.body().refine = 2 + i;
    s.body().shell.G = 0.02;
    s.time.adaptive = true;
    s.time.stress = true;
    s.time.output_every = 0.5;
    const std::string d = tmpdir("stress_n" + std::to_string(n[i]));
    run_capsule(s, quiet(d));
    S[i] = last_value(d + "/timeseries.csv", "S_xz");
    CHECK(last_value(d + "/suspension.csv", "effective_viscosity") ==
          doctest::Approx(1 + S[i] * last_value(d + "/suspension.csv", "volume_fraction")).epsilon(1e-8));
  }
  const double ratio = (S[1] - 2.5) / (S[0] - 2.5);
  MESSAGE("S_xz / (mu gammadot V): " << S[0] << " (32^3), " << S[1] << " (48^3); gap to 5/2 shrinks by " << ratio);
  CHECK(S[1] > 2.5);
  CHECK(ratio < 32.0 / 48.0);  // (at least first order)
}

TEST_CASE("periodic seams: a body straddling x = 0 moves as the same body in the middle of the box") {
  // a shift by a whole number of cells (5 = 8 cells of 0.625) leaves the discrete problem unchanged
  Scene s = tiny("rk2");
  s.body().center = Vec3{5, 5, 0};
  const nlohmann::json mid = run_capsule(s, quiet(tmpdir("seam_mid")));
  s.body().center = Vec3{0, 5, 0};  // half the capsule at x < 0 (unwrapped), its kernel wraps to x ~ 10
  const nlohmann::json seam = run_capsule(s, quiet(tmpdir("seam_edge")));
  const double Dm = mid["final"]["D_xz"], Ds = seam["final"]["D_xz"];
  const double dx = double(seam["bodies"][0]["final"]["centroid"][0]) - double(mid["bodies"][0]["final"]["centroid"][0]);
  MESSAGE("D: middle " << Dm << ", across the seam " << Ds << "; centroid x difference " << dx);
  CHECK(std::abs(Dm - Ds) < 1e-10);
  CHECK(dx == doctest::Approx(-5.0).epsilon(1e-10));
}

TEST_CASE("grids of any shape: a longer periodic box and more cells change D only by the images' effect") {
  Scene s = tiny("rk2");
  const nlohmann::json cube = run_capsule(s, quiet(tmpdir("grid_cube")));
  s.flow.ny = 24;
  s.flow.ly = 15;  // the same spacing, a longer period in y
  const nlohmann::json lng = run_capsule(s, quiet(tmpdir("grid_long")));
  MESSAGE("D(0.2): 16^3 on 10^3 " << cube["final"]["D_xz"] << ", 16x24x16 on 10x15x10 " << lng["final"]["D_xz"]);
  CHECK(lng["grid_cells"][1] == 24);
  CHECK(std::abs(double(lng["final"]["D_xz"]) - double(cube["final"]["D_xz"])) < 2e-3);
}

TEST_CASE("background flows: with none, a capsule at rest stays at rest") {
  Scene s = tiny("rk2");
  s.flow.background = "none";
  const nlohmann::json r = run_capsule(s, quiet(tmpdir("no_background")));
  CHECK(r["background"] == "none");
  CHECK(std::abs(double(r["final"]["D_xz"])) < 1e-10);
  CHECK(std::abs(double(r["bodies"][0]["final"]["centroid"][0]) - 5.0) < 1e-12);
}

TEST_CASE("flow-field output: the field the markers move in, the shear far off, the run's numbers unchanged") {
  Scene s = tiny("rk2", 0.2);
  const std::string d = tmpdir("flow_state");
  run_capsule(s, quiet(d));
  const Points X = checkpoint_positions(d + "/checkpoint.bin");  // a deformed capsule: the membrane pulls
  BodySet bodies(s);
  const std::unique_ptr<Physics> physics = make_ib_physics(s, bodies, RunContext{tmpdir("flow_probe"), false});
  fluid::MacField u;
  fluid::Field p;
  const fluid::Grid* g = physics->flow_field(X, u, p);
  REQUIRE(g);
  Points U, Uf;  // the markers' velocity from the run's model, and interpolated from the output field
  physics->model().velocity(X, 0.02, U);
  interpolate(Stencil(*g, X, "marker", parse_kernel(s.flow.kernel.c_str())), u, Uf);
  const double du = (U - Uf).cwiseAbs().maxCoeff() / U.cwiseAbs().maxCoeff();
  double far = 0;  // the column x = 0, y = 0, far from the capsule at the box centre: u = z but for its disturbance
  for (int k = 0; k < g->nz; ++k) far = std::max(far, std::abs(u.u[g->idx(0, 0, k)] - g->pos(fluid::Comp::U, 0, 0, k)[2]));
  MESSAGE("markers' velocity: model vs output field " << du << " (relative); largest |u - z| in the far column " << far);
  CHECK(du < 1e-10);  // the run's window solve against the output's whole-box solve: the same field where the markers are
  CHECK(far > 1e-6);  // a disturbance, and a small one
  CHECK(far < 0.05);
  s.time.output_every = 0.1;
  const std::string a = tmpdir("flow_on"), b = tmpdir("flow_off");
  s.time.flow_every = 0.1;
  s.time.flow_region = "box";
  run_capsule(s, quiet(a));
  s.time.flow_every = 0;
  run_capsule(s, quiet(b));
  CHECK(fs::exists(a + "/flow/flow_00002.vti"));
  CHECK(fs::exists(a + "/flow.pvd"));
  CHECK((checkpoint_positions(a + "/checkpoint.bin") - checkpoint_positions(b + "/checkpoint.bin")).cwiseAbs().maxCoeff() == 0.0);
}
