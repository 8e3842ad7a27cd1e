#include "fluid/stokes_fft.hpp"

#include <algorithm>
#include <cmath>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "common/error.hpp"
#include "common/profile.hpp"
#include "common/timer.hpp"
#include "fluid/threads.hpp"
#include "fluid/stokes_modes.hpp"
#include "fluid/tridiag.hpp"

// Per Fourier mode (kappa = kx^2 + ky^2 > 0), with Tc = alpha + beta (kappa - d_zz) on cell values
// (odd ghosts at the walls), Tf the same on the interior w faces (w = 0 on the walls), Dz the
// face-to-cell difference and Gz = -Dz^T: the horizontal momentum equations Tc u + Gx p = fu,
// Tc v + Gy p = fv, their divergence with a = Dx u + Dy v = q - Dz w,
//     Tc a - kappa p = r_h = Dx fu + Dy fv   =>   kappa p = -(Tc Dz w + r),  r = r_h - Tc q,
// and the w equation Tf w + Gz p = fw give, with the pressure eliminated,
//     M w = kappa fw + Gz r,   M = kappa Tf + Dz^T Tc Dz
//         = kappa sigma I + (alpha + 2 beta kappa) Lf + beta Dz^T Lc Dz,   sigma = alpha + beta kappa,
// (Lf = Dz^T Dz, Lc: the cell Laplacians with the same wall conditions), a symmetric positive
// definite pentadiagonal matrix: LDL^T without pivoting. Then p from the line above and u, v from
// Tc u = fu - Gx p. All three are exact eliminations of the same linear system.

namespace capsflow::fluid {

namespace {
constexpr int kChunk = 2;  // planes per FFT chunk (load balance; measured: 1-16 cost the same)
}

StokesFFT::StokesFFT(const Grid& g, double alpha, double beta, bool measure)
    : g_(g), alpha_(alpha), beta_(beta), fft_(g, g.nz, measure, false, kChunk), nxh_(g.nx / 2 + 1) {
  if (g.nz < 2) throw Error("StokesFFT: nz must be at least 2");
  const std::size_t ns = fft_.spectral_size();
  fu_.resize(ns);
  fv_.resize(ns);
  fw_.resize(ns);
  fp_.resize(ns);
  for (int m = 0; m < nxh_; ++m) kx2_.push_back(k2(m, g.nx, g.hx));
  for (int m = 0; m < g.ny; ++m) ky2_.push_back(k2(m, g.ny, g.hy));
  modes::DifferenceLanes d = modes::difference_lanes(g.nx, g.hx, g.ny, g.hy);
  dxr_ = std::move(d.dxr), dxs_ = std::move(d.dxs), gxr_ = std::move(d.gxr), gxs_ = std::move(d.gxs);
  dyr_ = std::move(d.dyr), dyi_ = std::move(d.dyi), gyr_ = std::move(d.gyr), gyi_ = std::move(d.gyi);
  modes::dz_lc_dz_bands(g.nz, g.hz, b0_, b1_, b2_);
}

void StokesFFT::set_coefficients(double alpha, double beta) {
  alpha_ = alpha;
  beta_ = beta;
}

std::size_t StokesFFT::memory_bytes() const {
  std::size_t b = 4 * fu_.size() * sizeof(cplx) + fq_.size() * sizeof(cplx);
  for (const auto& w : work_) b += w.bytes();
  for (const auto& x : scratch_) b += x.size() * sizeof(double);
  return b;
}

void StokesFFT::solve_mode0(const Walls& walls, double scale, bool has_q) {
  const std::size_t plane = std::size_t(g_.ny) * nxh_;
  solve_mode0_column(g_, alpha_, beta_, walls, scale, {fu_.data(), fv_.data(), fw_.data(), fp_.data()},
                     has_q ? fq_.data() : nullptr, plane);
}

// The mode (0, 0) of every plane (stride apart in each array): u, v by tridiagonal solves with the
// walls' lift, w from continuity, p from the w equation (mean removed).
void solve_mode0_column(const Grid& g, double alpha, double beta, const Walls& walls, double scale,
                        const std::array<cplx*, 4>& fuvwp, const cplx* fq, std::size_t plane) {
  const int nz = g.nz;
  const double hz = g.hz, c1 = -beta / (hz * hz), c0 = alpha + 2 * beta / (hz * hz);
  const double nn = double(g.nx) * g.ny;
  std::vector<cplx> x(nz);
  std::vector<double> buf(4 * std::size_t(nz) + 2, c1);
  double *a = buf.data(), *c = a + nz, *d = a + 2 * nz, *tw = a + 3 * nz;
  for (int k = 0; k < nz; ++k) d[k] = (k == 0 || k == nz - 1) ? c0 - c1 : c0;
  for (int comp = 0; comp < 2; ++comp) {
    cplx* f = fuvwp[comp];
    for (int k = 0; k < nz; ++k) x[k] = f[k * plane];
    if (comp == 0) {  // wall lift: the ghost u_{-1} = 2 U_b - u_0 moves 2 beta U_b / hz^2 to the rhs
      x[0] += nn * 2 * beta * walls.u_bottom / (hz * hz);
      x[nz - 1] += nn * 2 * beta * walls.u_top / (hz * hz);
    }
    thomas(nz, a, d, c, x.data(), tw);
    for (int k = 0; k < nz; ++k) f[k * plane] = scale * x[k];
  }
  // w from continuity (w_0 = 0), then p from the w equation (p_0 = 0, mean removed).
  cplx *fw = fuvwp[2], *fp = fuvwp[3];
  std::vector<cplx> w(nz + 1, 0.0), p(nz, 0.0);
  for (int k = 0; k + 1 < nz; ++k) w[k + 1] = w[k] + hz * (fq ? fq[k * plane] : cplx(0.0));
  cplx mean = 0.0;
  for (int k = 1; k < nz; ++k) {
    const cplx tf = c0 * w[k] + c1 * (w[k - 1] + w[k + 1]);
    p[k] = p[k - 1] + hz * (fw[k * plane] - tf);
    mean += p[k];
  }
  mean /= double(nz);
  for (int k = 0; k < nz; ++k) {
    fw[k * plane] = scale * w[k];
    if (fp) fp[k * plane] = scale * (p[k] - mean);
  }
}

// A chunk of planes that is zero (a spread force away from the capsule) has a zero transform.
void StokesFFT::forward_chunk(int c, const double* in, CField& out) const {
  const std::size_t pr = g_.plane(), ps = std::size_t(g_.ny) * nxh_;
  const std::size_t k0 = std::size_t(c) * kChunk, k1 = std::min<std::size_t>(k0 + kChunk, g_.nz);
  const double *b = in + k0 * pr, *e = in + k1 * pr;
  if (all_zero(b, e)) {
    std::fill(out.begin() + k0 * ps, out.begin() + k1 * ps, cplx(0.0));
    return;
  }
  fft_.forward_chunk(c, in, out.data());
}

// One parallel region per solve: the 2D FFTs in chunks of planes (the same plans on every thread
// count), the row pairs, the inverse FFTs; the mode (0,0) with the row pair 0. Dynamic schedules:
// on a shared machine a thread that loses its core leaves its remaining chunks to the other.
void StokesFFT::run(const MacField& f, MacField& u, Field* p, const Walls& walls, const Field* q) {
  const profile::Scope prof(profile::kFluid);
  const Grid& g = g_;
  if (u.u.size() != g.size(Comp::U)) u = MacField(g);
  if (p) p->resize(g.cells());
  if (q) fq_.resize(fu_.size());
  const double s = 1.0 / (double(g.nx) * g.ny);  // FFTW's normalisation, applied in the mode solves
  const int T = threads(), npairs = g.ny / 2 + 1, nz = g.nz, nc = fft_.chunks();
  if (int(work_.size()) < T) work_.resize(T);
  for (int i = 0; i < T; ++i)
    if (work_[i].bz.size() != std::size_t(2 * nz) * nxh_) work_[i].resize(nz, nxh_);
  ensure_scratch(T);
  const modes::Bands bands{nz,          nxh_,        1 / g.hz,    kx2_.data(), b0_.data(), b1_.data(),
                           b2_.data(),  dxr_.data(), dxs_.data(), gxr_.data(), gxs_.data()};
  const std::size_t plane = 2 * std::size_t(g.ny) * nxh_;  // in doubles
  auto base = [&](CField& x, int my) { return reinterpret_cast<double*>(x.data() + std::size_t(my) * nxh_); };
#pragma omp parallel num_threads(T)
  {
    int id = 0;
#ifdef _OPENMP
    id = omp_get_thread_num();
#endif
    modes::Factors& F = work_[id];
    double* scratch = scratch_[id].data();
#pragma omp for schedule(dynamic, 1)
    for (int c = 0; c < nc; ++c) {
      forward_chunk(c, f.u.data(), fu_);
      forward_chunk(c, f.v.data(), fv_);
      forward_chunk(c, f.w.data(), fw_);  // planes 0..nz-1 (plane 0 is a wall: ignored)
      if (q) forward_chunk(c, q->data(), fq_);
    }
#pragma omp for schedule(dynamic, kKeysPerChunk)
    for (int key = 0; key < npairs; ++key) {
      const int m0 = key == 0 ? 1 : 0;
      if (key == 0) solve_mode0(walls, s, q != nullptr);
      modes::factorise(bands, alpha_, beta_, ky2_[key], s, m0, F);
      for (int my : {key, g.ny - key}) {  // the rows my, ny - my share the factors
        const modes::Row R{base(fu_, my), base(fv_, my), base(fw_, my), base(fp_, my), q ? base(fq_, my) : nullptr,
                           plane,         dyr_[my],      dyi_[my],      gyr_[my],      gyi_[my]};
        modes::solve_row(bands, beta_, s, F, m0, R);
        if (key == 0 || 2 * key == g.ny) break;  // a row of its own
      }
    }
#pragma omp for schedule(dynamic, 1)
    for (int c = 0; c < nc; ++c) {
      fft_.backward_chunk(c, fu_.data(), u.u.data(), scratch);
      fft_.backward_chunk(c, fv_.data(), u.v.data(), scratch);
      fft_.backward_chunk(c, fw_.data(), u.w.data(), scratch);
      if (p) fft_.backward_chunk(c, fp_.data(), p->data(), scratch);
    }
  }
  const std::size_t nc3 = g.cells();
  for (std::size_t n = 0; n < g.plane(); ++n) {
    u.w[n] = 0.0;
    u.w[nc3 + n] = 0.0;
  }
}

// The faster of the full-batch plans and the chunked execution of the solve (the lower floor).
double StokesFFT::fft_floor_seconds(int repeats) {
  Field r(g_.cells(), 1.0);
  const double batch = median_seconds(repeats, [&] {
    fft_.forward(r.data(), fu_.data());
    fft_.forward(r.data(), fv_.data());
    fft_.forward(r.data(), fw_.data());
    fft_.backward(fu_.data(), r.data());
    fft_.backward(fv_.data(), r.data());
    fft_.backward(fw_.data(), r.data());
    fft_.backward(fw_.data(), r.data());
  });
  const int nc = fft_.chunks();
  const double chunked = median_seconds(repeats, [&] {
#pragma omp parallel num_threads(threads())
    {
#pragma omp for schedule(static)
      for (int c = 0; c < nc; ++c) {
        fft_.forward_chunk(c, r.data(), fu_.data());
        fft_.forward_chunk(c, r.data(), fv_.data());
        fft_.forward_chunk(c, r.data(), fw_.data());
      }
#pragma omp for schedule(static)
      for (int c = 0; c < nc; ++c) {
        fft_.backward_chunk(c, fu_.data(), r.data());
        fft_.backward_chunk(c, fv_.data(), r.data());
        fft_.backward_chunk(c, fw_.data(), r.data());
        fft_.backward_chunk(c, fw_.data(), r.data());
      }
    }
  });
  return std::min(batch, chunked);
}

void StokesFFT::ensure_scratch(int T) {
  if (int(scratch_.size()) < T) scratch_.resize(T);
  for (int i = 0; i < T; ++i) scratch_[i].resize(fft_.chunk_reals());
}

double StokesFFT::fft_io_seconds(const MacField& f, MacField& u, Field& p, int repeats) {
  if (u.u.size() != g_.size(Comp::U)) u = MacField(g_);
  p.resize(g_.cells());
  const int nc = fft_.chunks(), T = threads();
  ensure_scratch(T);
  return median_seconds(repeats, [&] {
#pragma omp parallel num_threads(T)
    {
      int id = 0;
#ifdef _OPENMP
      id = omp_get_thread_num();
#endif
      double* scratch = scratch_[id].data();
#pragma omp for schedule(dynamic, 1)
      for (int c = 0; c < nc; ++c) {
        fft_.forward_chunk(c, f.u.data(), fu_.data());
        fft_.forward_chunk(c, f.v.data(), fv_.data());
        fft_.forward_chunk(c, f.w.data(), fw_.data());
      }
#pragma omp for schedule(dynamic, 1)
      for (int c = 0; c < nc; ++c) {  // as the solve does them (streamed); the pressure's
                                      // transform reads what the last solve or repeat left in fp_
        fft_.backward_chunk(c, fu_.data(), u.u.data(), scratch);
        fft_.backward_chunk(c, fv_.data(), u.v.data(), scratch);
        fft_.backward_chunk(c, fw_.data(), u.w.data(), scratch);
        fft_.backward_chunk(c, fp_.data(), p.data(), scratch);
      }
    }
  });
}

}  // namespace capsflow::fluid
