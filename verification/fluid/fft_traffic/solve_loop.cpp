// REPS exact Stokes solves on an N^3 box (for perf record: where a solve's time goes).
//   solve_loop N REPS
#include <cmath>
#include <cstdlib>

#include "fluid/operators.hpp"
#include "fluid/stokes_fft.hpp"

using namespace capsflow::fluid;
int main(int argc, char** argv) {
  const int n = argc > 1 ? atoi(argv[1]) : 64, reps = argc > 2 ? atoi(argv[2]) : 500;
  const Grid g(n, n, n, 1.0, 1.0, 1.0);
  StokesFFT s(g, 0.0, 1.0, true);
  MacField f(g), u(g);
  Field p(g.cells());
  for (auto* x : {&f.u, &f.v, &f.w})
    for (size_t i = 0; i < x->size(); ++i) (*x)[i] = std::cos(0.0013 * i);
  for (int i = 0; i < reps; ++i) s.solve(f, u, p, Walls{});
}
