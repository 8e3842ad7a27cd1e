// capsflow shear — capsules in a flow (paper §4.2: simple shear) from a scene file: the shells
// immersed in the fluid by the immersed boundary method (coupling/run/simulation.hpp). Writes DIR/:
// scene.toml, timeseries.csv, snapshots + capsule.pvd, checkpoint.bin, summary.json, plots.
//
//   capsflow shear apps/scenes/sphere_nh_G0.1.toml --out out/shear
//   capsflow shear apps/scenes/sphere_nh_G0.1.toml --out out/shear --resume   # continue after Ctrl-C
//   capsflow shear --resume --out out/shear                                   # the same, from the run's own scene.toml
//   capsflow shear apps/scenes/sphere_nh_G0.1.toml --out out/shear --overwrite  # replace the run in out/shear
//   capsflow shear apps/scenes/sphere_nh_G0.1.toml --set time.t_end=200 --strict   # stop at a failed check
//   capsflow shear apps/scenes/spheroid_0.5.toml --set time.t_end=2 --set flow.n=48
//   capsflow shear --print-default-scene > my.toml
#include <csignal>
#include <iostream>
#include <memory>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "apps/command.hpp"
#include "apps/option_checks.hpp"
#include "apps/thread_note.hpp"
#include "common/error.hpp"
#include "coupling/run/simulation.hpp"
#include "shell/material.hpp"
#include "fluid/threads.hpp"
#include "verification/plotting.hpp"

namespace capsflow::app {
namespace {

struct Args {
  std::string scene, out = "out/shear";
  std::vector<std::string> overrides;
  bool resume = false, overwrite = false, force = false, strict = false, no_plot = false, quiet = false, print_default = false, json = false;
  double stop_at = -1;
  int threads = 0, dense_degree = 3;
  long stop_after_steps = -1;
};

extern "C" void on_signal(int) { coupling::request_stop(); }

void run(const Args& a) {
  if (a.print_default) {
    std::cout << coupling::scene_to_toml(coupling::Scene{}, true);
    return;
  }
  if (a.scene.empty() && !a.resume) throw Error("capsflow shear: give a scene file (or --resume --out DIR, or --print-default-scene)");
  // --resume without a scene: the run directory's own record of it
  coupling::Scene scene = coupling::load_scene(a.scene.empty() ? a.out + "/scene.toml" : a.scene);
  coupling::apply_overrides(scene, a.overrides);
  coupling::RunOptions o;
  o.out = a.out;
  o.resume = a.resume;
  o.overwrite = a.overwrite;
  o.force = a.force;
  o.strict = a.strict;
  o.progress = !a.quiet;
  o.stop_at = a.stop_at;
  o.stop_after_steps = a.stop_after_steps;
  o.dense_degree = a.dense_degree;
  if (a.force && !a.resume) throw Error("--force: only with --resume");
  if (a.threads > 0) fluid::set_threads(a.threads);
  note_spin_waiting(fluid::threads());
#ifdef _OPENMP
  omp_set_num_threads(fluid::threads());  // the shell's and the diagnostics' loops too, not only the fluid's
#endif
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (!a.quiet) {
    const coupling::BodySpec& b = scene.body();
    const coupling::FlowSpec& f = scene.flow;
    std::cerr << "capsflow shear: " << scene.source << " -> " << a.out << " (";
    if (scene.num_bodies() > 1) std::cerr << scene.num_bodies() << " bodies, first: ";
    const double Ca = b.shell.G / shell::law_info(b.shell.law.name).shear_modulus;  // mu gammadot a / Gs
    std::cerr << (b.mesh_file.empty() ? b.shape : b.mesh_file) << ", " << b.shell.law.name << ", G = " << b.shell.G;
    if (f.background == "poiseuille")  // the channel's capillary number on its centreline speed
      std::cerr << " (Ca = mu u_max / Gs = " << Ca * f.u_max << ", u_max = " << f.u_max << ")";
    else
      std::cerr << " (Ca = mu gammadot a / Gs = " << Ca << ")";
    std::cerr << ", grid " << f.cells(0);
    if (f.cells(1) != f.cells(0) || f.cells(2) != f.cells(0)) std::cerr << "x" << f.cells(1) << "x" << f.cells(2);
    else std::cerr << "^3";
    std::cerr << ", " << scene.time.integrator << (scene.time.adaptive ? ", adaptive from dt = " : ", dt = ") << scene.time.dt
              << ", t_end = " << scene.time.t_end << ")\n";
  }
  const nlohmann::json s = coupling::run_capsule(scene, o);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!a.no_plot) verification::run_plot("plot_shear.py", "'" + a.out + "'");
  if (a.json) {
    std::cout << s.dump(2) << "\n";
  } else {
    const auto& st = s["steady"];
    if (st["steady"])
      std::cout << "steady D_xz = " << st["D_xz"] << ", theta/pi = " << st["theta_over_pi"];
    else
      std::cout << "not steady (" << st["reason"].get<std::string>() << "): D_xz in [" << st["D_xz_range"][0] << ", "
                << st["D_xz_range"][1] << "], theta/pi in [" << double(st["theta_rad_range"][0]) / M_PI << ", "
                << double(st["theta_rad_range"][1]) / M_PI << "]";
    std::cout << " at t = " << s["t"] << ", max |dV/V| = " << s["max_abs_volume_change"] << "\n";
    if (!s["checks"]["passed"])
      for (const auto& f : s["checks"]["failed"])
        std::cout << "run check failed: " << f["message"].get<std::string>() << " (worst " << f["worst_value"] << " at t = "
                  << f["worst_t"] << ")\n";
    std::cout
              << "cost: " << s["cost"]["wall_seconds"] << " s, " << s["steps"] << " steps, "
              << s["cost"]["fluid_solves_per_step"] << " fluid solves/step";
    if (s["adaptive"]) std::cout << ", mean dt " << s["mean_dt"] << ", " << s["rejected"] << " steps rejected";
    if (s["retries"] != 0) std::cout << ", " << s["retries"] << " retries after failures";
    if (s["volume_correction"]) std::cout << "; volume correction removed " << s["volume_corrected"] << " (relative)";
    const std::string& fmt = scene.output.format;
    std::cout << "\n"
              << "results: " << a.out << "/{timeseries.csv,summary.json," << (fmt == "hdf5" ? "" : "capsule.pvd,")
              << (fmt == "vtk" ? "" : "run.h5,capsule.xmf,") << "shear.png}\n";
  }
}

const RegisterCommand reg("shear", "a capsule in simple shear flow from a scene file (paper §4.2)", [](CLI::App& sub) {
  auto a = std::make_shared<Args>();
  sub.add_option("scene", a->scene, "scene file (TOML), see apps/scenes/");
  sub.add_option("--out", a->out, "run directory")->capture_default_str();
  sub.add_option("--set", a->overrides, "override a scene key: section.key=value (repeatable)");
  sub.add_option("--threads", a->threads,
                 "threads of the run: fluid solver, spreading, shell forces, diagnostics (default 1: measured "
                 "best on a shared machine)")
      ->check(CLI::Range(1, 256));
  sub.add_flag("--resume", a->resume, "continue from DIR/checkpoint.bin (of the same scene; without a scene file: DIR/scene.toml)");
  sub.add_flag("--overwrite", a->overwrite, "replace the run that DIR holds (its files are removed first)");
  sub.add_flag("--force", a->force, "with --resume: accept changed time/output settings (never physics)");
  sub.add_flag("--strict", a->strict, "a failed run check ([checks]) or a key without effect stops the run with exit 2");
  sub.add_option("--stop-at", a->stop_at, "stop exactly at this time with a checkpoint (then --resume)")
      ->check(option_checks::positive());
  sub.add_option("--stop-after-steps", a->stop_after_steps,
                 "stop as Ctrl-C would after this many steps (checkpoint written, exit 2; then --resume)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--dense-degree", a->dense_degree, "degree of the dense-output interpolant (1-3)")
      ->check(CLI::Range(1, 3))
      ->capture_default_str();
  sub.add_flag("--no-plot", a->no_plot, "skip the PNG plots");
  sub.add_flag("-q,--quiet", a->quiet, "no progress line");
  sub.add_flag("--json", a->json, "print the summary as JSON");
  sub.add_flag("--print-default-scene", a->print_default, "print the default scene (every key, with its meaning) and exit");
  sub.callback([a] { run(*a); });
});

}  // namespace
}  // namespace capsflow::app
