// The seven 2D FFTs of one Stokes solve (chunks of two planes, distinct fields) with plans made
// with FFTW_ESTIMATE (what capsule runs use: reproducible across processes), FFTW_MEASURE and
// FFTW_PATIENT: planning time and the median of 41 executions.
//   plan_flags N
#include <fftw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

static double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
int main(int argc, char** argv) {
  const int n = argc > 1 ? atoi(argv[1]) : 64, ch = 2, nxh = n / 2 + 1;
  const size_t pr = size_t(n) * n, ps = size_t(n) * nxh;
  std::vector<double*> in(3), out(4);
  std::vector<fftw_complex*> sp(4);
  for (int i = 0; i < 3; ++i) in[i] = fftw_alloc_real(pr * n);
  for (int i = 0; i < 4; ++i) out[i] = fftw_alloc_real(pr * n), sp[i] = fftw_alloc_complex(ps * n);
  int dims[2] = {n, n};
  const unsigned flags[3] = {FFTW_ESTIMATE, FFTW_MEASURE, FFTW_PATIENT};
  const char* names[3] = {"ESTIMATE", "MEASURE", "PATIENT"};
  for (int k = 0; k < 3; ++k) {
    fftw_forget_wisdom();
    const double t0 = now();
    fftw_plan f = fftw_plan_many_dft_r2c(2, dims, ch, in[0], nullptr, 1, pr, sp[0], nullptr, 1, ps, flags[k]);
    fftw_plan b = fftw_plan_many_dft_c2r(2, dims, ch, sp[0], nullptr, 1, ps, out[0], nullptr, 1, pr, flags[k]);
    const double tp = now() - t0;
    for (int i = 0; i < 3; ++i)
      for (size_t j = 0; j < pr * n; ++j) in[i][j] = std::cos(0.001 * j + i);
    std::vector<double> t;
    for (int r = 0; r < 41; ++r) {
      const double t1 = now();
      for (int c = 0; c < n / ch; ++c)
        for (int i = 0; i < 3; ++i) fftw_execute_dft_r2c(f, in[i] + c * ch * pr, sp[i] + c * ch * ps);
      for (int c = 0; c < n / ch; ++c)
        for (int i = 0; i < 4; ++i) fftw_execute_dft_c2r(b, sp[i < 3 ? i : 2] + c * ch * ps, out[i] + c * ch * pr);
      t.push_back(now() - t1);
    }
    std::sort(t.begin(), t.end());
    std::printf("N = %d  %-8s planning %.2f s   7 FFTs %.3f ms\n", n, names[k], tp, 1e3 * t[20]);
    fftw_destroy_plan(f);
    fftw_destroy_plan(b);
  }
}
