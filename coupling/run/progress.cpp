#include "coupling/run/progress.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include <unistd.h>

#include "common/comm.hpp"

namespace capsflow::coupling {

namespace {
std::string fmt_time(double s) {
  std::ostringstream o;
  if (s >= 3600) o << int(s / 3600) << "h" << std::setw(2) << std::setfill('0') << int(std::fmod(s, 3600) / 60) << "m";
  else if (s >= 60) o << int(s / 60) << "m" << std::setw(2) << std::setfill('0') << int(std::fmod(s, 60)) << "s";
  else o << std::fixed << std::setprecision(1) << s << "s";
  return o.str();
}
}  // namespace

Progress::Progress(bool on) : on_(on && comm::root()), tty_(isatty(fileno(stderr))) {}

void Progress::at_output(const OutputEvent& e, double t_stop, const StepState& st, double el) {
  const long tenth = std::lround(10.0 * e.t / t_stop);
  if (!on_ || (!tty_ && tenth == last_tenth_)) return;
  last_tenth_ = tenth;
  const double done = e.t / t_stop;
  const BodyOutput& b = e.bodies.front();
  std::fprintf(stderr, "%s  t = %7.3f / %g   D = %.4f  theta/pi = %.4f  dV/V = %+.1e  newton %ld krylov %ld  solves/step %.1f  ETA %s   ",
               tty_ ? "\r" : "", e.t, t_stop, b.report.D_xz, b.angles.theta / M_PI, b.report.volume_change, e.step.newton,
               e.step.krylov, double(st.evaluations) / double(std::max(1L, st.step)),
               fmt_time(done > 0 ? el / done * (1 - done) : 0).c_str());
  if (!tty_) std::fputc('\n', stderr);
  std::fflush(stderr);
}

void Progress::end() const {
  if (on_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace capsflow::coupling
