#pragma once
// Internal: FFTW's planner is not thread-safe; every plan is made under this lock.
#include <mutex>

namespace capsflow::fluid {
std::mutex& fftw_planner_mutex();
void fftw_setup_threads();  // fftw_init_threads once, then plan with threads()
}  // namespace capsflow::fluid
