// The seven 2D FFTs of one Stokes solve (3 forward, 4 inverse; chunks of two planes, FFTW_MEASURE)
// on distinct input, spectral and output fields, in five variants, alternated 41 times, medians:
//   direct               as the solve did before streaming
//   scratch+stream       both directions through an L2 scratch, streamed (non-temporal) stores
//   copy-in              inverse transforms from a copy of the spectrum (c2r destroys its input)
//   copy-in+stream-out   the copy and the streamed output
//   stream-out           the inverse transforms' output streamed (what fluid/fft.cpp does)
//   stream_variants N    (N^3 grid)
#include <fftw3.h>
#include <immintrin.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

static double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
__attribute__((target("avx2"))) static void stream_copy(double* __restrict d, const double* __restrict s, size_t n) {
  for (size_t i = 0; i < n; i += 4) _mm256_stream_pd(d + i, _mm256_load_pd(s + i));
}
int main(int argc, char** argv) {
  const int n = argc > 1 ? atoi(argv[1]) : 64, ch = 2, nxh = n / 2 + 1;
  const size_t pr = size_t(n) * n, ps = size_t(n) * nxh;
  std::vector<double*> in(3), out(4);
  std::vector<fftw_complex*> sp(4);
  for (int i = 0; i < 3; ++i) {
    in[i] = fftw_alloc_real(pr * n);
    for (size_t j = 0; j < pr * n; ++j) in[i][j] = std::cos(0.001 * j + i);
  }
  for (int i = 0; i < 4; ++i) {
    out[i] = fftw_alloc_real(pr * n);
    std::fill(out[i], out[i] + pr * n, 0.0);
    sp[i] = fftw_alloc_complex(ps * n);
    std::memset(sp[i], 0, ps * n * 16);
  }
  double* sr = fftw_alloc_real(pr * ch);
  fftw_complex *sc = fftw_alloc_complex(ps * ch), *sc2 = fftw_alloc_complex(ps * ch);
  int dims[2] = {n, n};
  fftw_plan f = fftw_plan_many_dft_r2c(2, dims, ch, in[0], nullptr, 1, pr, sp[0], nullptr, 1, ps, FFTW_MEASURE);
  fftw_plan b = fftw_plan_many_dft_c2r(2, dims, ch, sp[0], nullptr, 1, ps, out[0], nullptr, 1, pr, FFTW_MEASURE);
  const int nc = n / ch;
  auto fwd = [&](bool stream) {
    for (int c = 0; c < nc; ++c)
      for (int i = 0; i < 3; ++i) {
        if (!stream) {
          fftw_execute_dft_r2c(f, in[i] + c * ch * pr, sp[i] + c * ch * ps);
        } else {
          fftw_execute_dft_r2c(f, in[i] + c * ch * pr, sc);
          stream_copy((double*)(sp[i] + c * ch * ps), (double*)sc, 2 * ps * ch);
        }
      }
    _mm_sfence();
  };
  auto bwd = [&](bool copy_in, bool stream_out) {
    for (int c = 0; c < nc; ++c)
      for (int i = 0; i < 4; ++i) {
        fftw_complex* src = sp[i] + c * ch * ps;
        if (copy_in) {
          std::memcpy(sc2, src, ps * ch * 16);
          src = sc2;
        }
        if (stream_out) {
          fftw_execute_dft_c2r(b, src, sr);
          stream_copy(out[i] + c * ch * pr, sr, pr * ch);
        } else {
          fftw_execute_dft_c2r(b, src, out[i] + c * ch * pr);
        }
      }
    _mm_sfence();
  };
  const char* names[5] = {"direct", "scratch+stream", "copy-in", "copy-in+stream-out", "stream-out"};
  std::vector<double> t[5];
  for (int r = 0; r < 41; ++r)
    for (int v = 0; v < 5; ++v) {
      const double t0 = now();
      fwd(v == 1);
      bwd(v == 1 || v == 2 || v == 3, v == 1 || v == 3 || v == 4);
      t[v].push_back(now() - t0);
    }
  std::printf("N = %d, the 7 FFTs of a solve, median of 41 [ms]:", n);
  for (int v = 0; v < 5; ++v) {
    std::sort(t[v].begin(), t[v].end());
    std::printf("  %s %.3f", names[v], 1e3 * t[v][20]);
  }
  std::printf("\n");
}
