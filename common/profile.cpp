#include "common/profile.hpp"

#include <atomic>
#include <chrono>

namespace capsflow::profile {
namespace {
std::atomic<long long> g_ns[kPhases];
std::atomic<long> g_calls[kPhases];
thread_local int t_depth[kPhases];
long long now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

const char* name(int phase) {
  static const char* const names[kPhases] = {"fluid", "spread_interp", "shell", "contact", "diagnostics", "io"};
  return phase >= 0 && phase < kPhases ? names[phase] : "?";
}

Totals totals() {
  Totals t;
  for (int p = 0; p < kPhases; ++p) {
    t.seconds[p] = 1e-9 * double(g_ns[p].load());
    t.calls[p] = g_calls[p].load();
  }
  return t;
}

void reset() {
  for (int p = 0; p < kPhases; ++p) {
    g_ns[p] = 0;
    g_calls[p] = 0;
  }
}

Scope::Scope(Phase p) : p_(p), t0_(t_depth[p]++ == 0 ? now_ns() : -1) {}

Scope::~Scope() {
  --t_depth[p_];
  if (t0_ < 0) return;
  g_ns[p_] += now_ns() - t0_;
  ++g_calls[p_];
}

Within::Within(Phase p) : p_(p) { ++t_depth[p]; }
Within::~Within() { --t_depth[p_]; }

}  // namespace capsflow::profile
