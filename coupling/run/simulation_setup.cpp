// Making a Simulation from its scene: bodies, the checkpoint of a resumed run (read and checked
// before anything large is built), physics, integrator, step controller, observers.
#include <filesystem>
#include <iostream>

#include "common/atomic_write.hpp"
#include "common/comm.hpp"
#include "common/error.hpp"
#include "coupling/run/ib_physics.hpp"
#include "coupling/run/run_directory.hpp"
#include "coupling/run/simulation_parts.hpp"

namespace capsflow::coupling {

Simulation::Parts::Parts(const Scene& s, const RunOptions& o, PhysicsFactory make_physics)
    : scene(s), opt(o), dir(o.out), ckpt_path(o.out + "/checkpoint.bin") {
  validate(scene);
  for (BodySpec& b : scene.bodies)  // a path that works from anywhere, in scene.toml and the checkpoint
    if (!b.mesh_file.empty()) b.mesh_file = std::filesystem::absolute(b.mesh_file).lexically_normal().string();
  if (opt.dense_degree < 1 || opt.dense_degree > 3) throw Error("dense output: degree must be 1, 2 or 3");
  warnings = ignored_keys(scene);
  if (opt.warn)
    for (const std::string& w : warnings) std::cerr << "capsflow: warning: " << w << "\n";
  if (opt.strict && !warnings.empty()) throw Error(warnings.front() + " (--strict)");
  if (opt.resume && opt.overwrite) throw Error("--resume and --overwrite exclude each other");
  const bool existed = std::filesystem::exists(dir);
  if (comm::root())  // (an MPI job's directory is rank 0's: the others only read a checkpoint)
    lock = claim_run_dir(dir, opt.resume ? RunDirMode::Resume : opt.overwrite ? RunDirMode::Overwrite : RunDirMode::New);
  try {
    build(make_physics ? make_physics : PhysicsFactory(make_ib_physics));
  } catch (...) {  // refused before anything was written: no lock file, no new empty directory left behind
    lock.reset();
    if (comm::root() && run_files(dir).empty()) {
      std::error_code ec;
      std::filesystem::remove(dir + "/.capsflow.lock", ec);
      if (!existed && std::filesystem::is_empty(dir, ec)) std::filesystem::remove(dir, ec);
    }
    throw;
  }
}

void Simulation::Parts::build(const PhysicsFactory& make_physics) {
  bodies = std::make_unique<BodySet>(scene);
  std::vector<const meshes::SurfaceMesh*> meshes;
  for (int b = 0; b < bodies->size(); ++b) meshes.push_back(&(*bodies)[b].mesh());
  fingerprint = run_fingerprint(scene, meshes);
  for (const char c : opt.identity) fingerprint = (fingerprint ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  Checkpoint c;
  Scene then = scene;
  if (opt.resume) {  // read and verify before building anything large
    c = read_checkpoint(ckpt_path);
    then = verify_resume(scene, c, fingerprint, opt.force, ckpt_path);
    if (c.bodies.size() != std::size_t(bodies->size())) throw Error(ckpt_path, 0, "corrupt checkpoint (number of bodies)");
  }
  physics = make_physics(scene, *bodies, RunContext{dir, opt.resume});
  IntegratorOptions io;
  io.newton_tol = scene.time.newton_tol;
  io.krylov_rtol = scene.time.krylov_rtol;
  io.refresh_every = scene.time.refresh_every;
  io.rkc_stages = scene.time.rkc_stages;
  io.rkc_damping = scene.time.rkc_damping;
  integ = make_integrator(scene.time.integrator, physics->model(), io);
  make_controller();
  const int n = bodies->size();
  for (int b = 0; b < n; ++b)  // energy scale E h A0 = A0 / G
    checks.emplace_back(scene.checks, ctl->settings().max_speed,
                        (*bodies)[b].diagnostics().reference_area() / (*bodies)[b].spec().shell.G,
                        n > 1 ? "body " + std::to_string(b) + ": " : "");
  series.assign(std::size_t(n), {});
  const bool positions = n > 1 || scene.flow.background != "shear";
  timeseries = std::make_unique<Timeseries>(dir + "/timeseries.csv", n, scene.checks.compression, positions, scene.time.stress);
  if (const Contact* ct = bodies->contact(); ct && n > 1)
    for (RunChecks& rc : checks) rc.set_min_gap(scene.checks.min_gap * ct->settings().range / scene.flow.contact_range);
  const std::string& format = scene.output.format;
  if (format != "hdf5") snapshots = std::make_unique<Snapshots>(dir, opt.resume);
  if (format != "vtk" && comm::root()) hdf5 = make_hdf5_snapshots(dir, opt.resume);  // (an MPI job: rank 0 writes)
  progress = std::make_unique<Progress>(opt.progress);
  vtk_stride = scene.time.vtk_every > 0 ? std::lround(scene.time.vtk_every / scene.time.output_every) : 0;
  flow_stride = scene.time.flow_every > 0 ? std::lround(scene.time.flow_every / scene.time.output_every) : 0;
  if (flow_stride > 0 && format != "hdf5") flow_snapshots = std::make_unique<FlowSnapshots>(dir, opt.resume);
  if (scene.time.stress) {
    const FlowSpec& f = scene.flow;
    suspension = std::make_unique<SuspensionStress>(dir + "/suspension.csv", f.length(0) * f.length(1) * f.length(2),
                                                    f.background == "poiseuille", opt.resume, opt.resume ? c.t : 0.0);
  }
  if (opt.resume) resume(c, then);
  else ctl->start(bodies->initial_markers());
  write_atomic(dir + "/scene.toml", scene_to_toml(scene));
}

void Simulation::Parts::make_controller() {
  StepSettings s;
  s.dt = scene.time.dt;
  s.dt_min_factor = scene.time.dt_min_factor;
  s.adaptive = scene.time.adaptive;
  s.tolerance = scene.time.tolerance;
  s.dt_max = scene.time.dt_max;
  s.max_speed = exploding_speed(scene.checks, physics->background_speed(), physics->length_scale());
  s.dense_degree = opt.dense_degree;
  StepController::Hooks h;
  h.check = [this](const Points& x, double t) {
    try {
      physics->check_positions(x, "capsule node");
    } catch (const Error& e) {
      throw StepFailure{"wall", std::string("at t = ") + std::to_string(t) + ": " + e.what(),
                        "the capsule reached the wall: a larger flow.box, or a smaller G or t_end"};
    }
  };
  if (scene.time.volume_correction)
    h.adjust = [this](Points& x) {
      for (int b = 0; b < bodies->size(); ++b) {
        Points xb = bodies->block(x, b);
        (*bodies)[b].correct_volume(xb);
        bodies->set_block(x, b, xb);
      }
    };
  h.keep = [this] { keep(); };
  h.restore = [this] { restore(); };
  ctl = std::make_unique<StepController>(*integ, physics->model(), s, h);
}

// Takes over the checkpoint's state; the time series file is checked against its rows.
void Simulation::Parts::resume(const Checkpoint& c, const Scene& then) {
  ctl->load(c.time);
  for (int b = 0; b < bodies->size(); ++b) {
    const Checkpoint::BodyPart& part = c.bodies[std::size_t(b)];
    (*bodies)[b].load(part.state, ckpt_path);
    try {
      checks[std::size_t(b)].load(part.checks);
    } catch (const std::exception& e) {
      throw Error(ckpt_path, 0, std::string("damaged record of the run checks: ") + e.what());
    }
  }
  timeseries->restore(c.rows);
  series = timeseries->samples(ckpt_path);
  next_output = c.next_output;
  next_vtk = c.next_vtk;
  wall0 = c.wall;
  last_checkpoint_t = ctl->state().t;
  if (opt.progress)
    std::cerr << "capsflow: resuming " << dir << " from t = " << ctl->state().t << " (step " << ctl->state().step << ", "
              << timeseries->size() << " rows of timeseries.csv)\n";
  // changed settings (--force): the step and the next output follow the new ones
  StepSettings before = ctl->settings();
  before.dt = then.time.dt, before.adaptive = then.time.adaptive, before.dt_max = then.time.dt_max;
  ctl->settings_changed_from(before);
  if (then.time.output_every != scene.time.output_every)
    next_output = static_cast<long>(std::floor(ctl->state().t / scene.time.output_every + 1e-9)) + 1;
}

}  // namespace capsflow::coupling
