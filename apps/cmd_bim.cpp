// capsflow bim — the capsules of a scene (viscosity ratio 1) in unbounded simple shear by boundary
// integrals: a second flow solver, independent of the grid, the kernel and the walls, to check the
// immersed-boundary runs against (the validation report). It runs through the same driver as
// `capsflow shear` (coupling/run/simulation.hpp) with the physics of bim/bim_physics.hpp, the
// explicit midpoint rule at a fixed step and the membrane's compression tracked. Writes DIR/:
// scene.toml, timeseries.csv (with every body's stresslet), suspension.csv (the particle stress),
// summary.json, checkpoint.bin (--resume), bim.png (one body).
//
//   capsflow bim apps/scenes/sphere_nh_G0.1.toml --set time.t_end=2 --out out/bim
//   capsflow bim apps/scenes/sphere_nh_G0.1.toml --set capsule.refine=3 --dt 0.0025 --threads 2
//   capsflow bim apps/scenes/sphere_nh_G0.1.toml --compare out/shear   # overlay an IB run's D(t)
//   capsflow bim apps/scenes/sphere_nh_G0.1.toml --membrane flat       # an independent membrane
//   capsflow bim apps/scenes/two_capsules_shear.toml --dt 0.004               # two bodies
#include <csignal>
#include <cmath>
#include <iostream>
#include <memory>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "apps/command.hpp"
#include "apps/option_checks.hpp"
#include "bim/bim_physics.hpp"
#include "coupling/run/simulation.hpp"
#include "common/error.hpp"
#include "verification/plotting.hpp"

namespace capsflow::app {
namespace {

struct Args {
  std::string scene, out = "out/bim", membrane = "shell";
  std::vector<std::string> overrides, compare;
  double dt = 0.005, near_factor = 3.0;
  int threads = 0, duffy = 10, far_degree = 5;
  bool no_plot = false, quiet = false, json = false, resume = false, force = false, overwrite = false;
};

extern "C" void bim_on_signal(int) { coupling::request_stop(); }

void run(const Args& a) {
  if (a.scene.empty()) throw Error("capsflow bim: give a scene file");
  coupling::Scene scene = coupling::load_scene(a.scene);
  coupling::apply_overrides(scene, a.overrides);
#ifdef _OPENMP
  if (a.threads > 0) omp_set_num_threads(a.threads);
#endif
  bim::BimOptions o;
  o.membrane = a.membrane;
  o.quadrature.duffy_points = a.duffy;
  o.quadrature.far_degree = a.far_degree;
  o.quadrature.near_factor = a.near_factor;
  coupling::RunOptions ro;
  ro.out = a.out;
  ro.resume = a.resume;
  ro.force = a.force;
  ro.overwrite = a.overwrite;
  if (a.force && !a.resume) throw Error("--force: only with --resume");
  ro.progress = !a.quiet;
  const int nb = scene.num_bodies();
  if (!a.quiet)
    std::cerr << "capsflow bim: " << scene.source << " -> " << a.out << " ("
              << (nb > 1 ? std::to_string(nb) + " bodies, " : std::string()) << scene.body().shape << ", "
              << scene.body().shell.law.name << ", G = " << scene.body().shell.G << ", unbounded shear, dt = " << a.dt
              << ", t_end = " << scene.time.t_end << ")\n";
  std::signal(SIGINT, bim_on_signal);
  std::signal(SIGTERM, bim_on_signal);
  nlohmann::json s;
  try {
    s = bim::run_bim(scene, ro, o, a.dt);
  } catch (const Error& e) {
    const std::string w = e.what();
    if (w.find("time.dt") == std::string::npos) throw;
    throw Error(w + " (capsflow bim: time.dt is --dt)");
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!a.no_plot && nb > 1 && !a.quiet) std::cerr << "capsflow bim: no bim.png for several bodies (D(t) per body: timeseries.csv)\n";
  if (!a.no_plot && nb == 1) {
    std::string args = "'" + a.out + "'";
    for (const auto& c : a.compare) args += " --compare '" + c + "'";
    verification::run_plot("plot_bim.py", args);
  }
  if (a.json) {
    std::cout << s.dump(2) << "\n";
  } else {
    for (int b = 0; b < nb; ++b) {
      const nlohmann::json& fin = nb > 1 ? s["bodies"][b]["final"] : s["final"];
      if (nb > 1) std::cout << "body " << b << ": centroid " << fin["centroid"].dump() << ", ";
      std::cout << "D_xz = " << fin["D_xz"] << ", theta/pi = " << fin["theta_over_pi"] << "\n";
    }
    const nlohmann::json& susp = s["suspension"];
    const double phi = susp["volume_fraction"];  // (of the box of the scene: the ratios do not depend on it)
    std::cout << "at t = " << s["t"] << ": [eta] = " << susp["intrinsic_viscosity"] << ", N1 = " << double(susp["N1"]) / phi
              << ", N2 = " << double(susp["N2"]) / phi << " (per unit volume fraction), max |dV/V| = " << s["max_abs_volume_change"] << "\n"
              << "cost: " << s["cost"]["wall_seconds"] << " s, " << s["cost"]["fluid_solves"] << " velocity evaluations ("
              << s["nodes"] << " nodes)\n"
              << "results: " << a.out << "/{timeseries.csv,suspension.csv,summary.json" << (nb == 1 ? ",bim.png" : "") << "}\n";
  }
}

const RegisterCommand reg(
    "bim", "the capsules of a scene in unbounded shear by boundary integrals (lambda = 1)", [](CLI::App& sub) {
      auto a = std::make_shared<Args>();
      sub.add_option("scene", a->scene,
                     "scene file (TOML): [capsule] or [[capsule]] entries, [shell], time.t_end, time.output_every");
      sub.add_option("--out", a->out, "run directory")->capture_default_str();
      sub.add_option("--set", a->overrides, "override a scene key: section.key=value (repeatable)");
      sub.add_option("--dt", a->dt, "time step (the explicit midpoint rule, fixed)")
          ->check(option_checks::positive())
          ->capture_default_str();
      sub.add_option("--threads", a->threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")
          ->check(CLI::Range(1, 256));
      sub.add_option("--duffy", a->duffy, "Gauss points per direction on the singular (Duffy) triangles")
          ->check(CLI::Range(2, 64))
          ->capture_default_str();
      sub.add_option("--far-degree", a->far_degree, "degree of the far elements' Gauss rule")
          ->check(CLI::Range(1, 12))
          ->capture_default_str();
      sub.add_option("--near-factor", a->near_factor,
                     "near elements: centroid closer than this x their diameter")
          ->check(option_checks::positive())
          ->capture_default_str();
      sub.add_option(
             "--membrane", a->membrane,
             "shell: the scene's shell (shell/); flat: the independent 2D neo-Hookean membrane on flat "
             "3-node triangles (bim/flat_membrane.hpp)")
          ->capture_default_str();
      sub.add_option("--compare", a->compare,
                     "a capsflow shear run directory to overlay on the plot (repeatable)");
      sub.add_flag("--resume", a->resume, "continue from DIR/checkpoint.bin (of the same scene and options)");
      sub.add_flag("--force", a->force, "with --resume: accept a changed --dt or output interval");
      sub.add_flag("--overwrite", a->overwrite, "replace the run that DIR holds (its files are removed first)");
      sub.add_flag("--no-plot", a->no_plot, "skip the plot");
      sub.add_flag("-q,--quiet", a->quiet, "no progress lines");
      sub.add_flag("--json", a->json, "print the summary as JSON");
      sub.callback([a] { run(*a); });
    });

}  // namespace
}  // namespace capsflow::app
