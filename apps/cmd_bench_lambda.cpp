// capsflow bench lambda — what a viscosity contrast costs in a capsule run: the scene (default the
// main job's: G = 0.1 sphere, adaptive explicit midpoint, set the size with --set) at lambda = 1 and
// at each --lambda, its wall time against the lambda = 1 run, uniform solves per evaluation, the
// steady D and theta, and their difference to a tight-tolerance reference at the same lambda
// (flow.viscous_tol = 1e-10); optionally (--savings) the same runs without the warm start, without
// the window, and with the previous fixed tolerance 1e-8, to measure what each saves. Runs are
// interleaved and repeated (--repeats), medians reported; the machine is shared, so the process's CPU
// time (all threads) is reported beside the wall time and its ratio is the robust one. The tight
// references run once (they measure the accuracy, not the time). One thread, as `capsflow shear`
// by default (every OpenMP loop, the shell's too).
//
//   capsflow bench lambda --set flow.n=64 --set capsule.refine=3 --t-end 10
//   capsflow bench lambda --lambda 5 --t-end 2 --savings --json
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <nlohmann/json.hpp>

#include "apps/command.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "coupling/run/simulation.hpp"
#include "fluid/threads.hpp"

namespace capsflow::app {
namespace {

struct Args {
  std::string scene = std::string(CAPSFLOW_SOURCE_DIR) + "/apps/scenes/sphere_nh_G0.1.toml", out = "out/bench_lambda";
  std::vector<std::string> overrides;
  std::vector<double> lambdas = {0.2, 5, 10};
  double t_end = 10.0;
  int repeats = 1;
  bool savings = false, json = false;
};

struct Result {
  std::string config;
  double lambda = 1, wall = 0, cpu = 0, D = 0, theta = 0, dD = 0, dtheta = 0, per_eval = 0, ratio = 0, ratio_cpu = 0;
  long evaluations = 0, uniform = 0;
  bool steady = false;  // by the run's own criterion (summary.json "steady")
  bool reference = false;
};

nlohmann::json run_one(coupling::Scene s, const std::string& dir) {
  coupling::RunOptions o;
  o.out = dir;
  o.progress = false;
  o.warn = false;  // (the configurations vary the scene's settings on purpose)
  o.overwrite = true;  // (one run directory for every configuration)
  return coupling::run_capsule(s, o);
}

double cpu_seconds() {  // this process's CPU time, all threads (the machine is shared: wall time is not)
  rusage r{};
  getrusage(RUSAGE_SELF, &r);
  return double(r.ru_utime.tv_sec + r.ru_stime.tv_sec) + 1e-6 * double(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

void run(const Args& a) {
#ifdef _OPENMP
  omp_set_num_threads(fluid::threads());  // (the shell's and the diagnostics' loops: one thread, as a run)
#endif
  coupling::Scene base = coupling::load_scene(a.scene);
  coupling::apply_overrides(base, a.overrides);
  base.time.t_end = a.t_end;
  base.time.vtk_every = 0;
  struct Config {
    std::string name;
    double lambda;
    void (*edit)(coupling::Scene&);
    bool reference = false;  // the tight-tolerance run the others at its lambda are compared with
  };
  std::vector<Config> cfg = {{"lambda=1", 1.0, [](coupling::Scene&) {}}};
  for (double l : a.lambdas) {
    cfg.push_back({"default", l, [](coupling::Scene&) {}});
    cfg.push_back({"reference (tol 1e-10)", l, [](coupling::Scene& s) { s.flow.viscous_tol = 1e-10; }, true});
    if (a.savings) {
      cfg.push_back({"no warm start", l, [](coupling::Scene& s) { s.flow.viscous_warm = false; }});
      cfg.push_back({"no window", l, [](coupling::Scene& s) { s.flow.window = false; }});
      cfg.push_back({"tol 1e-8 (previous)", l, [](coupling::Scene& s) { s.flow.viscous_tol = 1e-8; }});
    }
  }
  std::vector<std::vector<double>> walls(cfg.size()), cpus(cfg.size());
  std::vector<nlohmann::json> last(cfg.size());
  for (int r = 0; r < a.repeats; ++r)
    for (std::size_t i = 0; i < cfg.size(); ++i) {  // interleaved: the load affects every configuration alike
      if (r > 0 && cfg[i].reference) continue;  // the references once (accuracy, not time)
      coupling::Scene s = base;
      s.flow.lambda = cfg[i].lambda;
      cfg[i].edit(s);
      std::ostringstream dir;
      dir << a.out << "/run" << i;
      const double c0 = cpu_seconds();
      last[i] = run_one(s, dir.str());
      cpus[i].push_back(cpu_seconds() - c0);
      walls[i].push_back(double(last[i]["cost"]["wall_seconds"]));
      if (!a.json) std::cerr << "  " << cfg[i].name << " lambda = " << cfg[i].lambda << ": " << walls[i].back() << " s\n";
    }
  std::vector<Result> out;
  const double w1 = median(walls[0]), c1 = median(cpus[0]);
  for (std::size_t i = 0; i < cfg.size(); ++i) {
    Result q;
    q.config = cfg[i].name;
    q.lambda = cfg[i].lambda;
    q.reference = cfg[i].reference;
    q.wall = median(walls[i]);
    q.ratio = q.wall / w1;
    q.cpu = median(cpus[i]);
    q.ratio_cpu = q.cpu / c1;
    // the mean over the run's last 20 % (a run that is not yet steady by its criterion reports no
    // "steady" value, but the window mean compares like with like across the configurations)
    q.D = last[i]["steady"]["window_mean"]["D_xz"];
    q.theta = last[i]["steady"]["window_mean"]["theta_rad"];
    q.steady = last[i]["steady"]["steady"];
    q.evaluations = last[i]["cost"]["fluid_solves"];
    q.uniform = last[i]["cost"]["uniform_solves_this_process"];
    q.per_eval = double(q.uniform) / double(std::max(1L, q.evaluations));
    out.push_back(q);
  }
  for (Result& q : out) {  // against the tight reference at the same lambda
    for (const Result& r : out)
      if (r.lambda == q.lambda && r.reference) {
        q.dD = q.D - r.D;
        q.dtheta = q.theta - r.theta;
      }
  }
  nlohmann::json j = nlohmann::json::array();
  for (const Result& q : out)
    j.push_back({{"config", q.config}, {"lambda", q.lambda}, {"wall_seconds", q.wall}, {"ratio_to_lambda1", q.ratio},
                 {"cpu_seconds", q.cpu}, {"cpu_ratio_to_lambda1", q.ratio_cpu},
                 {"mean_D_last_20pct", q.D}, {"mean_theta_last_20pct", q.theta}, {"steady", q.steady}, {"D_minus_reference", q.dD},
                 {"theta_minus_reference", q.dtheta}, {"evaluations", q.evaluations}, {"uniform_solves", q.uniform},
                 {"uniform_solves_per_evaluation", q.per_eval}, {"repeats", a.repeats}});
  write_atomic(a.out + "/bench_lambda.json", j.dump(2) + "\n");
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "config                   lambda   wall[s]  /lambda=1   cpu[s]  /lambda=1  solves/eval   D (last 20%)   D - ref    theta - ref\n";
  for (const Result& q : out)
    std::cout << std::left << std::setw(24) << q.config << std::right << std::setw(7) << q.lambda << std::fixed
              << std::setprecision(1) << std::setw(10) << q.wall << std::setprecision(2) << std::setw(11) << q.ratio
              << std::setprecision(1) << std::setw(9) << q.cpu << std::setprecision(2) << std::setw(11) << q.ratio_cpu
              << std::setw(13) << q.per_eval << std::setprecision(5) << std::setw(11) << q.D << std::scientific
              << std::setprecision(1) << std::setw(11) << q.dD << std::setw(13) << q.dtheta << std::defaultfloat << "\n";
  std::cout << "wrote " << a.out << "/bench_lambda.json\n";
}

RegisterCommand reg("bench lambda", "cost of a viscosity contrast in a capsule run (against lambda = 1), accuracy vs a tight reference",
                    [](CLI::App& sub) {
                      static Args a;
                      sub.add_option("scene", a.scene, "scene file (default: the G = 0.1 sphere)");
                      sub.add_option("--set", a.overrides, "override a scene key, e.g. --set flow.n=64");
                      sub.add_option("--lambda", a.lambdas, "viscosity ratios besides 1")->delimiter(',');
                      sub.add_option("--t-end", a.t_end, "end time of every run");
                      sub.add_option("--repeats", a.repeats, "interleaved repeats (median wall time)");
                      sub.add_flag("--savings", a.savings, "also without warm start, without window, with tolerance 1e-8");
                      sub.add_option("--out", a.out, "directory for the runs and bench_lambda.json");
                      sub.add_flag("--json", a.json, "print JSON");
                      sub.callback([] { run(a); });
                    });

}  // namespace
}  // namespace capsflow::app
