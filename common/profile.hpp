#pragma once
// Wall time per phase of a run — fluid solve, spreading/interpolation, shell force, contact, diagnostics,
// file output — accumulated by scoped timers placed in those kernels (`capsflow bench shear`
// reports the split). Only the outermost scope of a phase on a thread counts, so a solve inside
// a solve is not counted twice. Cost: two clock reads per scope.
namespace capsflow::profile {

enum Phase { kFluid, kSpread, kShell, kContact, kDiagnostics, kIO, kPhases };
const char* name(int phase);  // "fluid", "spread_interp", "shell", "contact", "diagnostics", "io"

struct Totals {
  double seconds[kPhases] = {};
  long calls[kPhases] = {};
};
Totals totals();
void reset();

class Scope {
public:
  explicit Scope(Phase p);
  ~Scope();
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

private:
  Phase p_;
  long long t0_;  // ns; < 0: nested, not timed
};

// Inside a timed phase on another thread (a worker of a parallel loop whose caller times the
// phase): the phase's scopes on this thread do not count, so the phase is not counted twice.
class Within {
public:
  explicit Within(Phase p);
  ~Within();
  Within(const Within&) = delete;
  Within& operator=(const Within&) = delete;

private:
  Phase p_;
};

}  // namespace capsflow::profile
