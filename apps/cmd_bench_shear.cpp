// capsflow bench shear — cost against accuracy of the coupled capsule run: per time integrator
// (explicit, adaptive, the paper's implicit midpoint by JFNK, preconditioned) and for the paper's
// fluid scheme, wall time, fluid solves per step and the error of the final D against a small-step
// reference on the same grid; the speed-up at equal accuracy; the largest stable time step,
// explicit vs implicit. Neo-Hookean sphere in shear (apps/scenes/sphere_nh_G0.1.toml by default).
//
//   capsflow bench shear                                # t = 2 at 32^3, 642 nodes; dt search at G = 0.1, 0.0125
//   capsflow bench shear --t-end 10 --set flow.n=64 --set capsule.refine=3 --json
//   capsflow bench shear --accuracy 1e-3 --tolerance 1e-3 --no-dt-search
//   capsflow bench shear --split --threads 1,2 --repeats 3 --t-end 10 --set flow.n=64 --set capsule.refine=3
// Every run reports its wall-time split (fluid, spread_interp, shell, contact, diagnostics, io, other);
// --split runs only the scene's own configuration, threads interleaved, and prints the medians.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/command.hpp"
#include "apps/option_checks.hpp"
#include "common/error.hpp"
#include "common/profile.hpp"
#include "common/timer.hpp"
#include "coupling/run/simulation.hpp"
#include "fluid/threads.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace capsflow::app {
namespace {

struct Args {
  std::string scene = std::string(CAPSFLOW_SOURCE_DIR) + "/apps/scenes/sphere_nh_G0.1.toml", out = "out/bench_shear";
  std::vector<std::string> overrides;
  double t_end = 2.0;
  std::vector<double> dt_G = {0.1, 0.0125};
  double dt_start = 0.005, dt_search_t = 2.0;
  bool no_cost = false;
  double accuracy = 1e-3;   // |D - D_ref| at t_end for "equal accuracy"
  double tolerance = 1e-3;  // local error tolerance of the adaptive runs
  bool json = false, no_dt_search = false;
  bool split = false;        // only the scene's configuration, per thread count
  std::vector<int> threads;  // empty: leave the thread counts alone
  int repeats = 3;
};

// fluid threads and the OpenMP default (the shell's loops) together
void set_threads(int t) {
  fluid::set_threads(t);
#ifdef _OPENMP
  omp_set_num_threads(t);
#endif
}

coupling::Scene base_scene(const Args& a) {
  coupling::Scene s = coupling::load_scene(a.scene);
  coupling::apply_overrides(s, a.overrides);
  s.time.t_end = a.t_end;
  s.time.vtk_every = 0;
  return s;
}

// The run's summary plus its wall-time split: seconds per phase (common/profile.hpp); "other" is
// the loop's wall time minus the phases (integrator, volume correction, bookkeeping).
nlohmann::json run_one(coupling::Scene s, const std::string& dir) {
  coupling::RunOptions o;
  o.out = dir;
  o.progress = false;
  o.warn = false;  // (the configurations vary the scene's settings on purpose)
  o.overwrite = true;  // (one run directory for every configuration)
  profile::reset();
  nlohmann::json r = coupling::run_capsule(s, o);
  const profile::Totals t = profile::totals();
  double sum = 0;
  for (int p = 0; p < profile::kPhases; ++p) {
    r["split"][std::string(profile::name(p)) + "_s"] = t.seconds[p];
    sum += t.seconds[p];
  }
  r["split"]["other_s"] = double(r["cost"]["wall_seconds"]) - sum;
  return r;
}

// Stable = completes without a retry and keeps |dV/V| below 2 %.
bool stable(const coupling::Scene& s, const std::string& dir) {
  coupling::Scene t = s;
  t.time.dt_min_factor = 1.0;  // no retries: a failure is an instability
  try {
    const nlohmann::json r = run_one(t, dir);
    return double(r["max_abs_volume_change"]) < 0.02 && r["retries"] == 0;
  } catch (const Error&) {
    return false;
  }
}

struct Config {
  std::string name, integrator, scheme = "fast";
  double Re = 0, dt_factor = 1;
  bool adaptive = false;
};

nlohmann::json measure(const coupling::Scene& base, const Config& c, const Args& a, double D_ref) {
  coupling::Scene s = base;
  s.time.integrator = c.integrator;
  s.flow.scheme = c.scheme;
  s.flow.Re = c.Re;
  s.time.dt = base.time.dt * c.dt_factor;
  s.time.adaptive = c.adaptive;
  if (c.adaptive) s.time.tolerance = a.tolerance;
  const nlohmann::json r = run_one(s, a.out + "/run");
  const double D = r["final"]["D_xz"];
  return {{"integrator", c.integrator}, {"scheme", c.scheme}, {"Re", c.Re}, {"dt", s.time.dt}, {"adaptive", c.adaptive},
          {"mean_dt", r["mean_dt"]}, {"wall_seconds", r["cost"]["wall_seconds"]},
          {"fluid_solves_per_step", r["cost"]["fluid_solves_per_step"]}, {"fluid_solves", r["cost"]["fluid_solves"]},
          {"newton_per_step", r["cost"]["newton_per_step"]}, {"krylov_per_step", r["cost"]["krylov_per_step"]},
          {"final_D", D}, {"D_error", std::abs(D - D_ref)}, {"max_abs_volume_change", r["max_abs_volume_change"]},
          {"split", r["split"]}};
}

void print_row(const std::string& name, const nlohmann::json& m) {
  std::cout << "  " << std::left << std::setw(34) << name << std::right << std::fixed << std::setprecision(2)
            << std::setw(9) << double(m["wall_seconds"]) << std::setw(9) << double(m["fluid_solves_per_step"])
            << std::setw(9) << double(m["mean_dt"]) << std::setprecision(4) << std::setw(9) << double(m["final_D"])
            << std::scientific << std::setprecision(1) << std::setw(10) << double(m["D_error"]) << std::defaultfloat << "\n";
}

void cost_table(const Args& a, const coupling::Scene& base, nlohmann::json& out) {
  // reference: the same grid and mesh, Stokes, explicit midpoint at dt/8 (time error ~1e-6 in D)
  coupling::Scene rs = base;
  rs.time.integrator = "rk2";
  rs.time.adaptive = false;
  rs.time.dt = base.time.dt / 8;
  rs.time.output_every = std::max(base.time.output_every, rs.time.dt);
  const nlohmann::json ref = run_one(rs, a.out + "/reference");
  const double D_ref = ref["final"]["D_xz"];
  out["reference"] = {{"integrator", "rk2"}, {"dt", rs.time.dt}, {"final_D", D_ref}, {"wall_seconds", ref["cost"]["wall_seconds"]}};
  out["accuracy"] = a.accuracy;
  if (!a.json)
    std::cout << "coupled run cost: " << base.body().shape << ", G = " << base.body().shell.G << ", grid " << base.flow.n << "^3, t = 0.." << a.t_end
              << ", dt = " << base.time.dt << "; D error against rk2 at dt/8 (D_ref = " << std::setprecision(6) << D_ref << ")\n"
              << "  configuration                      wall [s] solves/st  mean dt  final D   |D-Dref|\n";
  // (a) explicit, (c) ours, (b) the paper's update on the fast Stokes path, adaptive variants
  const std::vector<Config> ours = {{"euler", "euler"},
                                    {"rk2", "rk2"},
                                    {"rk2, adaptive", "rk2", "fast", 0, 1, true},
                                    {"rkc", "rkc"},
                                    {"rkc, adaptive", "rkc", "fast", 0, 1, true},
                                    {"jfnk", "jfnk"},
                                    {"jfnk, adaptive", "jfnk", "fast", 0, 1, true},
                                    {"preconditioned", "preconditioned"}};
  std::string fastest;
  double fastest_wall = 0;
  for (const Config& c : ours) {
    const nlohmann::json m = measure(base, c, a, D_ref);
    out["integrators"][c.name] = m;
    if (!a.json) print_row(c.name, m);
    if (double(m["D_error"]) <= a.accuracy && (fastest.empty() || double(m["wall_seconds"]) < fastest_wall)) {
      fastest = c.name;
      fastest_wall = m["wall_seconds"];
    }
  }
  // the paper's configuration: implicit midpoint (JFNK) on the projection/ADI scheme at Re = 0.01,
  // at dt, dt/2, ... until its D error meets the accuracy (its splitting error falls with dt);
  // and the same update on the unsteady fast path at Re = 0.01
  double paper_wall = 0;
  for (double f = 1; f >= 1.0 / 8 - 1e-12; f *= 0.5) {
    const Config c{"jfnk + paper scheme, Re=0.01, dt/" + std::to_string(int(std::lround(1 / f))), "jfnk", "paper", 0.01, f};
    const nlohmann::json m = measure(base, c, a, D_ref);
    out["paper_configuration"].push_back(m);
    if (!a.json) print_row(c.name, m);
    if (double(m["D_error"]) <= a.accuracy) {
      paper_wall = m["wall_seconds"];
      break;
    }
  }
  {
    const Config c{"jfnk + fast unsteady, Re=0.01", "jfnk", "fast", 0.01};
    const nlohmann::json m = measure(base, c, a, D_ref);
    out["schemes"]["jfnk + fast unsteady, Re=0.01"] = m;
    if (!a.json) print_row(c.name, m);
  }
  out["equal_accuracy"] = {{"accuracy", a.accuracy}, {"fastest", fastest}, {"fastest_wall_seconds", fastest_wall},
                           {"paper_wall_seconds", paper_wall},
                           {"speedup", fastest_wall > 0 && paper_wall > 0 ? paper_wall / fastest_wall : 0.0}};
  if (!a.json) {
    std::cout << std::setprecision(3) << "at equal accuracy (|D - D_ref| <= " << a.accuracy << "): fastest " << (fastest.empty() ? "(none)" : fastest)
              << " " << fastest_wall << " s";
    if (paper_wall > 0 && fastest_wall > 0) std::cout << ", paper's configuration " << paper_wall << " s: " << paper_wall / fastest_wall << "x";
    else std::cout << ", the paper's configuration did not reach it down to dt/8";
    std::cout << "\n";
  }
}

// The scene's own configuration at each thread count, the counts interleaved in every repeat (the
// machine is shared: compare within one run); medians of the wall time and of each phase.
void split_table(const Args& a, const coupling::Scene& base, nlohmann::json& out) {
  const std::vector<int> threads = a.threads.empty() ? std::vector<int>{fluid::threads()} : a.threads;
  const std::vector<std::string> cols = {"wall", "fluid", "spread_interp", "shell", "contact", "diagnostics", "io", "other"};
  std::vector<std::vector<std::vector<double>>> v(threads.size(), std::vector<std::vector<double>>(cols.size()));
  std::vector<nlohmann::json> last(threads.size());
  for (int rep = 0; rep < a.repeats; ++rep)
    for (std::size_t i = 0; i < threads.size(); ++i) {
      set_threads(threads[i]);
      const nlohmann::json r = run_one(base, a.out + "/split");
      v[i][0].push_back(r["cost"]["wall_seconds"]);
      for (std::size_t c = 1; c < cols.size(); ++c) v[i][c].push_back(r["split"][cols[c] + "_s"]);
      last[i] = r;
    }
  if (!a.json)
    std::cout << "wall-time split (median of " << a.repeats << ", threads interleaved): " << base.body().shape << ", G = " << base.body().shell.G
              << ", grid " << base.flow.n << "^3, " << long(last[0]["nodes"]) << " nodes, t = 0.." << a.t_end << ", " << base.time.integrator
              << (base.time.adaptive ? " adaptive" : "") << "\n  threads" << std::setw(9) << "wall [s]";
  if (!a.json) {
    for (std::size_t c = 1; c < cols.size(); ++c) std::cout << std::setw(15) << cols[c];
    std::cout << std::setw(8) << "steps" << std::setw(8) << "solves" << std::setw(10) << "final D" << std::setw(9) << "speedup\n";
  }
  const double w1 = median(v[0][0]);
  for (std::size_t i = 0; i < threads.size(); ++i) {
    nlohmann::json row = {{"threads", threads[i]}, {"repeats", a.repeats}, {"steps", last[i]["steps"]},
                          {"fluid_solves", last[i]["cost"]["fluid_solves"]}, {"final_D", last[i]["final"]["D_xz"]}};
    for (std::size_t c = 0; c < cols.size(); ++c) {
      row[cols[c] + "_s"] = median(v[i][c]);
      row[cols[c] + "_all_s"] = v[i][c];
    }
    row["speedup"] = w1 / median(v[i][0]);
    out["split"].push_back(row);
    if (a.json) continue;
    std::cout << "  " << std::setw(7) << threads[i] << std::fixed << std::setprecision(2) << std::setw(9) << median(v[i][0]);
    for (std::size_t c = 1; c < cols.size(); ++c) std::cout << std::setw(15) << median(v[i][c]);
    std::cout << std::setw(8) << long(last[i]["steps"]) << std::setw(8) << long(last[i]["cost"]["fluid_solves"]) << std::setprecision(5)
              << std::setw(10) << double(last[i]["final"]["D_xz"]) << std::setprecision(2) << std::setw(8)
              << w1 / median(v[i][0]) << std::defaultfloat << "\n";
  }
}

void run(const Args& a) {
  nlohmann::json out;
  const coupling::Scene base = base_scene(a);
  if (a.split) {
    split_table(a, base, out);
    if (a.json) std::cout << out.dump(2) << "\n";
    return;
  }
  if (!a.threads.empty()) set_threads(a.threads[0]);
  if (!a.no_cost) cost_table(a, base, out);
  if (!a.no_dt_search) {
    if (!a.json)
      std::cout << "largest stable dt (doubling from " << a.dt_start << "; stable = no failure, |dV/V| < 2 %, t = 0..max(" << a.dt_search_t << ", 40 dt))\n";
    for (double G : a.dt_G) {
      for (const std::string k : {"euler", "rk2", "jfnk"}) {
        double best = 0;
        for (double dt = a.dt_start; dt <= 1.0 + 1e-12; dt *= 2) {
          coupling::Scene s = base;
          s.body().shell.G = G;
          s.time.integrator = k;
          s.time.adaptive = false;  // the fixed step is what is tested
          s.time.dt = dt;
          s.time.t_end = std::max(a.dt_search_t, 40 * dt);  // at least 40 steps: time for an instability to grow
          s.time.output_every = std::max(dt, base.time.output_every);
          if (!stable(s, a.out + "/dt_search")) break;
          best = dt;
        }
        out["stable_dt"][k][std::to_string(G)] = best;
        if (!a.json) std::cout << "  G = " << G << "  " << std::left << std::setw(6) << k << std::right << " dt_max = " << best << "\n";
      }
    }
  }
  if (a.json) std::cout << out.dump(2) << "\n";
}

const RegisterCommand reg("bench shear", "cost against accuracy per integrator and fluid scheme, and the largest stable dt, of a capsule run", [](CLI::App& sub) {
  auto a = std::make_shared<Args>();
  sub.add_option("--scene", a->scene, "scene file")->capture_default_str();
  sub.add_option("--set", a->overrides, "override a scene key: section.key=value");
  sub.add_option("--t-end", a->t_end, "simulated time per run")->check(option_checks::positive())->capture_default_str();
  sub.add_option("--dt-G", a->dt_G, "G values of the stable-dt search")->check(option_checks::positive())->delimiter(',')->capture_default_str();
  sub.add_option("--out", a->out, "scratch directory for the runs")->capture_default_str();
  sub.add_option("--accuracy", a->accuracy, "D error that counts as equal accuracy")->check(option_checks::positive())->capture_default_str();
  sub.add_option("--tolerance", a->tolerance, "local error tolerance of the adaptive runs")->check(option_checks::positive())->capture_default_str();
  sub.add_option("--dt-start", a->dt_start, "first dt of the stable-dt search (doubled)")->check(option_checks::positive())->capture_default_str();
  sub.add_option("--dt-search-t", a->dt_search_t, "simulated time per run of the stable-dt search")->check(option_checks::positive())->capture_default_str();
  sub.add_flag("--no-cost", a->no_cost, "skip the cost/accuracy table (stable-dt search only)");
  sub.add_flag("--no-dt-search", a->no_dt_search, "skip the stable-dt search");
  sub.add_flag("--json", a->json, "print one JSON object");
  sub.add_flag("--split", a->split, "only the scene's configuration: wall-time split per thread count");
  sub.add_option("--threads", a->threads, "thread counts (fluid and OpenMP; --split: each, interleaved)")->delimiter(',');
  sub.add_option("--repeats", a->repeats, "--split: runs per thread count (medians)")->capture_default_str();
  sub.callback([a] { run(*a); });
});

}  // namespace
}  // namespace capsflow::app
