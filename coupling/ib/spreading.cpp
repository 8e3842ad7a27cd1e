#include "coupling/ib/spreading.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/error.hpp"
#include "common/profile.hpp"
#include "coupling/ib/ib_kernel.hpp"
#include "fluid/threads.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace capsflow::coupling {
namespace {

// Below this many points spreading, interpolation and the stencil build run on one thread: their
// OpenMP regions are short (tens of microseconds), and on a shared machine each one waits for a
// thread the scheduler has taken off its core (measured: 2562 nodes, 2 threads, load 8 — 18.7 s
// in these loops against 1.5 s on one thread over the main job's run).
constexpr int kParallelMinPoints = 4096;

int wrap(int i, int n) {
  const int r = i % n;
  return r < 0 ? r + n : r;
}

}  // namespace

Kernel parse_kernel(const char* name) {
  const std::string s(name);
  if (s == "roma3") return Kernel::Roma3;
  if (s == "divfree") return Kernel::DivFree;
  throw Error("unknown transfer kernel '" + s + "' (expected roma3 or divfree)");
}

const char* kernel_name(Kernel k) { return k == Kernel::DivFree ? "divfree" : "roma3"; }

void check_wall_clearance(const fluid::Grid& g, const Points& X, const char* what, Kernel kern) {
  const double reach = kernel_reach(kern);
  const double limit = 0.5 * g.lz - reach * g.hz;
  for (Eigen::Index I = 0; I < X.rows(); ++I) {
    const double x = X(I, 0), y = X(I, 1), z = X(I, 2);
    if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::fabs(z) <= limit) continue;
    std::ostringstream m;
    m.precision(6);
    m << "immersed boundary: " << what << ' ' << I << " at (" << x << ", " << y << ", " << z << ") ";
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z)))
      m << "has a non-finite position (the run has blown up)";
    else
      m << "is within the delta kernel's reach (" << reach << " hz = " << reach * g.hz << ") of the wall z = "
        << (z > 0 ? "+" : "-") << 0.5 * g.lz << ": |z| = " << std::fabs(z) << " > Lz/2 - " << reach << " hz = " << limit
        << " (the capsule has come too close to the wall: enlarge Lz or refine the grid)";
    throw Error(m.str());
  }
}

void Stencil::build(const fluid::Grid& g, const Points& X, const char* what, Kernel kern) {
  const profile::Scope prof(profile::kSpread);
  check_wall_clearance(g, X, what, kern);
  g_ = g;
  kernel_ = kern;
  n_ = static_cast<int>(X.rows());
  e_.resize(3 * std::size_t(n_));
  span_.resize(3 * std::size_t(n_));
  plane_load_.assign(g.nz + 1, 0);
  int* load = plane_load_.data();
  const int nload = g.nz + 1;
  int bad = -1;  // a point whose stencil leaves the grid (reported after the parallel loop)
  int jmin = std::numeric_limits<int>::max(), jmax = std::numeric_limits<int>::min();  // unwrapped rows
#pragma omp parallel for num_threads(fluid::threads()) schedule(static) if (n_ >= kParallelMinPoints) \
    reduction(min : jmin) reduction(max : jmax) reduction(+ : load[:nload])
  for (int I = 0; I < n_; ++I)
    for (int c = 0; c < 3; ++c) {
      // Grid coordinate of the point relative to component c's node (0,0,0) (grid.hpp layout).
      const double sx = X(I, 0) / g.hx - (c == 0 ? 0.0 : 0.5);
      const double sy = X(I, 1) / g.hy - (c == 1 ? 0.0 : 0.5);
      const double sz = (X(I, 2) - g.z0()) / g.hz - (c == 2 ? 0.0 : 0.5);
      const Weights1D kx = transfer_weights(kern, c, 0, sx), ky = transfer_weights(kern, c, 1, sy),
                      kz = transfer_weights(kern, c, 2, sz);
      Entry& e = e_[3 * std::size_t(I) + c];
      e.nx = kx.n;
      e.ny = ky.n;
      e.nz = kz.n;
      for (int a = 0, i = wrap(kx.n0, g.nx); a < kx.n; ++a, ++i) e.ix[a] = static_cast<std::uint32_t>(i == g.nx ? (i = 0) : i);
      for (int a = 0, i = wrap(ky.n0, g.ny); a < ky.n; ++a, ++i) e.iy[a] = static_cast<std::uint32_t>(i == g.ny ? (i = 0) : i);
      jmin = std::min(jmin, ky.n0);
      jmax = std::max(jmax, ky.n0 + ky.n);
      e.wx = kx.w;
      e.wy = ky.w;
      e.wz = kz.w;
      e.k0 = kz.n0;
      // The clearance check keeps u, v stencils in 0..nz-1 and w stencils in 0..nz with zero
      // weight on the wall planes; make that explicit (w = 0 there is not an unknown).
      const int kmax = c == 2 ? g.nz : g.nz - 1;
      if (e.k0 < 0 || e.k0 + e.nz - 1 > kmax) {
#pragma omp critical(capsflow_stencil_bad)
        bad = bad < 0 ? I : std::min(bad, I);
        continue;
      }
      if (c == 2)
        for (int a = 0; a < e.nz; ++a)
          if (e.k0 + a == 0 || e.k0 + a == g.nz) e.wz[a] = 0.0;
      span_[3 * std::size_t(I) + c] = {e.k0, e.k0 + e.nz};
      for (int a = 0; a < e.nz; ++a) ++load[e.k0 + a];
    }
  if (bad >= 0)
    throw Error("immersed boundary: internal error, stencil of point " + std::to_string(bad) + " leaves the grid");
  rows_ = n_ > 0 ? std::array<int, 2>{jmin, jmax} : std::array<int, 2>{0, 0};
}

namespace {
void interpolate(const Stencil& s, const fluid::MacField& u, Points& U, int own0, int own1);
}  // namespace

namespace {
void spread_impl(const Stencil& s, const Points& F, fluid::MacField& f, bool accumulate, const ForceSupport& z,
                 int p0 = 0, int p1 = std::numeric_limits<int>::max()) {  // eq. (49)
  const profile::Scope prof(profile::kSpread);
  const fluid::Grid& g = s.grid();
  if (F.rows() != s.size()) throw Error("spread: " + std::to_string(F.rows()) + " forces for " + std::to_string(s.size()) + " points");
  if (f.u.size() != g.size(fluid::Comp::U) || f.v.size() != g.size(fluid::Comp::V) ||
      f.w.size() != g.size(fluid::Comp::W)) {
    if (accumulate) throw Error("spread: accumulate into a field of the wrong size");
    f = fluid::MacField(g);
    accumulate = true;  // already zero
  }
  const double inv_h3 = 1.0 / (g.hx * g.hy * g.hz);
  const std::size_t nx = g.nx, ny = g.ny;

  // Slabs of planes with about equal numbers of stencil rows (bounds fixed before the parallel
  // region; any split gives the same sums, point order at every grid value).
  int T = 1;
#ifdef _OPENMP
  T = s.size() >= kParallelMinPoints ? std::max(1, std::min(fluid::threads(), g.nz + 1)) : 1;
#endif
  std::vector<int> bound(T + 1, g.nz + 1);
  bound[0] = 0;
  {
    long total = 0;
    for (int x : s.plane_load()) total += x;
    long acc = 0;
    int t = 1;
    for (int k = 0; k <= g.nz && t < T; ++k) {
      acc += s.plane_load()[k];
      while (t < T && acc * T >= total * t) bound[t++] = k + 1;
    }
  }

  auto work = [&](int kb, int ke) {
    kb = std::max(kb, p0), ke = std::min(ke, p1);  // (an MPI rank's planes)
    if (ke <= kb) return;
    if (!accumulate)  // zero the slab's part of the planes and rows that may be nonzero (u, v: 0..nz-1, w: 0..nz)
      for (int c = 0; c < 3; ++c) {
        const std::size_t planes = f[c].size() / g.plane();
        const std::size_t b = std::min<std::size_t>(std::max(kb, z.k0), planes);
        const std::size_t e = std::max(b, std::min<std::size_t>(std::min(ke, z.k1), planes));
        if (long(z.j1) - long(z.j0) >= long(ny)) {
          std::fill(f[c].begin() + b * g.plane(), f[c].begin() + e * g.plane(), 0.0);
          continue;
        }
        for (std::size_t k = b; k < e; ++k)
          for (int j = z.j0; j < z.j1; ++j) {
            const std::size_t row = nx * (std::size_t(wrap(j, int(ny))) + ny * k);
            std::fill(f[c].begin() + row, f[c].begin() + row + nx, 0.0);
          }
      }
    for (int I = 0; I < s.size(); ++I)
      for (int c = 0; c < 3; ++c) {
        const std::array<int, 2>& sp = s.span(I, c);  // (compact: a thread reads only its slab's entries)
        if (sp[1] <= kb || sp[0] >= ke) continue;
        const Stencil::Entry& e = s.entry(I, c);
        fluid::Field& fc = f[c];
        const double Fc = F(I, c) * inv_h3;
        for (int a = 0; a < e.nz; ++a) {
          const int k = e.k0 + a;
          if (k < kb || k >= ke) continue;
          const double fz = Fc * e.wz[a];
          for (int b = 0; b < e.ny; ++b) {
            const std::size_t row = nx * (e.iy[b] + ny * std::size_t(k));
            const double fzy = fz * e.wy[b];
            for (int d = 0; d < e.nx; ++d) fc[row + e.ix[d]] += fzy * e.wx[d];
          }
        }
      }
  };
  if (T == 1) {
    work(0, g.nz + 1);
    return;
  }
#ifdef _OPENMP
#pragma omp parallel num_threads(T)
  {  // (a team smaller than T still covers every slab)
    for (int t = omp_get_thread_num(); t < T; t += omp_get_num_threads()) work(bound[t], bound[t + 1]);
  }
#endif
}

}  // namespace

void spread(const Stencil& s, const Points& F, fluid::MacField& f, bool accumulate) {
  spread_impl(s, F, f, accumulate, ForceSupport{});
}

void spread(const Stencil& s, const Points& F, fluid::MacField& f, ForceSupport& nonzero) {
  spread(s, F, f, nonzero, 0, std::numeric_limits<int>::max());
}

void spread(const Stencil& s, const Points& F, fluid::MacField& f, ForceSupport& nonzero, int p0, int p1) {
  spread_impl(s, F, f, false, nonzero, p0, p1);  // (a field of the wrong size is made anew, zero)
  const std::vector<int>& load = s.plane_load();
  int k0 = 0, k1 = int(load.size());
  while (k0 < k1 && load[std::size_t(k0)] == 0) ++k0;
  while (k1 > k0 && load[std::size_t(k1 - 1)] == 0) --k1;
  nonzero = {k0, k1, s.rows()[0], s.rows()[1]};
}

void interpolate_owned(const Stencil& s, const fluid::MacField& u, Points& U, int k0, int k1) {
  interpolate(s, u, U, k0, k1);
}

void interpolate(const Stencil& s, const fluid::MacField& u, Points& U) {
  interpolate(s, u, U, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
}

namespace {
void interpolate(const Stencil& s, const fluid::MacField& u, Points& U, int own0, int own1) {  // eq. (57)
  const profile::Scope prof(profile::kSpread);
  const fluid::Grid& g = s.grid();
  if (u.u.size() != g.size(fluid::Comp::U) || u.v.size() != g.size(fluid::Comp::V) ||
      u.w.size() != g.size(fluid::Comp::W))
    throw Error("interpolate: velocity field does not match the stencil's grid");
  const int n = s.size();
  U.resize(n, 3);
  const std::size_t nx = g.nx, ny = g.ny;
#pragma omp parallel for num_threads(fluid::threads()) schedule(dynamic, 512) if (n >= kParallelMinPoints)
  for (int I = 0; I < n; ++I) {
    const int owner = s.entry(I, 0).k0;
    if (owner < own0 || owner >= own1) {
      U.row(I).setZero();
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      const Stencil::Entry& e = s.entry(I, c);
      const fluid::Field& uc = u[c];
      double sum = 0;
      for (int a = 0; a < e.nz; ++a) {
        const std::size_t k = std::size_t(e.k0 + a);
        double sz = 0;
        for (int b = 0; b < e.ny; ++b) {
          const std::size_t row = nx * (e.iy[b] + ny * k);
          double sy = 0;
          for (int d = 0; d < e.nx; ++d) sy += e.wx[d] * uc[row + e.ix[d]];
          sz += e.wy[b] * sy;
        }
        sum += e.wz[a] * sz;
      }
      U(I, c) = sum;  // the weights are phi's in grid units: D_h h^3 = phi phi phi
    }
  }
}
}  // namespace

}  // namespace capsflow::coupling
