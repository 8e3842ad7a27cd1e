#include "fluid/fft.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "fluid/fftw_lock.hpp"

namespace capsflow::fluid {

namespace {
int g_threads = 1;
}

std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

void fftw_setup_threads() {
  static std::once_flag once;
  std::call_once(once, [] { fftw_init_threads(); });
  fftw_plan_with_nthreads(g_threads);
}

void set_threads(int n) { g_threads = n < 1 ? 1 : n; }

int threads() { return g_threads; }

PlaneFFT::PlaneFFT(const Grid& g, int planes, bool measure, bool zfast, int chunk)
    : nx_(g.nx), ny_(g.ny), nxh_(g.nx / 2 + 1), planes_(planes), chunk_(zfast ? 0 : std::min(chunk, planes)) {
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  fftw_setup_threads();
  const std::size_t nr = std::size_t(planes) * nx_ * ny_;
  double* r = fftw_alloc_real(nr);
  fftw_complex* c = fftw_alloc_complex(spectral_size());
  int n[2] = {ny_, nx_};
  const unsigned flags = measure ? FFTW_MEASURE : FFTW_ESTIMATE;
  const int cs = zfast ? planes : 1, cd = zfast ? 1 : ny_ * nxh_;  // spectral stride and distance
  fwd_ = fftw_plan_many_dft_r2c(2, n, planes, r, nullptr, 1, nx_ * ny_, c, nullptr, cs, cd, flags);
  bwd_ = fftw_plan_many_dft_c2r(2, n, planes, c, nullptr, cs, cd, r, nullptr, 1, nx_ * ny_, flags);
  if (chunk_ > 0) {
    // chunk starts keep the 64-byte alignment of the arrays (Field, CField) only if a chunk's
    // size in bytes is a multiple of 64; otherwise FFTW must not assume any alignment
    const std::size_t rb = sizeof(double) * nx_ * ny_ * chunk_, cb = sizeof(cplx) * ny_ * nxh_ * chunk_;
    const unsigned cflags = flags | (rb % 64 == 0 && cb % 64 == 0 ? 0u : unsigned(FFTW_UNALIGNED));
    fftw_plan_with_nthreads(1);
    const int last = planes - (chunks() - 1) * chunk_;
    for (int i = 0; i < 2; ++i) {
      const int m = i == 0 ? chunk_ : last;
      cfwd_[i] = fftw_plan_many_dft_r2c(2, n, m, r, nullptr, 1, nx_ * ny_, c, nullptr, 1, cd, cflags);
      cbwd_[i] = fftw_plan_many_dft_c2r(2, n, m, c, nullptr, 1, cd, r, nullptr, 1, nx_ * ny_, cflags);
    }
    fftw_plan_with_nthreads(threads());
  }
  fftw_free(r);
  fftw_free(c);
}

PlaneFFT::~PlaneFFT() {
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  fftw_destroy_plan(static_cast<fftw_plan>(fwd_));
  fftw_destroy_plan(static_cast<fftw_plan>(bwd_));
  for (void* p : {cfwd_[0], cfwd_[1], cbwd_[0], cbwd_[1]})
    if (p) fftw_destroy_plan(static_cast<fftw_plan>(p));
}

void PlaneFFT::forward(const double* in, cplx* out) const {
  fftw_execute_dft_r2c(static_cast<fftw_plan>(fwd_), const_cast<double*>(in), reinterpret_cast<fftw_complex*>(out));
}

void PlaneFFT::backward(cplx* in, double* out) const {
  fftw_execute_dft_c2r(static_cast<fftw_plan>(bwd_), reinterpret_cast<fftw_complex*>(in), out);
}

void PlaneFFT::forward_chunk(int c, const double* in, cplx* out) const {
  const std::size_t k = std::size_t(c) * chunk_;
  fftw_execute_dft_r2c(static_cast<fftw_plan>(cfwd_[c + 1 == chunks()]), const_cast<double*>(in) + k * nx_ * ny_,
                       reinterpret_cast<fftw_complex*>(out + k * ny_ * nxh_));
}

void PlaneFFT::backward_chunk(int c, cplx* in, double* out) const {
  const std::size_t k = std::size_t(c) * chunk_;
  fftw_execute_dft_c2r(static_cast<fftw_plan>(cbwd_[c + 1 == chunks()]), reinterpret_cast<fftw_complex*>(in + k * ny_ * nxh_),
                       out + k * nx_ * ny_);
}

PlanePairFFT::PlanePairFFT(const Grid& g, bool measure) : nx_(g.nx), ny_(g.ny), nxh_(g.nx / 2 + 1) {
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  fftw_setup_threads();
  double* r = fftw_alloc_real(2 * real_plane());
  fftw_complex* c = fftw_alloc_complex(2 * spectral_plane());
  int n[2] = {ny_, nx_};
  const bool aligned = (sizeof(double) * real_plane()) % 64 == 0 && (sizeof(cplx) * spectral_plane()) % 64 == 0;
  const unsigned flags = (measure ? FFTW_MEASURE : FFTW_ESTIMATE) | (aligned ? 0u : unsigned(FFTW_UNALIGNED));
  const int dr = int(real_plane()), ds = int(spectral_plane());
  fftw_plan_with_nthreads(1);
  for (int i = 0; i < 2; ++i) {
    fwd_[i] = fftw_plan_many_dft_r2c(2, n, i + 1, r, nullptr, 1, dr, c, nullptr, 1, ds, flags);
    bwd_[i] = fftw_plan_many_dft_c2r(2, n, i + 1, c, nullptr, 1, ds, r, nullptr, 1, dr, flags);
  }
  fftw_plan_with_nthreads(threads());
  fftw_free(r);
  fftw_free(c);
}

PlanePairFFT::~PlanePairFFT() {
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  for (void* p : {fwd_[0], fwd_[1], bwd_[0], bwd_[1]})
    if (p) fftw_destroy_plan(static_cast<fftw_plan>(p));
}

void PlanePairFFT::forward(int m, const double* in, cplx* out) const {
  fftw_execute_dft_r2c(static_cast<fftw_plan>(fwd_[m - 1]), const_cast<double*>(in), reinterpret_cast<fftw_complex*>(out));
}

void PlanePairFFT::backward(int m, cplx* in, double* out) const {
  fftw_execute_dft_c2r(static_cast<fftw_plan>(bwd_[m - 1]), reinterpret_cast<fftw_complex*>(in), out);
}

bool all_zero(const double* b, const double* e) {
  for (; b + 32 <= e; b += 32) {
    bool nz = false;
    for (int i = 0; i < 32; ++i) nz |= b[i] != 0.0;
    if (nz) return false;
  }
  for (; b < e; ++b)
    if (*b != 0.0) return false;
  return true;
}

double k2(int m, int n, double h) {
  const double s = std::sin(M_PI * m / n);
  return 4 * s * s / (h * h);
}

}  // namespace capsflow::fluid
