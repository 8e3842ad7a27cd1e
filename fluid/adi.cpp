#include "fluid/adi.hpp"
#include "fluid/threads.hpp"

#include <algorithm>
#include <vector>


namespace capsflow::fluid {

namespace {

// Batched Thomas on [q][p] arrays (stride m), lines p in [p0, p1). cp: n*m, bet: m.
void thomas_batch(int n, int m, int p0, int p1, const double* a, const double* b, const double* c, double* x,
                  double* cp, double* bet) {
  for (int p = p0; p < p1; ++p) {
    bet[p] = b[p];
    x[p] /= bet[p];
  }
  for (int q = 1; q < n; ++q) {
    const std::size_t o = std::size_t(q) * m;
    for (int p = p0; p < p1; ++p) {
      cp[o + p] = c[o - m + p] / bet[p];
      bet[p] = b[o + p] - a[o + p] * cp[o + p];
      x[o + p] = (x[o + p] - a[o + p] * x[o - m + p]) / bet[p];
    }
  }
  for (int q = n - 2; q >= 0; --q) {
    const std::size_t o = std::size_t(q) * m;
    for (int p = p0; p < p1; ++p) x[o + p] -= cp[o + m + p] * x[o + m + p];
  }
}

// Batched cyclic Thomas (Sherman–Morrison): a[0] couples q = 0 to n-1, c[n-1] couples n-1 to 0.
// b is modified (restored on exit is not needed). work: 2*n*m + 2*m.
void thomas_cyclic_batch(int n, int m, const double* a, double* b, const double* c, double* x, double* work) {
  double *z = work, *cp = work + std::size_t(n) * m, *bet = cp + std::size_t(n) * m, *gam = bet + m;
  const std::size_t last = std::size_t(n - 1) * m;
  for (int p = 0; p < m; ++p) {
    gam[p] = -b[p];
    b[p] -= gam[p];
    b[last + p] -= a[p] * c[last + p] / gam[p];
  }
  std::fill(z, z + std::size_t(n) * m, 0.0);
  for (int p = 0; p < m; ++p) {
    z[p] = gam[p];
    z[last + p] = c[last + p];
  }
  thomas_batch(n, m, 0, m, a, b, c, x, cp, bet);
  thomas_batch(n, m, 0, m, a, b, c, z, cp, bet);
  for (int p = 0; p < m; ++p) {
    const double f = (x[p] + a[p] * x[last + p] / gam[p]) / (1.0 + z[p] + a[p] * z[last + p] / gam[p]);
    for (int q = 0; q < n; ++q) x[std::size_t(q) * m + p] -= f * z[std::size_t(q) * m + p];
  }
}

// Viscosity on the - and + side of unknown (i,j,k) of component c along dir.
inline void side_mu(const MuStencil& m, const Grid& g, int c, int dir, int i, int j, int k, double& mm, double& mp) {
  if (c == 0) {
    if (dir == 0) { mp = m.c(i, j, k); mm = m.c(g.im(i), j, k); }
    else if (dir == 1) { mp = m.xy(i, g.jp(j), k); mm = m.xy(i, j, k); }
    else { mp = m.xz(i, j, k + 1); mm = m.xz(i, j, k); }
  } else if (c == 1) {
    if (dir == 0) { mp = m.xy(g.ip(i), j, k); mm = m.xy(i, j, k); }
    else if (dir == 1) { mp = m.c(i, j, k); mm = m.c(i, g.jm(j), k); }
    else { mp = m.yz(i, j, k + 1); mm = m.yz(i, j, k); }
  } else {
    if (dir == 0) { mp = m.xz(g.ip(i), j, k); mm = m.xz(i, j, k); }
    else if (dir == 1) { mp = m.yz(i, g.jp(j), k); mm = m.yz(i, j, k); }
    else { mp = m.c(i, j, k); mm = m.c(i, j, k - 1); }
  }
  if (dir == 2 && c != 2) {  // cell-centred u, v at a wall: the ghost d_{-1} = -d_0 doubles the wall flux
    if (k == 0) mm *= 2;
    if (k == g.nz - 1) mp *= 2;
  }
}

// x lines: each plane is transposed to [i][j] so that the cyclic solves run batched over j.
void sweep_x(const Grid& g, const MuStencil& m, double s, int c, Field& f) {
  const int nx = g.nx, ny = g.ny, k0 = c == 2 ? 1 : 0, k1 = g.nz;  // w: interior faces 1..nz-1
  const double h2 = g.hx * g.hx;
  const std::size_t P = g.plane();
#pragma omp parallel num_threads(threads())
  {
    std::vector<double> a(P), b(P), cc(P), x(P), work(2 * P + 2 * std::size_t(ny));
#pragma omp for schedule(static)
    for (int k = k0; k < k1; ++k) {
      double* fk = f.data() + std::size_t(k) * P;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          double mm, mp;
          side_mu(m, g, c, 0, i, j, k, mm, mp);
          const std::size_t n = std::size_t(i) * ny + j;
          a[n] = -s * mm / h2;
          cc[n] = -s * mp / h2;
          b[n] = 1 + s * (mm + mp) / h2;
          x[n] = fk[std::size_t(j) * nx + i];
        }
      thomas_cyclic_batch(nx, ny, a.data(), b.data(), cc.data(), x.data(), work.data());
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) fk[std::size_t(j) * nx + i] = x[std::size_t(i) * ny + j];
    }
  }
}

void sweep_y(const Grid& g, const MuStencil& m, double s, int c, Field& f) {
  const int nx = g.nx, ny = g.ny, k0 = c == 2 ? 1 : 0, k1 = g.nz;
  const double h2 = g.hy * g.hy;
  const std::size_t P = g.plane();
#pragma omp parallel num_threads(threads())
  {
    std::vector<double> a(P), b(P), cc(P), work(2 * P + 2 * std::size_t(nx));
#pragma omp for schedule(static)
    for (int k = k0; k < k1; ++k) {
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          double mm, mp;
          side_mu(m, g, c, 1, i, j, k, mm, mp);
          const std::size_t n = std::size_t(j) * nx + i;
          a[n] = -s * mm / h2;
          cc[n] = -s * mp / h2;
          b[n] = 1 + s * (mm + mp) / h2;
        }
      thomas_cyclic_batch(ny, nx, a.data(), b.data(), cc.data(), f.data() + std::size_t(k) * P, work.data());
    }
  }
}

void sweep_z(const Grid& g, const MuStencil& m, double s, int c, Field& f, std::vector<double>& buf) {  // NOLINT
  const int nx = g.nx, k0 = c == 2 ? 1 : 0, len = c == 2 ? g.nz - 1 : g.nz;
  const int P = int(g.plane());
  const double h2 = g.hz * g.hz;
  const std::size_t N = std::size_t(len) * P;
  if (buf.size() < 4 * N + P) buf.resize(4 * N + P);
  double *a = buf.data(), *b = a + N, *cc = b + N, *cp = cc + N, *bet = cp + N;
  double* x = f.data() + std::size_t(k0) * P;
#pragma omp parallel num_threads(threads())
  {
#pragma omp for schedule(static)
    for (int q = 0; q < len; ++q)
      for (int p = 0; p < P; ++p) {
        double mm, mp;
        const int j = p / nx;
        side_mu(m, g, c, 2, p - j * nx, j, q + k0, mm, mp);
        const std::size_t n = std::size_t(q) * P + p;
        a[n] = -s * mm / h2;
        cc[n] = -s * mp / h2;
        b[n] = 1 + s * (mm + mp) / h2;
      }
#pragma omp for schedule(static)
    for (int chunk = 0; chunk < 8; ++chunk) {  // lines split in 8 contiguous chunks of the plane
      const int p0 = int(std::size_t(P) * chunk / 8), p1 = int(std::size_t(P) * (chunk + 1) / 8);
      thomas_batch(len, P, p0, p1, a, b, cc, x, cp, bet);
    }
  }
}

}  // namespace

void adi_solve(const Grid& g, const EdgeMu* mu, double mu0, double s, MacField& d, std::vector<double>& buf) {
  const MuStencil m{g, mu, mu0};
  for (int c = 0; c < 3; ++c) {
    sweep_x(g, m, s, c, d[c]);
    sweep_y(g, m, s, c, d[c]);
    sweep_z(g, m, s, c, d[c], buf);
  }
}

}  // namespace capsflow::fluid
