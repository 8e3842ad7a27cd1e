#include "fluid/stokes_fft.hpp"

#include <algorithm>
#include <cmath>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "common/error.hpp"
#include "common/timer.hpp"
#include "fluid/threads.hpp"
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
struct Layout {  // offsets (in doubles) into a thread's workspace; n = nx/2 + 1, R = nz + 2 rows
  std::size_t n, R;
  std::size_t kap() const { return 0; }
  std::size_t ikap() const { return n; }
  std::size_t ks() const { return 2 * n; }
  std::size_t c0() const { return 3 * n; }
  std::size_t invd() const { return 4 * n; }   // M = L D L^T: 1/D, sub-diagonals e, f of L
  std::size_t e() const { return 4 * n + R * n; }
  std::size_t f() const { return 4 * n + 2 * R * n; }
  std::size_t ib() const { return 4 * n + 3 * R * n; }  // Tc eliminated bottom-up: 1/pivot, multiplier
  std::size_t t() const { return 4 * n + 4 * R * n; }
  std::size_t b() const { return 4 * n + 5 * R * n; }  // Dz w, complex, nz rows
  std::size_t zero() const { return b() + 2 * n * (R - 2); }
  std::size_t size() const { return zero() + 2 * n; }
};
}  // namespace

StokesFFT::StokesFFT(const Grid& g, double alpha, double beta, bool measure)
    : g_(g), alpha_(alpha), beta_(beta), fft_(g, g.nz, measure), nxh_(g.nx / 2 + 1) {
  if (g.nz < 2) throw Error("StokesFFT: nz must be at least 2");
  const std::size_t ns = fft_.spectral_size();
  fu_.resize(ns);
  fv_.resize(ns);
  fw_.resize(ns);
  fp_.resize(ns);
  for (int m = 0; m < nxh_; ++m) {
    const cplx ex = std::polar(1.0, 2 * M_PI * m / g.nx);
    const cplx gx = (1.0 - std::conj(ex)) / g.hx, dx = (ex - 1.0) / g.hx;  // G backward, D forward difference
    kx2_.push_back(k2(m, g.nx, g.hx));
    dxr_.push_back(dx.real());
    dxi_.push_back(dx.imag());
    gxr_.push_back(gx.real());
    gxi_.push_back(gx.imag());
  }
  for (int m = 0; m < g.ny; ++m) {
    const cplx ey = std::polar(1.0, 2 * M_PI * m / g.ny);
    const cplx gy = (1.0 - std::conj(ey)) / g.hy, dy = (ey - 1.0) / g.hy;
    ky2_.push_back(k2(m, g.ny, g.hy));
    dyr_.push_back(dy.real());
    dyi_.push_back(dy.imag());
    gyr_.push_back(gy.real());
    gyi_.push_back(gy.imag());
  }
  // Bands of B = Dz^T Lc Dz (faces 1..nz-1), column by column: b0[l] = B(l,l), b1[l] = B(l+1,l),
  // b2[l] = B(l+2,l); zero outside the matrix.
  const int nz = g.nz;
  const double h = g.hz;
  b0_.assign(nz + 2, 0.0);
  b1_.assign(nz + 2, 0.0);
  b2_.assign(nz + 2, 0.0);
  std::vector<double> a(nz), la(nz);
  for (int l = 1; l < nz; ++l) {
    std::fill(a.begin(), a.end(), 0.0);
    a[l - 1] = 1 / h;  // Dz e_l
    a[l] = -1 / h;
    for (int k = 0; k < nz; ++k) {
      const double am = k > 0 ? a[k - 1] : -a[0], ap = k + 1 < nz ? a[k + 1] : -a[nz - 1];
      la[k] = (2 * a[k] - am - ap) / (h * h);
    }
    auto bj = [&](int j) { return (la[j - 1] - la[j]) / h; };  // (Dz^T y)_j
    b0_[l] = bj(l);
    if (l + 1 < nz) b1_[l] = bj(l + 1);
    if (l + 2 < nz) b2_[l] = bj(l + 2);
  }
}

void StokesFFT::set_coefficients(double alpha, double beta) {
  alpha_ = alpha;
  beta_ = beta;
}

std::size_t StokesFFT::work_doubles() const { return Layout{std::size_t(nxh_), std::size_t(g_.nz) + 2}.size(); }

std::size_t StokesFFT::memory_bytes() const {
  std::size_t b = 4 * fu_.size() * sizeof(cplx) + fq_.size() * sizeof(cplx);
  for (const auto& w : work_) b += w.size() * sizeof(double);
  return b;
}

void StokesFFT::factorise_row(int key, double* wk) const {
  const int nz = g_.nz, n = nxh_, m0 = key == 0 ? 1 : 0;
  const Layout L{std::size_t(n), std::size_t(nz) + 2};
  const double ih2 = 1 / (g_.hz * g_.hz), al = alpha_, be = beta_, c1 = -be * ih2;
  double *kap = wk + L.kap(), *ikap = wk + L.ikap(), *c0 = wk + L.c0();
  double *invd = wk + L.invd(), *e = wk + L.e(), *f = wk + L.f(), *ib = wk + L.ib(), *t = wk + L.t();
  #pragma omp simd
  for (int m = m0; m < n; ++m) {
    kap[m] = kx2_[m] + ky2_[key];
    ikap[m] = 1 / kap[m];
    c0[m] = al + be * kap[m] + 2 * be * ih2;
  }
  // rows 0, nz, nz+1 of the factors are zero (no unknown there); the recurrences read them
  for (std::size_t r : {std::size_t(0), std::size_t(nz), std::size_t(nz) + 1})
    for (double* x : {invd, e, f, t}) std::fill(x + r * n, x + (r + 1) * n, 0.0);
  // M = L D L^T, L unit lower with L(j,j-1) = e_j, L(j,j-2) = f_j; with m1_j = M(j,j+1),
  // m2_j = M(j,j+2): f_j = m2_{j-2}/d_{j-2}, e_j = (m1_{j-1} - m2_{j-2} e_{j-1})/d_{j-1},
  // d_j = M(j,j) - e_j (m1_{j-1} - m2_{j-2} e_{j-1}) - f_j m2_{j-2}.
  for (int j = 1; j < nz; ++j) {
    const double lf1 = j >= 2 ? -ih2 : 0.0;  // Lf(j-1, j)
    const double B0 = b0_[j], B1 = b1_[j - 1], B2 = j >= 2 ? b2_[j - 2] : 0.0;
    const double *e1 = e + (j - 1) * n, *id1 = invd + (j - 1) * n, *id2 = invd + (j >= 2 ? j - 2 : 0) * n;
    double *ej = e + j * n, *fj = f + j * n, *idj = invd + j * n;
    #pragma omp simd
    for (int m = m0; m < n; ++m) {
      const double a1 = al + 2 * be * kap[m];
      const double mm0 = kap[m] * (al + be * kap[m]) + 2 * a1 * ih2 + be * B0;
      const double m1 = a1 * lf1 + be * B1, m2 = be * B2;
      const double ff = m2 * id2[m], g1 = m1 - m2 * e1[m], ee = g1 * id1[m];
      ej[m] = ee;
      fj[m] = ff;
      idj[m] = 1 / (mm0 - ee * g1 - ff * m2);
    }
  }
  // Tc (diagonal c0, minus c1 at each wall row for the odd ghost) eliminated from the bottom:
  // beta_k = d_k - c1 t_{k+1}, t_k = c1 / beta_k.
  for (int k = nz - 1; k >= 0; --k) {
    const double dc = -c1 * ((k == 0) + (k == nz - 1));
    const double* t1 = t + (k + 1) * n;
    double *ibk = ib + k * n, *tk = t + k * n;
    #pragma omp simd
    for (int m = m0; m < n; ++m) {
      const double ibm = 1 / (c0[m] + dc - c1 * t1[m]);
      ibk[m] = ibm;
      tk[m] = c1 * ibm;
    }
  }
}

template <bool HasQ>
void StokesFFT::solve_row(int my, double* wk, double s) {
  const int nz = g_.nz, n = nxh_, m0 = my == 0 ? 1 : 0;
  const Layout L{std::size_t(n), std::size_t(nz) + 2};
  const double ih = 1 / g_.hz, c1 = -beta_ * ih * ih;
  const double dyr = dyr_[my], dyi = dyi_[my], gyr = gyr_[my], gyi = gyi_[my];
  double *kap = wk + L.kap(), *ikap = wk + L.ikap(), *ks = wk + L.ks(), *c0 = wk + L.c0();
  const double *invd = wk + L.invd(), *e = wk + L.e(), *f = wk + L.f(), *ib = wk + L.ib(), *t = wk + L.t();
  double *b = wk + L.b(), *zero = wk + L.zero();
  for (int m = m0; m < n; ++m) ks[m] = kap[m] * s;
  std::fill(zero, zero + 2 * n, 0.0);
  const std::size_t plane = std::size_t(g_.ny) * n;
  auto row = [&](CField& x, int k) { return reinterpret_cast<double*>(x.data() + k * plane + std::size_t(my) * n); };
  const double *dxr = dxr_.data(), *dxi = dxi_.data(), *gxr = gxr_.data(), *gxi = gxi_.data();

  // 1. r = s (Dx fu + Dy fv - Tc q) on the cells (kept in the p rows); the rhs kappa s fw + Gz r of
  //    M w on the faces, forward substitution with L (y kept in the w rows; row 0 is the wall).
  {
    double* w0 = row(fw_, 0);
    for (int m = 2 * m0; m < 2 * n; ++m) w0[m] = 0.0;
  }
  for (int k = 0; k < nz; ++k) {
    const double *fu = row(fu_, k), *fv = row(fv_, k);
    double* r = row(fp_, k);
    const double *q = nullptr, *qm = nullptr, *qp = nullptr;
    double sm = 1, sp = 1;
    if constexpr (HasQ) {
      q = row(fq_, k);
      qm = k > 0 ? row(fq_, k - 1) : q;
      qp = k + 1 < nz ? row(fq_, k + 1) : q;
      sm = k > 0 ? c1 : -c1;
      sp = k + 1 < nz ? c1 : -c1;
    }
    #pragma omp simd
    for (int m = m0; m < n; ++m) {
      const double ur = fu[2 * m], ui = fu[2 * m + 1], vr = fv[2 * m], vi = fv[2 * m + 1];
      double rr = dxr[m] * ur - dxi[m] * ui + dyr * vr - dyi * vi;
      double ri = dxr[m] * ui + dxi[m] * ur + dyr * vi + dyi * vr;
      if constexpr (HasQ) {
        rr -= c0[m] * q[2 * m] + sm * qm[2 * m] + sp * qp[2 * m];
        ri -= c0[m] * q[2 * m + 1] + sm * qm[2 * m + 1] + sp * qp[2 * m + 1];
      }
      r[2 * m] = s * rr;
      r[2 * m + 1] = s * ri;
    }
    if (k == 0) continue;
    const double* rm = row(fp_, k - 1);
    double* y = row(fw_, k);
    const double* y1 = row(fw_, k - 1);
    const double* y2 = k >= 2 ? row(fw_, k - 2) : zero;
    const double *ek = e + k * n, *fk = f + k * n;
    #pragma omp simd
    for (int m = m0; m < n; ++m) {
      y[2 * m] = ks[m] * y[2 * m] + (r[2 * m] - rm[2 * m]) * ih - ek[m] * y1[2 * m] - fk[m] * y2[2 * m];
      y[2 * m + 1] = ks[m] * y[2 * m + 1] + (r[2 * m + 1] - rm[2 * m + 1]) * ih - ek[m] * y1[2 * m + 1] -
                     fk[m] * y2[2 * m + 1];
    }
  }
  // 2. back substitution for w (top down), b = Dz w; one cell behind it the pressure
  //    p = -(Tc b + r) / kappa and the bottom-up elimination of Tc u = s fu - Gx p (and v).
  auto cell = [&](int k) {
    const double* bk = b + 2 * std::size_t(k) * n;
    const double* bm = k > 0 ? bk - 2 * n : bk;
    const double* bp = k + 1 < nz ? bk + 2 * n : bk;
    const double sm = k > 0 ? c1 : -c1, sp = k + 1 < nz ? c1 : -c1;
    double *p = row(fp_, k), *fu = row(fu_, k), *fv = row(fv_, k);
    const double* zu1 = k + 1 < nz ? row(fu_, k + 1) : zero;
    const double* zv1 = k + 1 < nz ? row(fv_, k + 1) : zero;
    const double* ibk = ib + k * n;
    #pragma omp simd
    for (int m = m0; m < n; ++m) {
      const double pr = -(c0[m] * bk[2 * m] + sm * bm[2 * m] + sp * bp[2 * m] + p[2 * m]) * ikap[m];
      const double pi = -(c0[m] * bk[2 * m + 1] + sm * bm[2 * m + 1] + sp * bp[2 * m + 1] + p[2 * m + 1]) * ikap[m];
      p[2 * m] = pr;
      p[2 * m + 1] = pi;
      fu[2 * m] = (s * fu[2 * m] - (gxr[m] * pr - gxi[m] * pi) - c1 * zu1[2 * m]) * ibk[m];
      fu[2 * m + 1] = (s * fu[2 * m + 1] - (gxr[m] * pi + gxi[m] * pr) - c1 * zu1[2 * m + 1]) * ibk[m];
      fv[2 * m] = (s * fv[2 * m] - (gyr * pr - gyi * pi) - c1 * zv1[2 * m]) * ibk[m];
      fv[2 * m + 1] = (s * fv[2 * m + 1] - (gyr * pi + gyi * pr) - c1 * zv1[2 * m + 1]) * ibk[m];
    }
  };
  for (int j = nz - 1; j >= 1; --j) {
    double* w = row(fw_, j);
    const double* w1 = j + 1 < nz ? row(fw_, j + 1) : zero;
    const double* w2 = j + 2 < nz ? row(fw_, j + 2) : zero;
    const double *e1 = e + (j + 1) * n, *f2 = f + (j + 2) * n, *idj = invd + j * n;
    double* bj = b + 2 * std::size_t(j) * n;
    #pragma omp simd
    for (int m = m0; m < n; ++m) {
      const double wr = w[2 * m] * idj[m] - e1[m] * w1[2 * m] - f2[m] * w2[2 * m];
      const double wi = w[2 * m + 1] * idj[m] - e1[m] * w1[2 * m + 1] - f2[m] * w2[2 * m + 1];
      w[2 * m] = wr;
      w[2 * m + 1] = wi;
      bj[2 * m] = (w1[2 * m] - wr) * ih;
      bj[2 * m + 1] = (w1[2 * m + 1] - wi) * ih;
    }
    if (j + 1 < nz) cell(j + 1);
  }
  {
    const double* w1 = row(fw_, 1);
    for (int m = 2 * m0; m < 2 * n; ++m) b[m] = w1[m] * ih;
  }
  cell(1);
  cell(0);
  // 3. back substitution of the u, v tridiagonal solves (top down)
  for (int k = 1; k < nz; ++k) {
    double *fu = row(fu_, k), *fv = row(fv_, k);
    const double *fu1 = row(fu_, k - 1), *fv1 = row(fv_, k - 1), *tk = t + k * n;
    #pragma omp simd
    for (int m = m0; m < n; ++m) {
      fu[2 * m] -= tk[m] * fu1[2 * m];
      fu[2 * m + 1] -= tk[m] * fu1[2 * m + 1];
      fv[2 * m] -= tk[m] * fv1[2 * m];
      fv[2 * m + 1] -= tk[m] * fv1[2 * m + 1];
    }
  }
}

void StokesFFT::solve_mode0(const Walls& walls, double scale, bool has_q) {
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
    for (int k = 0; k < nz; ++k) f[k * plane] = scale * x[k];
  }
  // w from continuity (w_0 = 0), then p from the w equation (p_0 = 0, mean removed).
  std::vector<cplx> w(nz + 1, 0.0), p(nz, 0.0);
  for (int k = 0; k + 1 < nz; ++k) w[k + 1] = w[k] + hz * (has_q ? fq_[k * plane] : cplx(0.0));
  cplx mean = 0.0;
  for (int k = 1; k < nz; ++k) {
    const cplx tf = c0 * w[k] + c1 * (w[k - 1] + w[k + 1]);
    p[k] = p[k - 1] + hz * (fw_[k * plane] - tf);
    mean += p[k];
  }
  mean /= double(nz);
  for (int k = 0; k < nz; ++k) {
    fw_[k * plane] = scale * w[k];
    fp_[k * plane] = scale * (p[k] - mean);
  }
}

void StokesFFT::solve(const MacField& f, MacField& u, Field& p, const Walls& walls, const Field* q) {
  const Grid& g = g_;
  if (u.u.size() != g.size(Comp::U)) u = MacField(g);
  p.resize(g.cells());
  fft_.forward(f.u.data(), fu_.data());
  fft_.forward(f.v.data(), fv_.data());
  fft_.forward(f.w.data(), fw_.data());  // planes 0..nz-1 (plane 0 is a wall: ignored)
  if (q) {
    fq_.resize(fu_.size());
    fft_.forward(q->data(), fq_.data());
  }
  const double s = 1.0 / (double(g.nx) * g.ny);  // FFTW's normalisation, applied in the mode solves
  solve_mode0(walls, s, q != nullptr);
  const int T = threads(), npairs = g.ny / 2 + 1;
  if (int(work_.size()) < T) work_.resize(T);
  for (int i = 0; i < T; ++i) work_[i].resize(work_doubles());
#pragma omp parallel num_threads(T)
  {
    int id = 0;
#ifdef _OPENMP
    id = omp_get_thread_num();
#endif
    double* wk = work_[id].data();
#pragma omp for schedule(static)
    for (int key = 0; key < npairs; ++key) {
      factorise_row(key, wk);
      for (int my : {key, g.ny - key}) {
        if (q)
          solve_row<true>(my, wk, s);
        else
          solve_row<false>(my, wk, s);
        if (key == 0 || 2 * key == g.ny) break;  // a row of its own
      }
    }
  }
  fft_.backward(fu_.data(), u.u.data());
  fft_.backward(fv_.data(), u.v.data());
  fft_.backward(fw_.data(), u.w.data());
  fft_.backward(fp_.data(), p.data());
  const std::size_t nc = g.cells();
  for (std::size_t n = 0; n < g.plane(); ++n) {
    u.w[n] = 0.0;
    u.w[nc + n] = 0.0;
  }
}

double StokesFFT::fft_floor_seconds(int repeats) {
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
