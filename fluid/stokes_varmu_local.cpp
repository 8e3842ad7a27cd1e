// StokesVarMu, method Local: GMRES on the local defect (see stokes_varmu.hpp, docs/developer/fluid.md).
#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>

#include "common/error.hpp"
#include "fluid/gmres_cycle.hpp"
#include "fluid/stokes_varmu.hpp"
#include "fluid/threads.hpp"
#include "fluid/viscous_stencil.hpp"

namespace capsflow::fluid {

// Marks the cells with mu != mu_ref (s = mu / mu_ref there for Scaling::Viscosity) and their
// neighbours (near_), after resetting what the previous viscosity set; the marked cells' bounding
// box is [lo, hi] (empty: lo > hi).
void StokesVarMu::mark_near(int lo[3], int hi[3]) {
  const Grid& g = g_;
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const bool scaled = opt_.scaling == KrylovOptions::Scaling::Viscosity;
  if (near_.size() != g.cells()) near_.assign(g.cells(), 0);
  for (std::size_t n : near_list_) near_[n] = 0;
  if (s_.size() != (scaled ? g.cells() : 0)) s_.assign(scaled ? g.cells() : 0, 1.0);
  for (std::size_t n : scaled_cells_) s_[n] = 1.0;
  scaled_cells_.clear();
  near_list_.clear();
  const std::size_t scan0 = std::size_t(std::max(0, mu_k0_)) * g.plane();
  const std::size_t scan1 = mu_k1_ < 0 ? g.cells() : std::size_t(mu_k1_) * g.plane();
  for (std::size_t n = scan0; n < scan1; ++n)
    if (mu_cells_[n] != mu_ref_) {
      scaled_cells_.push_back(n);
      if (scaled) s_[n] = mu_cells_[n] / mu_ref_;
    }
  lo[0] = nx, lo[1] = ny, lo[2] = nz, hi[0] = hi[1] = hi[2] = -1;
  for (std::size_t n : scaled_cells_) {  // dilate by one cell in every direction (periodic in x, y)
    const int i = int(n % nx), j = int((n / nx) % ny), k = int(n / (std::size_t(nx) * ny));
    for (int dk = -1; dk <= 1; ++dk) {
      const int kk = k + dk;
      if (kk < 0 || kk >= nz) continue;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int ii = (i + di + nx) % nx, jj = (j + dj + ny) % ny;
          const std::size_t m = g.idx(ii, jj, kk);
          if (near_[m]) continue;
          near_[m] = 1;
          near_list_.push_back(m);
          const int q[3] = {ii, jj, kk};
          for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], q[d]), hi[d] = std::max(hi[d], q[d]);
        }
    }
  }
  if (!scaled) scaled_cells_.clear();
}

// E: the faces next to a marked cell, searched over the marked cells' bounding box [lo, hi].
void StokesVarMu::collect_faces(const int lo[3], const int hi[3]) {
  const Grid& g = g_;
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  E_.clear();
  if (near_list_.empty()) return;
  const bool scaled = opt_.scaling == KrylovOptions::Scaling::Viscosity;
  auto sc = [&](std::size_t n) { return scaled ? s_[n] : 1.0; };
  const int nn[3] = {nx, ny, nz};
  int b0[3], b1[3];  // face index ranges (a face i sits between cells i - 1 and i)
  for (int d = 0; d < 3; ++d) {
    b0[d] = lo[d];
    b1[d] = hi[d] + 1;
    if (d < 2 && b1[d] - b0[d] + 1 > nn[d]) b0[d] = 0, b1[d] = nn[d] - 1;  // spans the period
    if (d == 2) b1[d] = std::min(b1[d], nz - 1);
  }
  for (int c = 0; c < 3; ++c)
    for (int k = b0[2]; k <= (c == 2 ? b1[2] : std::min(b1[2], nz - 1)); ++k) {
      if (c == 2 && (k < 1 || k > nz - 1)) continue;
      for (int jq = b0[1]; jq <= b1[1]; ++jq)
        for (int iq = b0[0]; iq <= b1[0]; ++iq) {
          const int i = iq % nx, j = jq % ny;
          const std::size_t n = g.idx(i, j, k);
          const std::size_t m = c == 0 ? g.idx(g.im(i), j, k) : c == 1 ? g.idx(i, g.jm(j), k) : g.idx(i, j, k - 1);
          if (near_[n] || near_[m]) E_.push_back({c, i, j, k, n, 0.5 * (sc(n) + sc(m))});
        }
    }
}

// The planes (ek0, ek1) and rows (ey0, ey1) of E; the rows only if the window solves' FFTs may be
// pruned to them: the defect reads the rows ey0-1..ey1 (not across the period), and pruning pays if
// they are few.
void StokesVarMu::face_bounds() {
  const int nx = g_.nx, ny = g_.ny;
  ek0_ = g_.nz;
  ek1_ = 0;
  ey0_ = ny;
  ey1_ = 0;
  for (const Face& e : E_) {
    ek0_ = std::min(ek0_, e.comp == 2 ? e.k - 1 : e.k);
    ek1_ = std::max(ek1_, e.k + 1);
    ey0_ = std::min(ey0_, e.j);
    ey1_ = std::max(ey1_, e.j + 1);
  }
  if (ey0_ < 1 || ey1_ + 1 > ny || 4 * (ey1_ - ey0_ + 2) > 3 * ny || nx % 2 != 0) ey0_ = ey1_ = 0;
}

// E: every momentum unknown whose stencil (viscous: cells i-1..i along its own axis, -1..+1
// across; G and s_f: the two adjacent cells) reaches a cell with mu != mu_ref. Off E, A and M
// coincide row by row, so the defect N = A - M has its rows on E.
void StokesVarMu::build_local() {
  ++mu_version_;
  int lo[3], hi[3];
  mark_near(lo, hi);
  collect_faces(lo, hi);
  if (src_.u.size() != g_.size(Comp::U)) {
    src_ = MacField(g_);
    du_ = MacField(g_);
  }
  face_bounds();
  choose_window();
}

void StokesVarMu::set_output_window(int k0, int k1) {
  out_k0_ = k0;
  out_k1_ = k1;
  if (opt_.method == KrylovOptions::Method::Local) choose_window();
}

// The window: the caller's planes and the defect's stencils (E and one plane on either side); kept
// while it holds them, else rebuilt to fit them (StokesWindow::set_window refactorises: O(nz) per
// mode, ~0.5 window solve; a spare plane on either side cost more in every solve than that).
void StokesVarMu::choose_window() {
  const int nz = g_.nz;
  if (slab_ || alpha_ != 0 || out_k1_ <= out_k0_) {
    windowed_ = false;
    return;
  }
  int k0 = out_k0_, k1 = out_k1_;
  if (!E_.empty()) {
    k0 = std::min(k0, ek0_ - 1);
    k1 = std::max(k1, ek1_ + 1);
  }
  k0 = std::max(0, k0);
  k1 = std::min(nz, k1);
  if (!(windowed_ && win_->k0() <= k0 && win_->k1() >= k1 && win_->viscosity() == beta_ * mu_ref_)) {
    windowed_ = k1 - k0 <= (3 * nz) / 5;  // a window of most of the box gains nothing
    if (!windowed_) return;
    if (!win_ || win_->viscosity() != beta_ * mu_ref_) win_ = std::make_unique<StokesWindow>(g_, beta_ * mu_ref_, measure_);
    win_->set_window(k0, k1);
  }
  // E's rows for the iterations' solves (E may have moved while the window holds; no planning)
  if (ey1_ > ey0_) win_->set_rows(ey0_, ey1_, ey0_ - 1, ey1_ + 1);
}

void StokesVarMu::uniform_solve(const MacField& src, MacField& u, Field& p, const Walls& walls, int sk0, int sk1, bool rows) {
  if (slab_) return slab_solve(src, u, p, walls);
  if (!windowed_) return pre_.solve(src, u, p, walls);
  win_->solve(src, u, p, sk0, sk1, rows);
  if (walls.u_bottom != 0 || walls.u_top != 0) {  // + the Couette flow of the walls (exact for f = 0)
    const std::size_t plane = g_.plane();
    for (int k = win_->k0(); k < win_->k1(); ++k) {
      const double uk = walls.u_bottom + (walls.u_top - walls.u_bottom) * (k + 0.5) / g_.nz;
      for (std::size_t n = std::size_t(k) * plane; n < std::size_t(k + 1) * plane; ++n) u.u[n] += uk;
    }
  }
}

void StokesVarMu::scale_pressure(Field& p) const {
  for (std::size_t n : scaled_cells_) p[n] *= s_[n];
}

// (u, p) = M^{-1} (v on E, 0): one uniform solve with homogeneous walls.
void StokesVarMu::apply_minv(const Eigen::VectorXd& v, MacField& u, Field& p, bool full) {
  for (std::size_t q = 0; q < E_.size(); ++q) src_[E_[q].comp][E_[q].n] = v[Eigen::Index(q)] / E_[q].sf;
  // the source lives on E: cells ek0..ek1-1, faces up to ek1, rows ey0..ey1-1; the defect reads ey0-1..ey1
  uniform_solve(src_, u, p, Walls{}, ek0_, ek1_, !full && ey1_ > ey0_);
  for (const Face& e : E_) src_[e.comp][e.n] = 0.0;
  scale_pressure(p);
}

// N(u, p) = A_mu u + G p - s_f (A_ref u + G (p / s)) on the faces of E.
void StokesVarMu::defect(const MacField& u, const Field& p, const Walls& walls, Eigen::VectorXd& out) const {
  const Grid& g = g_;
  const MuStencil mv{g, &mu_, 1.0}, mr{g, nullptr, mu_ref_};
  const ViscStencil Sv{g, mv, u, walls}, Sr{g, mr, u, walls};
  const bool scaled = !s_.empty();
  out.resize(Eigen::Index(E_.size()));
  const double h[3] = {g.hx, g.hy, g.hz};
#pragma omp parallel for num_threads(threads()) schedule(static)
  for (std::size_t q = 0; q < E_.size(); ++q) {
    const Face& e = E_[q];
    const ViscParts a = e.comp == 0 ? Sv.at_u(e.i, e.j, e.k) : e.comp == 1 ? Sv.at_v(e.i, e.j, e.k) : Sv.at_w(e.i, e.j, e.k);
    const ViscParts b = e.comp == 0 ? Sr.at_u(e.i, e.j, e.k) : e.comp == 1 ? Sr.at_v(e.i, e.j, e.k) : Sr.at_w(e.i, e.j, e.k);
    const std::size_t n1 = g.idx(e.i, e.j, e.k);
    const std::size_t n0 = e.comp == 0 ? g.idx(g.im(e.i), e.j, e.k) : e.comp == 1 ? g.idx(e.i, g.jm(e.j), e.k) : g.idx(e.i, e.j, e.k - 1);
    const double ue = u[e.comp][e.n];
    const double Amu = alpha_ * ue - beta_ * (a.g + a.t);
    const double Aref = alpha_ * ue - beta_ * (b.g + b.t);
    const double gp = (p[n1] - p[n0]) / h[e.comp];
    const double gps = scaled ? (p[n1] / s_[n1] - p[n0] / s_[n0]) / h[e.comp] : gp;
    out[Eigen::Index(q)] = (Amu + gp) - e.sf * (Aref + gps);
  }
}

// The planes a uniform solve reads and writes: the window's, or the whole box.
std::pair<int, int> StokesVarMu::solve_planes() const {
  return windowed_ ? std::pair<int, int>{win_->k0(), win_->k1()} : std::pair<int, int>{0, g_.nz};
}

bool StokesVarMu::covers_defect(int k0, int k1) const { return E_.empty() || (k0 <= ek0_ - 1 && k1 >= ek1_ + 1); }

// The warm start e0 = -N(X_prev): the defect of the previous solution under the current viscosity
// (e = -N(X) holds at the solution), so the first residual is the change between the solves; zero
// for a cold start or when the previous solution does not cover the planes N reads. Extrapolated
// (set_extrapolation): X_prev = (1 + r) X_1 - r X_0, and as N is affine (the walls) with weights
// summing to 1, N(X_prev) = (1 + r) N(X_1) - r N(X_0).
Eigen::VectorXd StokesVarMu::warm_defect(const Walls& walls, bool warm) const {
  Eigen::VectorXd e0 = Eigen::VectorXd::Zero(Eigen::Index(E_.size()));
  if (!(warm && have_prev_ && covers_defect(prev_k0_, prev_k1_))) return e0;
  defect(uprev_, pprev_, walls, e0);
  if (extrap_ != 0 && have_prev2_ && covers_defect(prev2_k0_, prev2_k1_)) {
    Eigen::VectorXd e1;
    defect(uprev2_, pprev2_, walls, e1);
    e0 = (1 + extrap_) * e0 - extrap_ * e1;
  }
  return -e0;
}

// Z = M^{-1}(B + e0): the source is f / s_f (s_f = 1 off E) plus the warm defect on E.
void StokesVarMu::first_solve(const MacField& f, const Eigen::VectorXd& e0, const Walls& walls, MacField& u, Field& p) {
  // (a window's solve reads and writes only its planes: copy and clear only those)
  const std::size_t pl = g_.plane();
  const auto [k0, k1] = solve_planes();
  const auto sb = std::ptrdiff_t(std::size_t(k0) * pl);
  auto se = [&](int c) { return std::ptrdiff_t(std::size_t(c == 2 ? k1 + 1 : k1) * pl); };
  for (int c = 0; c < 3; ++c) std::copy(f[c].begin() + sb, f[c].begin() + se(c), src_[c].begin() + sb);
  for (std::size_t q = 0; q < E_.size(); ++q) {
    const Face& e = E_[q];
    src_[e.comp][e.n] = (f[e.comp][e.n] + e0[Eigen::Index(q)]) / e.sf;
  }
  for (std::size_t k = 0; k < pl; ++k) src_.w[k] = src_.w[g_.cells() + k] = 0;
  if (u.u.size() != g_.size(Comp::U)) u = MacField(g_);
  if (p.size() != g_.cells()) p.assign(g_.cells(), 0.0);
  uniform_solve(src_, u, p, walls);
  for (int c = 0; c < 3; ++c) std::fill(src_[c].begin() + sb, src_[c].begin() + se(c), 0.0);
  scale_pressure(p);
}

// ||d||^2 of the driving of the variable-viscosity problem: the forces and the defect of the
// Couette flow of the walls (the same for cold and warm starts). The Couette flow's defect depends
// on the viscosity and the walls only: computed once per field.
double StokesVarMu::driving_norm2(const MacField& f, const Walls& walls) {
  double ref2 = 0;  // (f is zero off the source's planes)
  const std::size_t pl = g_.plane();
  for (int c = 0; c < 3; ++c) {
    const std::size_t b = src_k1_ > src_k0_ ? std::min(f[c].size(), std::size_t(src_k0_) * pl) : 0;
    const std::size_t e = src_k1_ > src_k0_ ? std::min(f[c].size(), std::size_t(src_k1_) * pl) : f[c].size();
    ref2 += Eigen::Map<const Eigen::VectorXd>(f[c].data() + b, Eigen::Index(e - b)).squaredNorm();
  }
  if (walls.u_bottom == 0 && walls.u_top == 0) return ref2;
  if (couette_version_ != mu_version_ || couette_walls_[0] != walls.u_bottom || couette_walls_[1] != walls.u_top) {
    const int c0 = std::max(0, ek0_ - 1), c1 = std::min(g_.nz, ek1_ + 1);  // the planes N reads
    for (int k = c0; k < c1; ++k) {  // discrete Couette flow at the u cell centres
      const double uk = walls.u_bottom + (walls.u_top - walls.u_bottom) * (k + 0.5) / g_.nz;
      const auto b = std::ptrdiff_t(std::size_t(k) * pl), e = b + std::ptrdiff_t(pl);
      std::fill(du_.u.begin() + b, du_.u.begin() + e, uk);
      std::fill(du_.v.begin() + b, du_.v.begin() + e, 0.0);
      std::fill(du_.w.begin() + b, du_.w.begin() + e + std::ptrdiff_t(pl), 0.0);
    }
    dpi_.resize(g_.cells());  // (zero where N reads it)
    if (c1 > c0)
      std::fill(dpi_.begin() + std::ptrdiff_t(std::size_t(c0) * pl), dpi_.begin() + std::ptrdiff_t(std::size_t(c1) * pl), 0.0);
    Eigen::VectorXd nc;
    defect(du_, dpi_, walls, nc);
    couette_ref2_ = nc.squaredNorm();
    couette_version_ = mu_version_;
    couette_walls_[0] = walls.u_bottom;
    couette_walls_[1] = walls.u_top;
  }
  return ref2 + couette_ref2_;
}

// One cycle of GMRES on E for K de = r, K v = v + N(M^{-1} v) (one uniform solve per step), from the
// residual res of norm rn; de += V y. Returns the residual norm, the true one (one more solve)
// if another cycle follows.
double StokesVarMu::local_cycle(GmresCycle& C, const Eigen::VectorXd& r, Eigen::VectorXd& res, double rn, double target,
                                Eigen::VectorXd& de, KrylovReport& rep) {
  const int m = int(C.cs.size());
  Eigen::VectorXd w;
  C.start(Vl_, res, rn);
  int j = 0;
  for (; j < m && rep.iterations < opt_.max_iter; ++j) {
    ++rep.iterations;
    ++rep.solves;
    apply_minv(Vl_.col(j), tu_, tp_);  // K v = v + N(M^{-1} v)
    defect(tu_, tp_, Walls{}, w);
    w += Vl_.col(j);
    const double hn = C.step(Vl_, w, j);
    if (std::abs(C.s(j + 1)) <= target || hn == 0) {  // converged, or the Krylov space is exhausted
      ++j;
      break;
    }
  }
  const Eigen::VectorXd y = C.solve(j);
  de.noalias() += Vl_.leftCols(j) * y;
  rn = std::abs(C.s(j));
  if (rn > target && rep.iterations < opt_.max_iter) {  // restart: the true residual, one solve
    apply_minv(de, tu_, tp_);
    defect(tu_, tp_, Walls{}, w);
    res = r - (de + w);
    rn = res.norm();
    ++rep.solves;
  }
  return rn;
}

// X = Z + M^{-1} de by one more solve (storing the fields M^{-1} v_j of the iterations instead
// costs more in copies than that solve: measured, docs/validation/fluid.md).
void StokesVarMu::add_correction(const Eigen::VectorXd& de, MacField& u, Field& p) {
  const std::size_t pl = g_.plane();
  const auto [k0, k1] = solve_planes();
  const std::size_t b = std::size_t(k0) * pl, e = std::size_t(k1) * pl;
  apply_minv(de, du_, dpi_, true);
  for (std::size_t n = b; n < e; ++n) {
    u.u[n] += du_.u[n];
    u.v[n] += du_.v[n];
    p[n] += dpi_[n];
  }
  for (std::size_t n = b; n < e + pl; ++n) u.w[n] += du_.w[n];
}

// The solution on the solve's planes, for the next warm start; the one before it is kept for the
// extrapolation unless this solve was cold (another kind of solve: no history).
void StokesVarMu::keep_solution(const MacField& u, const Field& p, bool warm) {
  const auto [k0, k1] = solve_planes();
  have_prev2_ = warm && have_prev_;
  if (have_prev2_) {
    std::swap(uprev_, uprev2_);
    std::swap(pprev_, pprev2_);
    prev2_k0_ = prev_k0_;
    prev2_k1_ = prev_k1_;
  }
  prev_k0_ = k0;
  prev_k1_ = k1;
  if (uprev_.u.size() != u.u.size()) uprev_ = MacField(g_);
  pprev_.resize(g_.cells());
  const std::size_t pl = g_.plane();
  const auto b = std::ptrdiff_t(std::size_t(k0) * pl), e = std::ptrdiff_t(std::size_t(k1) * pl);
  std::copy(u.u.begin() + b, u.u.begin() + e, uprev_.u.begin() + b);
  std::copy(u.v.begin() + b, u.v.begin() + e, uprev_.v.begin() + b);
  std::copy(u.w.begin() + b, u.w.begin() + e + std::ptrdiff_t(pl), uprev_.w.begin() + b);
  std::copy(p.begin() + b, p.begin() + e, pprev_.begin() + b);
  have_prev_ = true;
}

// GMRES on the local defect (stokes_varmu.hpp): Z = M^{-1}(B + e0), the residual of the full
// system R = B - A X = -(e0 + N(Z)) lives on E; GMRES on E for the correction de, X = Z + M^{-1} de.
KrylovReport StokesVarMu::solve_local(const MacField& f, MacField& u, Field& p, const Walls& walls, bool warm) {
  KrylovReport rep;
  const Eigen::VectorXd e0 = warm_defect(walls, warm);
  first_solve(f, e0, walls, u, p);
  rep.solves = 1;
  Eigen::VectorXd r;
  defect(u, p, walls, r);
  r = -(r + e0);
  const double ref = std::sqrt(driving_norm2(f, walls)), target = opt_.tol * ref;
  double rn = r.norm();
  rep.first_residual = ref > 0 ? rn / ref : 0.0;
  if (rn > target) {
    const int m = std::max(opt_.restart, 100);
    const Eigen::Index ne = Eigen::Index(E_.size());
    if (Vl_.rows() != ne || Vl_.cols() != m + 1) Vl_.resize(ne, m + 1);
    GmresCycle C(m);
    Eigen::VectorXd res = r, de = Eigen::VectorXd::Zero(ne);
    while (rep.iterations < opt_.max_iter && rn > target) rn = local_cycle(C, r, res, rn, target, de, rep);
    add_correction(de, u, p);
    ++rep.solves;
  }
  for (std::size_t k = 0; k < g_.plane(); ++k) u.w[k] = u.w[g_.cells() + k] = 0.0;
  rep.rel_residual = ref > 0 ? rn / ref : 0.0;
  rep.converged = rn <= target;
  keep_solution(u, p, warm);
  extrap_ = 0;
  src_k0_ = src_k1_ = 0;
  return last_ = rep;
}

void StokesVarMu::clear_warm_state() { have_prev_ = have_prev2_ = false; }

namespace {
void get_field(std::istream& is, Field& f, std::size_t expect) {
  long n = -1;
  is.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!is || n != static_cast<long>(expect)) throw Error("corrupt variable-viscosity warm state (field size)");
  f.resize(expect);
  is.read(reinterpret_cast<char*>(f.data()), static_cast<std::streamsize>(sizeof(double) * expect));
  if (!is) throw Error("truncated variable-viscosity warm state");
}
// A solution on its planes [k0, k1) only (the warm start reads no others): the rollback state is
// saved at every sound step, and the whole box would be the bulk of its cost.
void put_solution(std::ostream& os, const Grid& g, const MacField& u, const Field& p, int k0, int k1) {
  const int k[2] = {k0, k1};
  os.write(reinterpret_cast<const char*>(k), sizeof k);
  const std::size_t pl = g.plane(), b = std::size_t(k0) * pl, n = std::size_t(k1 - k0) * pl;
  for (int c = 0; c < 3; ++c)
    os.write(reinterpret_cast<const char*>(u[c].data() + b), std::streamsize(sizeof(double) * (n + (c == 2 ? pl : 0))));
  os.write(reinterpret_cast<const char*>(p.data() + b), std::streamsize(sizeof(double) * n));
}
void get_solution(std::istream& is, const Grid& g, MacField& u, Field& p, int& k0, int& k1) {
  int k[2] = {0, 0};
  is.read(reinterpret_cast<char*>(k), sizeof k);
  if (!is || k[0] < 0 || k[1] > g.nz || k[1] < k[0]) throw Error("corrupt variable-viscosity warm state (window)");
  k0 = k[0];
  k1 = k[1];
  u = MacField(g);
  p.assign(g.cells(), 0.0);
  const std::size_t pl = g.plane(), b = std::size_t(k0) * pl, n = std::size_t(k1 - k0) * pl;
  for (int c = 0; c < 3; ++c)
    is.read(reinterpret_cast<char*>(u[c].data() + b), std::streamsize(sizeof(double) * (n + (c == 2 ? pl : 0))));
  is.read(reinterpret_cast<char*>(p.data() + b), std::streamsize(sizeof(double) * n));
  if (!is) throw Error("truncated variable-viscosity warm state");
}
// the former format (one solution, the whole box)
void get_box_solution(std::istream& is, const Grid& g, MacField& u, Field& p, int& k0, int& k1) {
  u = MacField(g);
  for (int c = 0; c < 3; ++c) get_field(is, u[c], g.size(Comp(c)));
  get_field(is, p, g.cells());
  int k[2] = {0, 0};
  is.read(reinterpret_cast<char*>(k), sizeof k);
  if (!is || k[0] < 0 || k[1] > g.nz || k[1] < k[0]) throw Error("corrupt variable-viscosity warm state (window)");
  k0 = k[0];
  k1 = k[1];
}
}  // namespace

// 0: none; 2: the last solution, 3: and the one before it (the extrapolation's), each on its
// planes; 1 (read only): the last solution on the whole box, the former format.
void StokesVarMu::save_warm_state(std::ostream& os) const {
  const char have = have_prev2_ ? 3 : have_prev_ ? 2 : 0;
  os.write(&have, 1);
  if (!have_prev_) return;
  put_solution(os, g_, uprev_, pprev_, prev_k0_, prev_k1_);
  if (have_prev2_) put_solution(os, g_, uprev2_, pprev2_, prev2_k0_, prev2_k1_);
}

void StokesVarMu::load_warm_state(std::istream& is) {
  char have = 0;
  is.read(&have, 1);
  if (!is || have < 0 || have > 3) throw Error("corrupt variable-viscosity warm state");
  have_prev_ = have_prev2_ = false;
  if (have == 0) return;
  if (have == 1) get_box_solution(is, g_, uprev_, pprev_, prev_k0_, prev_k1_);
  else get_solution(is, g_, uprev_, pprev_, prev_k0_, prev_k1_);
  if (have == 3) get_solution(is, g_, uprev2_, pprev2_, prev2_k0_, prev2_k1_);
  have_prev_ = true;
  have_prev2_ = have == 3;
}

}  // namespace capsflow::fluid
