// The time loop of a run: accepted steps from the controller, the output times inside each from
// the dense output, rollbacks of broken states, checkpoints, and the failure report.
#include "coupling/run/simulation.hpp"

#include <atomic>
#include <cmath>

#include "common/comm.hpp"
#include "common/error.hpp"
#include "coupling/run/simulation_parts.hpp"

namespace capsflow::coupling {

namespace {
std::atomic<bool> g_stop{false};
const char* kHintUnstable =
    "try a smaller time.dt, time.adaptive = true with rk2 (finds the stable step), time.integrator = \"rkc\" "
    "(explicit with as many stages as the stiffness needs) or \"jfnk\" (implicit, the largest stable step)";
}  // namespace

void request_stop() { g_stop = true; }

Simulation::Simulation(const Scene& scene, const RunOptions& opt, PhysicsFactory physics)
    : p_(std::make_unique<Parts>(scene, opt, std::move(physics))) {}
Simulation::~Simulation() = default;
nlohmann::json Simulation::run() { return p_->run(); }

nlohmann::json run_capsule(const Scene& scene, const RunOptions& opt) { return Simulation(scene, opt).run(); }

Points checkpoint_positions(const std::string& path) { return StepController::decode(read_checkpoint(path).time).x; }

// The outputs at the output times inside the accepted step a (its end state itself at its end).
int Simulation::Parts::outputs_of(const AcceptedStep& a, double t_stop, bool& sound_step) {
  int outputs = 0;
  for (;;) {
    const double t_out = next_output * scene.time.output_every;
    if (t_out > a.t1 + 1e-9 * a.dt || t_out > t_stop + 1e-9 * a.dt) break;
    const bool at_end = std::abs(t_out - a.t1) <= 1e-9 * a.dt;
    output(t_out, at_end ? ctl->state().x : ctl->at(std::max(a.t0, t_out)), vtk_stride > 0 && next_output % vtk_stride == 0);
    ++next_output;
    ++outputs;
    sound_step = sound_step && sound();
    if (!broken.empty() || blown()) {
      if (broken.empty()) broken = checks_message();
      break;
    }
    if (opt.strict && any_check_failed()) throw StepFailure{"check", checks_message() + " (--strict)", check_hint()};
    progress->at_output(latest, t_stop, ctl->state(), wall.seconds());
  }
  return outputs;
}

// The initial output (t = 0) of a new run.
void Simulation::Parts::start() {
  output(0.0, ctl->state().x, vtk_stride > 0);
  next_output = 1;
  if (!broken.empty()) throw StepFailure{"broken state", broken, "check the mesh (capsflow mesh)", false};
  if (sound()) ctl->mark_sound();
  if (opt.strict && any_check_failed())
    throw StepFailure{"check", checks_message() + " (--strict)", check_hint()};
}

void Simulation::Parts::loop(double t_stop) {
  bool finished = ctl->finished(t_stop);
  while (!finished) {
    bool stop = g_stop || stop_requested || (opt.stop_after_steps >= 0 && steps_this_run >= opt.stop_after_steps);
    if (comm::size() > 1) stop = comm::max(stop ? 1.0 : 0.0) > 0;  // (an interrupt seen by any rank stops all at this step)
    if (stop) {
      interrupted = true;
      return;
    }
    const AcceptedStep a = ctl->advance(t_stop);
    ++steps_this_run;
    last = {a.report.newton, a.report.krylov, a.report.evaluations, a.report.residual, a.report.error};
    bool sound_step = true;
    const int outputs = outputs_of(a, t_stop, sound_step);
    if (!broken.empty()) {  // a broken state: back to the last sound one, or the end of the run
      const std::string why = broken;
      if (ctl->rollback(0.5 * a.dt, a.dt, why)) continue;
      if (ctl->has_sound()) ctl->restore_sound();
      throw StepFailure{"broken state", "at t = " + std::to_string(a.t0 + a.dt) + ": " + why,
                        std::string("the state blew up; ") + kHintUnstable};
    }
    finished = a.last;
    if (outputs > 0 && sound_step) ctl->mark_sound();
    if (ctl->state().step % scene.time.checkpoint_every == 0) checkpoint();
  }
}

nlohmann::json Simulation::Parts::run() {
  g_stop = false;
  const double t_stop = opt.stop_at > 0 ? std::min(opt.stop_at, scene.time.t_end) : scene.time.t_end;
  try {
    if (!opt.resume) start();
    loop(t_stop);
  } catch (const StepFailure& f) {
    if (f.state_current) checkpoint();
    summary("failed", &f);
    progress->end();
    const std::string where = f.cause == "check" ? ". The state where the check failed (t = " : ". Last good state (t = ";
    throw Error(f.message + "; " + f.hint + where + std::to_string(last_checkpoint_t) + ") in " + ckpt_path +
                ", the failure in " + dir + "/summary.json");
  } catch (const Error& e) {  // e.g. a factorisation that failed: the run still says what happened
    if (comm::size() > 1) throw;  // (possibly on this rank alone: the job ends; the last checkpoint stays)
    const StepFailure f{"error", e.what(), "see the message", true};
    checkpoint();
    summary("failed", &f);
    throw;
  }
  checkpoint();
  if (stop_requested) {  // by the caller's on_output
    progress->end();
    return summary("stopped", nullptr);
  }
  if (interrupted) {
    summary("interrupted", nullptr);
    comm::mark_collective_error();  // (every rank stops at this step: the ranks agreed on it)
    throw Error("interrupted at t = " + std::to_string(ctl->state().t) + ": checkpoint written to " + ckpt_path +
                " (continue with --resume)");
  }
  // the final state is always in the time series (not in the checkpoint's rows: a resumed run
  // continues past it)
  const StepState& st = ctl->state();
  if (timeseries->size() == 0 || series.front().back().t < st.t - 1e-9 * st.dt_prev)
    output(st.t, st.x, vtk_stride > 0 && st.t >= scene.time.t_end - 1e-12);
  progress->end();
  return summary(t_stop < scene.time.t_end ? "stopped" : "completed", nullptr);
}

// What to try when a run check stops the run (--strict).
std::string Simulation::Parts::check_hint() const {
  if (failed.find("inverted_elements") != std::string::npos)
    return "the mesh folded: a finer mesh (capsule.refine), the subdivision element (shell.element), or a smaller time.dt";
  return "relax the [checks] threshold named (the key after \"> \"), or improve the run (a finer grid, a smaller "
         "time.dt, time.volume_correction)";
}

bool Simulation::Parts::any_check_failed() const {
  for (const RunChecks& c : checks)
    if (c.failed()) return true;
  return false;
}

std::string Simulation::Parts::checks_message() const {
  std::string m;
  for (const RunChecks& c : checks)
    if (!c.last_message().empty()) m = c.last_message();  // (the latest failure's)
  return m;
}

}  // namespace capsflow::coupling
