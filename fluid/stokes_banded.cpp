#include "fluid/stokes_banded.hpp"
#include "fluid/threads.hpp"

#include <algorithm>
#include <cmath>

#include "common/timer.hpp"
#include "fluid/tridiag.hpp"

namespace capsflow::fluid {

StokesBanded::StokesBanded(const Grid& g, double alpha, double beta, bool measure)
    : g_(g), alpha_(alpha), beta_(beta), fft_(g, g.nz, measure), nxh_(g.nx / 2 + 1) {
  const std::size_t ns = fft_.spectral_size();
  fu_.resize(ns);
  fv_.resize(ns);
  fw_.resize(ns);
  fp_.resize(ns);
  for (int m = 0; m < nxh_; ++m) ex_.push_back(std::polar(1.0, 2 * M_PI * m / g.nx));
  for (int m = 0; m < g.ny; ++m) ey_.push_back(std::polar(1.0, 2 * M_PI * m / g.ny));
  factorise();
}

void StokesBanded::set_coefficients(double alpha, double beta) {
  if (alpha == alpha_ && beta == beta_) return;
  alpha_ = alpha;
  beta_ = beta;
  factorise();
}

std::size_t StokesBanded::memory_bytes() const {
  std::size_t b = 4 * fu_.size() * sizeof(cplx) + fq_.size() * sizeof(cplx);
  for (const auto& lu : lu_) b += std::size_t(lu.n()) * (10 * sizeof(double) + sizeof(int));
  return b;
}

// Unknowns of a mode: p_k -> 2k (k = 0..nz-1), w_k -> 2k-1 (k = 1..nz-1). Rows: the divergence of
// the horizontal momentum equations with a = q - Dz w substituted (row 2k, scaled by hz), and the
// w momentum equation (row 2k-1).
void StokesBanded::factorise() {
  const int nz = g_.nz, n = 2 * nz - 1, nyh = g_.ny / 2 + 1;
  lu_.assign(std::size_t(nxh_) * nyh, BandedLU());
  const double hz = g_.hz, c1 = -beta_ / (hz * hz);
#pragma omp parallel for num_threads(threads()) schedule(dynamic)
  for (int key = 0; key < nxh_ * nyh; ++key) {
    const int mx = key % nxh_, my = key / nxh_;
    if (mx == 0 && my == 0) continue;
    const double kap = k2(mx, g_.nx, g_.hx) + k2(my, g_.ny, g_.hy);
    const double c0 = alpha_ + beta_ * kap + 2 * beta_ / (hz * hz);
    BandedLU lu(n, 3, 3);
    for (int k = 0; k < nz; ++k) {
      const int r = 2 * k;
      auto dterm = [&](int j, double coef) {  // -coef * (w_{j+1} - w_j)
        if (j + 1 >= 1 && j + 1 <= nz - 1) lu.add(r, 2 * (j + 1) - 1, -coef);
        if (j >= 1 && j <= nz - 1) lu.add(r, 2 * j - 1, coef);
      };
      dterm(k, (k == 0 || k == nz - 1) ? c0 - c1 : c0);
      if (k > 0) dterm(k - 1, c1);
      if (k < nz - 1) dterm(k + 1, c1);
      lu.add(r, r, -hz * kap);
    }
    for (int k = 1; k < nz; ++k) {
      const int r = 2 * k - 1;
      lu.add(r, r, c0);
      if (k > 1) lu.add(r, r - 2, c1);
      if (k < nz - 1) lu.add(r, r + 2, c1);
      lu.add(r, 2 * k, 1 / hz);
      lu.add(r, 2 * k - 2, -1 / hz);
    }
    lu.factorise();
    lu_[key] = std::move(lu);
  }
}

void StokesBanded::solve_mode(int mx, int my, cplx* cu, cplx* cv, cplx* cw, const cplx* cq, cplx* cp,
                           std::vector<double>& work) {
  const int nz = g_.nz, n = 2 * nz - 1, ny = g_.ny;
  const double hz = g_.hz, c1 = -beta_ / (hz * hz);
  const cplx ex = ex_[mx], ey = ey_[my];
  const cplx gx = (1.0 - std::conj(ex)) / g_.hx, gy = (1.0 - std::conj(ey)) / g_.hy;  // G: backward difference
  const cplx dx = (ex - 1.0) / g_.hx, dy = (ey - 1.0) / g_.hy;                      // D: forward difference
  const double kap = k2(mx, g_.nx, g_.hx) + k2(my, ny, g_.hy);
  const double c0 = alpha_ + beta_ * kap + 2 * beta_ / (hz * hz);
  const BandedLU& lu = lu_[mx + nxh_ * std::min(my, ny - my)];

  cplx* b = reinterpret_cast<cplx*>(work.data());            // n complex
  cplx* x = reinterpret_cast<cplx*>(work.data() + 2 * n);  // 2 nz complex (scratch for u, v)
  double* tw = work.data() + 2 * n + 4 * nz;                 // Thomas multipliers
  auto tc_q = [&](int k) -> cplx {  // (Tc q)_k with odd ghosts
    if (!have_q_) return 0.0;
    const cplx qk = cq[k];
    const cplx qm = k > 0 ? cq[k - 1] : -qk;
    const cplx qp = k + 1 < nz ? cq[k + 1] : -qk;
    return c0 * qk + c1 * (qm + qp);
  };
  for (int k = 0; k < nz; ++k) {
    b[2 * k] = hz * (dx * cu[k] + dy * cv[k] - tc_q(k));
    if (k > 0) b[2 * k - 1] = cw[k];
  }
  lu.solve1(b);
  // u, v from their tridiagonal equations Tc u = f - G p (odd ghosts at the walls): one Thomas
  // elimination for both right-hand sides
  cplx* y = x + nz;
  double bet = c0 - c1;
  x[0] = (cu[0] - gx * b[0]) / bet;
  y[0] = (cv[0] - gy * b[0]) / bet;
  for (int k = 1; k < nz; ++k) {
    tw[k] = c1 / bet;
    bet = (k == nz - 1 ? c0 - c1 : c0) - c1 * tw[k];
    const double ib = 1.0 / bet;
    x[k] = (cu[k] - gx * b[2 * k] - c1 * x[k - 1]) * ib;
    y[k] = (cv[k] - gy * b[2 * k] - c1 * y[k - 1]) * ib;
  }
  for (int k = nz - 2; k >= 0; --k) {
    x[k] -= tw[k + 1] * x[k + 1];
    y[k] -= tw[k + 1] * y[k + 1];
  }
  cw[0] = 0.0;
  for (int k = 0; k < nz; ++k) {
    cu[k] = x[k];
    cv[k] = y[k];
    cp[k] = b[2 * k];
    if (k > 0) cw[k] = b[2 * k - 1];
  }
}

void StokesBanded::solve_mode0(const Walls& walls) {
  const int nz = g_.nz;
  const double hz = g_.hz, c1 = -beta_ / (hz * hz), c0 = alpha_ + 2 * beta_ / (hz * hz);
  const double nn = double(g_.nx) * g_.ny;
  const std::size_t plane = std::size_t(g_.ny) * nxh_;
  std::vector<cplx> x(nz);
  std::vector<double> buf(4 * std::size_t(nz) + 2, c1);
  double *a = buf.data(), *c = a + nz, *d = a + 2 * nz, *tw = a + 3 * nz;
  for (int k = 0; k < nz; ++k) d[k] = (k == 0 || k == nz - 1) ? c0 - c1 : c0;
  for (int comp = 0; comp < 2; ++comp) {
    CField& f = comp == 0 ? fu_ : fv_;
    for (int k = 0; k < nz; ++k) x[k] = f[k * plane];
    if (comp == 0) {  // wall lift: the ghost u_{-1} = 2 U_b - u_0 moves 2 beta U_b / hz^2 to the rhs
      x[0] += nn * 2 * beta_ * walls.u_bottom / (hz * hz);
      x[nz - 1] += nn * 2 * beta_ * walls.u_top / (hz * hz);
    }
    thomas(nz, a, d, c, x.data(), tw);
    for (int k = 0; k < nz; ++k) f[k * plane] = x[k];
  }
  // w from continuity (w_0 = 0), then p from the w equation (p_0 = 0, mean removed).
  std::vector<cplx> w(nz + 1, 0.0), p(nz, 0.0);
  for (int k = 0; k + 1 < nz; ++k) w[k + 1] = w[k] + hz * (have_q_ ? fq_[k * plane] : cplx(0.0));
  cplx mean = 0.0;
  for (int k = 1; k < nz; ++k) {
    const cplx tf = c0 * w[k] + c1 * (w[k - 1] + w[k + 1]);
    p[k] = p[k - 1] + hz * (fw_[k * plane] - tf);
    mean += p[k];
  }
  mean /= double(nz);
  for (int k = 0; k < nz; ++k) {
    fw_[k * plane] = w[k];
    fp_[k * plane] = p[k] - mean;
  }
}

void StokesBanded::solve(const MacField& f, MacField& u, Field& p, const Walls& walls, const Field* q) {
  const Grid& g = g_;
  if (u.u.size() != g.size(Comp::U)) u = MacField(g);
  p.resize(g.cells());
  fft_.forward(f.u.data(), fu_.data());
  fft_.forward(f.v.data(), fv_.data());
  fft_.forward(f.w.data(), fw_.data());  // planes 0..nz-1 (plane 0 is a wall: ignored)
  have_q_ = q != nullptr;
  if (have_q_) {
    fq_.resize(fu_.size());
    fft_.forward(q->data(), fq_.data());
  }
  solve_mode0(walls);
#pragma omp parallel num_threads(threads())
  {
    // one row my at a time: gather the z-columns of all mx into contiguous buffers, solve, scatter
    const int nz = g.nz, nxh = nxh_;
    const std::size_t col = std::size_t(nxh) * nz, plane = std::size_t(g.ny) * nxh;
    std::vector<double> work(2 * (2 * nz - 1) + 6 * nz + 8);
    CField bu(col), bv(col), bw(col), bq(have_q_ ? col : 0), bp(col);
#pragma omp for schedule(static)
    for (int my = 0; my < g.ny; ++my) {
      for (int k = 0; k < nz; ++k) {
        const std::size_t row = k * plane + std::size_t(my) * nxh;
        for (int mx = 0; mx < nxh; ++mx) {
          bu[mx * nz + k] = fu_[row + mx];
          bv[mx * nz + k] = fv_[row + mx];
          bw[mx * nz + k] = fw_[row + mx];
          if (have_q_) bq[mx * nz + k] = fq_[row + mx];
        }
      }
      const int mx0 = my == 0 ? 1 : 0;  // mode (0,0) was solved by solve_mode0
      for (int mx = mx0; mx < nxh; ++mx) {
        const std::size_t o = std::size_t(mx) * nz;
        solve_mode(mx, my, &bu[o], &bv[o], &bw[o], have_q_ ? &bq[o] : nullptr, &bp[o], work);
      }
      for (int k = 0; k < nz; ++k) {
        const std::size_t row = k * plane + std::size_t(my) * nxh;
        for (int mx = mx0; mx < nxh; ++mx) {
          fu_[row + mx] = bu[mx * nz + k];
          fv_[row + mx] = bv[mx * nz + k];
          fw_[row + mx] = bw[mx * nz + k];
          fp_[row + mx] = bp[mx * nz + k];
        }
      }
    }
  }
  const double s = 1.0 / (double(g.nx) * g.ny);
  fft_.backward(fu_.data(), u.u.data());
  fft_.backward(fv_.data(), u.v.data());
  fft_.backward(fw_.data(), u.w.data());
  fft_.backward(fp_.data(), p.data());
  const std::size_t nc = g.cells();
#pragma omp parallel for num_threads(threads())
  for (std::size_t n = 0; n < nc; ++n) {
    u.u[n] *= s;
    u.v[n] *= s;
    u.w[n] *= s;
    p[n] *= s;
  }
  for (std::size_t n = 0; n < g.plane(); ++n) {
    u.w[n] = 0.0;
    u.w[nc + n] = 0.0;
  }
}

double StokesBanded::fft_floor_seconds(int repeats) {
  Field r(g_.cells(), 1.0);
  return median_seconds(repeats, [&] {
    fft_.forward(r.data(), fu_.data());
    fft_.forward(r.data(), fv_.data());
    fft_.forward(r.data(), fw_.data());
    fft_.backward(fu_.data(), r.data());
    fft_.backward(fv_.data(), r.data());
    fft_.backward(fw_.data(), r.data());
    fft_.backward(fw_.data(), r.data());
  });
}

}  // namespace capsflow::fluid
