// capsflow bench shear — cost of the coupled capsule run per time integrator (wall time, fluid
// solves per step, Newton/Krylov iterations) and the largest stable time step, explicit vs
// implicit, on the neo-Hookean sphere in shear (scene apps/scenes/sphere_nh_G0.1.toml by default).
//
//   capsflow bench shear                                # t = 2 at 32^3, 642 nodes; dt search at G = 0.1, 0.0125
//   capsflow bench shear --t-end 10 --set flow.n=64 --set capsule.refine=3 --json
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <tuple>

#include <nlohmann/json.hpp>

#include "apps/command.hpp"
#include "common/error.hpp"
#include "coupling/capsule_run.hpp"

namespace capsflow::app {
namespace {

struct Args {
  std::string scene = std::string(CAPSFLOW_SOURCE_DIR) + "/apps/scenes/sphere_nh_G0.1.toml", out = "out/bench_shear";
  std::vector<std::string> overrides;
  double t_end = 2.0;
  std::vector<double> dt_G = {0.1, 0.0125};
  bool json = false, no_dt_search = false;
};

coupling::Scene base_scene(const Args& a) {
  coupling::Scene s = coupling::load_scene(a.scene);
  for (const auto& o : a.overrides) coupling::apply_override(s, o);
  s.t_end = a.t_end;
  s.vtk_every = 0;
  return s;
}

nlohmann::json run_one(coupling::Scene s, const std::string& dir) {
  coupling::RunOptions o;
  o.out = dir;
  o.progress = false;
  o.plots = false;
  return coupling::run_capsule(s, o);
}

// Stable = completes without a retry and keeps |dV/V| below 2 %.
bool stable(const coupling::Scene& s, const std::string& dir) {
  coupling::Scene t = s;
  t.dt_min_factor = 1.0;  // no retries: a failure is an instability
  try {
    const nlohmann::json r = run_one(t, dir);
    return double(r["max_abs_volume_change"]) < 0.02 && r["retries"] == 0;
  } catch (const Error&) {
    return false;
  }
}

void run(const Args& a) {
  nlohmann::json out;
  const coupling::Scene base = base_scene(a);
  if (!a.json)
    std::cout << "coupled run cost: " << base.shape << ", G = " << base.G << ", grid " << base.n << "^3, t = 0.." << a.t_end
              << ", dt = " << base.dt << "\n  integrator        wall [s]   solves/step   newton/step   krylov/step   final D\n";
  for (const std::string k : {"euler", "rk2", "jfnk", "preconditioned"}) {
    coupling::Scene s = base;
    s.integrator = k;
    const nlohmann::json r = run_one(s, a.out + "/" + k);
    out["integrators"][k] = {{"wall_seconds", r["cost"]["wall_seconds"]},
                             {"fluid_solves_per_step", r["cost"]["fluid_solves_per_step"]},
                             {"newton_per_step", r["cost"]["newton_per_step"]},
                             {"krylov_per_step", r["cost"]["krylov_per_step"]},
                             {"final_D", r["final"]["D_xz"]},
                             {"max_abs_volume_change", r["max_abs_volume_change"]}};
    if (!a.json)
      std::cout << "  " << std::left << std::setw(16) << k << std::right << std::fixed << std::setprecision(2)
                << std::setw(10) << double(r["cost"]["wall_seconds"]) << std::setw(14)
                << double(r["cost"]["fluid_solves_per_step"]) << std::setw(14) << double(r["cost"]["newton_per_step"])
                << std::setw(14) << double(r["cost"]["krylov_per_step"]) << std::setprecision(4) << std::setw(10)
                << double(r["final"]["D_xz"]) << "\n";
  }
  // the paper's configuration: implicit midpoint (JFNK) on the projection/ADI scheme at Re = 0.01,
  // against ours: the same update on the exact Stokes solve (Re = 0) and on the unsteady fast path
  for (const auto& [name, scheme, Re] : {std::tuple<std::string, std::string, double>{"jfnk + paper scheme, Re=0.01", "paper", 0.01},
                                         {"jfnk + fast, Re=0.01", "fast", 0.01},
                                         {"jfnk + Stokes, Re=0", "fast", 0.0}}) {
    coupling::Scene s = base;
    s.integrator = "jfnk";
    s.scheme = scheme;
    s.Re = Re;
    const nlohmann::json r = run_one(s, a.out + "/scheme");
    out["schemes"][name] = {{"wall_seconds", r["cost"]["wall_seconds"]},
                            {"fluid_solves_per_step", r["cost"]["fluid_solves_per_step"]},
                            {"final_D", r["final"]["D_xz"]}};
    if (!a.json)
      std::cout << "  " << std::left << std::setw(30) << name << std::right << std::fixed << std::setprecision(2)
                << std::setw(8) << double(r["cost"]["wall_seconds"]) << " s  " << double(r["cost"]["fluid_solves_per_step"])
                << " solves/step  final D " << std::setprecision(4) << double(r["final"]["D_xz"]) << "\n";
  }
  if (!a.no_dt_search) {
    if (!a.json) std::cout << "largest stable dt (doubling from 0.005; stable = no failure, |dV/V| < 2 %, t = 0.." << a.t_end << ")\n";
    for (double G : a.dt_G) {
      for (const std::string k : {"euler", "jfnk"}) {
        double best = 0;
        for (double dt = 0.005; dt <= 0.5 + 1e-12; dt *= 2) {
          coupling::Scene s = base;
          s.G = G;
          s.integrator = k;
          s.dt = dt;
          s.output_every = std::max(dt, base.output_every);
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

const RegisterCommand reg("bench shear", "cost per integrator and largest stable dt of a capsule run", [](CLI::App& sub) {
  auto a = std::make_shared<Args>();
  sub.add_option("--scene", a->scene, "scene file")->capture_default_str();
  sub.add_option("--set", a->overrides, "override a scene key: section.key=value");
  sub.add_option("--t-end", a->t_end, "simulated time per run")->capture_default_str();
  sub.add_option("--dt-G", a->dt_G, "G values of the stable-dt search")->delimiter(',')->capture_default_str();
  sub.add_option("--out", a->out, "scratch directory for the runs")->capture_default_str();
  sub.add_flag("--no-dt-search", a->no_dt_search, "skip the stable-dt search");
  sub.add_flag("--json", a->json, "print one JSON object");
  sub.callback([a] { run(*a); });
});

}  // namespace
}  // namespace capsflow::app
