#pragma once
// Wall-clock timing and the median of repeated measurements (benchmarks report medians).
#include <algorithm>
#include <chrono>
#include <vector>

namespace capsflow {

class Timer {
public:
  Timer() : t0_(clock::now()) {}
  void reset() { t0_ = clock::now(); }
  double seconds() const { return std::chrono::duration<double>(clock::now() - t0_).count(); }

private:
  using clock = std::chrono::steady_clock;
  clock::time_point t0_;
};

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Median wall time of `repeats` calls of f (after one warm-up call).
template <class F>
double median_seconds(int repeats, F&& f) {
  f();
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    Timer tm;
    f();
    t.push_back(tm.seconds());
  }
  return median(t);
}

}  // namespace capsflow
