#include "coupling/time/step_controller.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "common/validate.hpp"
#include "coupling/binary_io.hpp"

namespace capsflow::coupling {

namespace {

// "" if the step x_old -> x_new over dt is sane, else what is wrong with it; v: the fastest marker.
std::string step_problem(const Points& x_new, const Points& x_old, double dt, double max_speed, double& v) {
  v = 0;
  if (!x_new.allFinite()) return "non-finite marker positions (the step blew up)";
  if (!(max_speed > 0)) return "";
  v = (x_new - x_old).rowwise().norm().maxCoeff() / dt;
  if (v > max_speed) {
    std::ostringstream o;
    o << "exploding state: a marker moved at speed " << check::show(v) << " > checks.max_speed = " << max_speed
      << " (2 x the wall speed by default)";
    return o.str();
  }
  return "";
}

void put(ByteWriter& w, const StepState& s) {
  w(s.t)(s.dt)(s.dt_prev)(s.dt_cap)(s.step)(s.retries)(s.rejected)(s.good_steps)(s.x)(s.x_prev)(s.evaluations)(s.newton)(
      s.krylov);
}
void get(ByteReader& r, StepState& s) {
  r(s.t)(s.dt)(s.dt_prev)(s.dt_cap)(s.step)(s.retries)(s.rejected)(s.good_steps)(s.x)(s.x_prev)(s.evaluations)(s.newton)(
      s.krylov);
}

// A state that reads but holds impossible values is damaged too.
void sanity(const StepState& c, const std::vector<double>& ht, const std::vector<Points>& hx, const std::string& name) {
  auto bad = [&](const std::string& what) { throw Error(name, 0, "corrupt checkpoint (" + what + ")"); };
  if (c.step < 0 || c.retries < 0 || c.rejected < 0) bad("a negative count");
  if (!std::isfinite(c.t) || c.t < 0) bad("time");
  if (!(std::isfinite(c.dt) && c.dt > 0) || !(std::isfinite(c.dt_prev) && c.dt_prev > 0)) bad("time step");
  if (!(std::isfinite(c.dt_cap) && c.dt_cap >= 0)) bad("step cap");
  if (!c.x.allFinite() || !c.x_prev.allFinite()) bad("non-finite positions");
  if (c.x_prev.rows() != c.x.rows()) bad("position arrays of different sizes");
  if (ht.size() != hx.size()) bad("dense-output history");
  for (std::size_t k = 0; k < ht.size(); ++k) {
    if (hx[k].rows() != c.x.rows() || !hx[k].allFinite() || !std::isfinite(ht[k])) bad("dense-output history");
    if (k > 0 && !(ht[k] > ht[k - 1])) bad("dense-output history times");
  }
}

}  // namespace

StepController::StepController(Integrator& integ, VelocityModel& model, const StepSettings& s, Hooks hooks)
    : integ_(integ), model_(model), set_(s), hooks_(std::move(hooks)), dense_(s.dense_degree) {}

void StepController::start(const Points& x0) {
  st_ = StepState{};
  st_.x = x0;
  st_.x_prev = x0;
  st_.dt = st_.dt_prev = set_.dt;
  dense_.reset(0.0, st_.x);
}

// error control: dt_new = dt * 0.9 (tol / err)^(1/q) for an O(dt^q) estimate, within [0.2, 2] x dt
double StepController::step_factor(double err, int q) const {
  const double r = set_.tolerance / err;
  return err > 0 ? std::clamp(0.9 * (q == 2 ? std::sqrt(r) : std::pow(r, 1.0 / q)), 0.2, 2.0) : 2.0;
}

double StepController::clip(double h, double t_stop) const {
  return landing(h, t_stop) && t_stop - st_.t < h * (1 - 1e-9) ? t_stop - st_.t : h;
}

// One attempt from the current state (x^{n-1} rescaled to this step's size for the predictor).
StepReport StepController::attempt(double h, Points& x, bool& exploding) {
  x = st_.x;
  const Points x_prev = st_.x - (h / st_.dt_prev) * (st_.x - st_.x_prev);
  StepReport rep = integ_.step(x, x_prev, h);
  st_.evaluations += rep.evaluations;
  st_.newton += rep.newton;
  st_.krylov += rep.krylov;
  exploding = false;
  if (rep.converged) {
    const double v_before = explode_speed_;
    const std::string p = step_problem(x, st_.x, h, set_.max_speed, explode_speed_);
    // the same speed at a smaller step from the same state: the state itself moves that fast
    explode_again_ = !p.empty() && explode_speed_ > 0 && std::abs(explode_speed_ - v_before) <= 1e-3 * explode_speed_;
    if (!p.empty()) {
      rep.converged = false;
      rep.message = p;
      exploding = true;
      x = st_.x;
    }
  }
  return rep;
}

// After a failed or inaccurate attempt: the smaller step, or a StepFailure below the smallest.
void StepController::retry_or_fail(double& dt, const StepReport& rep, bool exploding, double t_stop) {
  double smaller;
  if (rep.converged) {  // adaptive: the error estimate exceeds the tolerance
    ++st_.rejected;
    smaller = dt * step_factor(rep.error, rep.error_order);
  } else {
    ++st_.retries;
    smaller = 0.5 * dt;
    std::cerr << "\ncapsflow: step at t = " << st_.t << " with dt = " << dt << " failed (" << rep.message
              << "); retrying with dt = " << smaller << "\n";
  }
  if (smaller < set_.dt * set_.dt_min_factor - 1e-15 || (exploding && explode_again_)) {
    if (exploding && have_sound_) restore_sound();  // the checkpoint gets the last sound state
    if (exploding && explode_again_)
      throw StepFailure{"exploding state",
                        "the state at t = " + std::to_string(st_.t) + " already moves a marker at speed " +
                            check::show(explode_speed_) + " > checks.max_speed = " + check::show(set_.max_speed) +
                            " whatever the step (" + rep.message + "): it blew up before it",
                        "try a smaller time.dt, time.adaptive = true with rk2 (finds the stable step), time.integrator = "
                        "\"rkc\" or \"jfnk\""};
    if (rep.converged)  // only the error control failed
      throw StepFailure{"tolerance",
                        "time.tolerance = " + std::to_string(set_.tolerance) + " cannot be met at t = " + std::to_string(st_.t) +
                            ": error estimate " + std::to_string(rep.error) + " with dt = " + std::to_string(dt) +
                            " (smallest allowed: time.dt * time.dt_min_factor)",
                        "raise time.tolerance or lower time.dt_min_factor"};
    throw StepFailure{exploding ? "exploding state" : "step failed",
                      "the run went unstable at t = " + std::to_string(st_.t) + " (" + rep.message + ") even with dt = " +
                          std::to_string(dt) + " (smallest allowed: time.dt * time.dt_min_factor)",
                      "try a smaller time.dt, time.adaptive = true with rk2 (finds the stable step), time.integrator = "
                      "\"rkc\" (explicit with as many stages as the stiffness needs) or \"jfnk\" (implicit, the largest "
                      "stable step)"};
  }
  dt = clip(smaller, t_stop);
  st_.dt = smaller;
  st_.good_steps = 0;
}

AcceptedStep StepController::advance(double t_stop) {
  if (st_.dt_cap > 0) st_.dt = std::min(st_.dt, st_.dt_cap);
  double dt = clip(st_.dt, t_stop);
  Points x;
  bool exploding = false;
  StepReport rep = attempt(dt, x, exploding);
  const auto inaccurate = [&] { return set_.adaptive && rep.converged && rep.error > set_.tolerance; };
  while (!rep.converged || inaccurate()) {
    if (exploding && rollback(0.5 * dt, dt, rep.message)) {
      dt = clip(st_.dt, t_stop);
    } else {
      retry_or_fail(dt, rep, exploding, t_stop);
    }
    rep = attempt(dt, x, exploding);
  }
  if (hooks_.check) hooks_.check(x, st_.t + dt);
  AcceptedStep a;
  a.t0 = st_.t;
  a.dt = dt;
  a.clipped = dt < st_.dt * (1 - 1e-9);
  a.last = landing(dt, t_stop);
  a.report = rep;
  model_.commit();  // the last evaluation of an accepted step is at its final state
  if (hooks_.adjust) hooks_.adjust(x);
  accept(x, dt, a.last, t_stop, rep);
  adapt(dt, a.clipped, rep);
  a.t1 = st_.t;
  return a;
}

void StepController::accept(Points& x, double dt, bool last, double t_stop, const StepReport&) {
  st_.x_prev.swap(st_.x);
  st_.x.swap(x);
  st_.dt_prev = dt;
  st_.t = last ? t_stop : st_.t + dt;  // the last step lands exactly (clipped, or within 1e-9 dt)
  dense_.push(st_.t, st_.x);
  ++st_.step;
}

void StepController::adapt(double dt, bool clipped, const StepReport& rep) {
  if (set_.adaptive) {
    // a clipped step (the last one) does not shrink the controller's step
    if (rep.error >= 0) {
      const double f = step_factor(rep.error, rep.error_order);
      const double hi = st_.dt_cap > 0 ? std::min(set_.dt_max, st_.dt_cap) : set_.dt_max;
      if (!(clipped && f >= 1)) st_.dt = std::clamp(dt * f, std::min(hi, set_.dt * set_.dt_min_factor), hi);
    }
  } else if (++st_.good_steps >= 10 && st_.dt < set_.dt) {  // recover the nominal step after a retry
    st_.dt = std::min(set_.dt, 2 * st_.dt);
    if (st_.dt_cap > 0) st_.dt = std::min(st_.dt, st_.dt_cap);
    st_.good_steps = 0;
  }
}

void StepController::mark_sound() {
  sound_.st = st_;
  sound_.hist_t = dense_.times();
  sound_.hist_x = dense_.states();
  sound_.integ = integ_.save_state();
  model_.save_rollback_state(sound_.model);  // (its storage reused)
  if (hooks_.keep) hooks_.keep();
  have_sound_ = true;
}

void StepController::restore_sound() {
  const StepState now = st_;
  st_ = sound_.st;  // (the cost and the steps taken keep counting)
  st_.evaluations = now.evaluations, st_.newton = now.newton, st_.krylov = now.krylov;
  st_.retries = now.retries, st_.rejected = now.rejected, st_.step = now.step;
  dense_.restore(sound_.hist_t, sound_.hist_x);
  model_.load_state(sound_.model);
  integ_.load_state(sound_.integ);
  if (hooks_.restore) hooks_.restore();
}

bool StepController::rollback(double cap, double dt_failed, const std::string& why) {
  if (!have_sound_ || !(sound_.st.t < st_.t) || cap < set_.dt * set_.dt_min_factor - 1e-15) return false;
  const double t_failed = st_.t;
  restore_sound();
  ++st_.retries;
  st_.dt_cap = cap;
  st_.dt = std::min(st_.dt, cap);
  st_.good_steps = 0;
  std::cerr << "\ncapsflow: step at t = " << t_failed << " with dt = " << dt_failed << " failed (" << why
            << "); back to the last sound state at t = " << st_.t << ", the step capped at " << cap << "\n";
  return true;
}

void StepController::settings_changed_from(const StepSettings& b) {
  const StepSettings& s = set_;
  if (b.dt != s.dt || b.adaptive != s.adaptive || b.dt_max != s.dt_max)
    st_.dt = s.adaptive ? std::clamp(st_.dt, s.dt * s.dt_min_factor, s.dt_max) : s.dt;
}

std::string StepController::save() const {
  ByteWriter w;
  put(w, st_);
  w(dense_.times())(dense_.states())(integ_.save_state())(model_.save_state());
  return w.take();
}

void StepController::load(const std::string& bytes) {
  ByteReader r(bytes, "checkpoint (time stepping)");
  std::vector<double> ht;
  std::vector<Points> hx;
  std::string integ, model;
  get(r, st_);
  r(ht)(hx)(integ)(model);
  r.expect_end();
  sanity(st_, ht, hx, r.name());
  dense_.restore(ht, hx);
  model_.load_state(model);
  integ_.load_state(integ);
}

StepState StepController::decode(const std::string& bytes) {
  ByteReader r(bytes, "checkpoint (time stepping)");
  StepState s;
  get(r, s);
  return s;
}

}  // namespace capsflow::coupling
