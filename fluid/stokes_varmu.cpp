#include "fluid/stokes_varmu.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "fluid/gmres_cycle.hpp"
#include "fluid/stokes_slab.hpp"

namespace capsflow::fluid {

namespace {
std::size_t nvel(const Grid& g) { return 2 * g.cells() + g.size(Comp::W); }
}  // namespace

StokesVarMu::StokesVarMu(const Grid& g, double alpha, double beta, const KrylovOptions& opt, bool measure)
    : g_(g), alpha_(alpha), beta_(beta), opt_(opt), pre_(g, alpha, beta, measure), measure_(measure),
      tu_(g), tr_(g), tg_(g), tp_(g.cells()), tq_(g.cells()) {
  mu_.build(g, Field(g.cells(), 1.0));
}

void StokesVarMu::set_coefficients(double alpha, double beta) {
  alpha_ = alpha;
  beta_ = beta;
  pre_.set_coefficients(alpha_, beta_ * mu_ref_);
  if (opt_.method == KrylovOptions::Method::Local) choose_window();
}

void StokesVarMu::set_viscosity(const Field& mu) {
  if (mu.size() != g_.cells()) throw Error("fluid::StokesVarMu: viscosity field has the wrong size");
  mu_.build(g_, mu);
  const auto [lo, hi] = std::minmax_element(mu.begin(), mu.end());
  if (!(*lo > 0) || !std::isfinite(*hi)) throw Error("fluid::StokesVarMu: viscosity must be positive and finite");
  const bool local = opt_.method == KrylovOptions::Method::Local;
  mu_ref_ = opt_.mu_ref > 0 ? opt_.mu_ref : (local ? mu[0] : std::sqrt(*lo * *hi));
  pre_.set_coefficients(alpha_, beta_ * mu_ref_);
  if (local) {
    mu_cells_ = mu;
    mu_k0_ = 0;
    mu_k1_ = g_.nz;
    build_local();
  }
}

void StokesVarMu::set_viscosity(const Field& mu, int k0, int k1) {
  if (opt_.method != KrylovOptions::Method::Local || mu_cells_.size() != g_.cells() || mu_k1_ < 0 || mu[0] != mu_ref_)
    return set_viscosity(mu);  // the first time, or a change of exterior viscosity: the whole box
  const int a = std::min(k0, mu_k0_), b = std::max(k1, mu_k1_);  // the planes of the old and the new field
  const std::size_t pl = g_.plane();
  for (std::size_t n = std::size_t(a) * pl; n < std::size_t(b) * pl; ++n)
    if (!(mu[n] > 0) || !std::isfinite(mu[n])) throw Error("fluid::StokesVarMu: viscosity must be positive and finite");
  mu_.build_planes(g_, mu, a, b);
  std::copy(mu.begin() + std::ptrdiff_t(std::size_t(a) * pl), mu.begin() + std::ptrdiff_t(std::size_t(b) * pl),
            mu_cells_.begin() + std::ptrdiff_t(std::size_t(a) * pl));
  mu_k0_ = k0;
  mu_k1_ = k1;
  build_local();
}

void StokesVarMu::pack(const MacField& u, const Field& p, double* x) const {
  const std::size_t nc = g_.cells();
  std::copy(u.u.begin(), u.u.end(), x);
  std::copy(u.v.begin(), u.v.end(), x + nc);
  std::copy(u.w.begin(), u.w.end(), x + 2 * nc);
  std::copy(p.begin(), p.end(), x + nvel(g_));
}

void StokesVarMu::unpack(const double* x, MacField& u, Field& p) const {
  const std::size_t nc = g_.cells();
  std::copy(x, x + nc, u.u.begin());
  std::copy(x + nc, x + 2 * nc, u.v.begin());
  std::copy(x + 2 * nc, x + nvel(g_), u.w.begin());
  p.resize(nc);
  std::copy(x + nvel(g_), x + nvel(g_) + nc, p.begin());
}

void StokesVarMu::apply(const double* x, double* y) {
  unpack(x, tu_, tp_);
  viscous(g_, &mu_, 1.0, tu_, Walls{}, tr_, ViscPart::Full, -beta_);
  tr_.axpy(alpha_, tu_);
  gradient(g_, tp_, tg_);
  tr_.axpy(1.0, tg_);
  divergence(g_, tu_, tq_);
  pack(tr_, tq_, y);
}

void StokesVarMu::precond(const double* r, double* z) {
  unpack(r, tr_, tq_);
  pre_.solve(tr_, tu_, tp_, Walls{}, &tq_);
  pack(tu_, tp_, z);
}

StokesVarMu::~StokesVarMu() = default;

void StokesVarMu::distribute() {
  if (opt_.method != KrylovOptions::Method::Local) throw Error("StokesVarMu: a distributed solve takes the Local method only");
  slab_ = std::make_unique<StokesSlab>(g_, alpha_, beta_ * mu_ref_);  // (throws without MPI)
  windowed_ = false;
}

void StokesVarMu::slab_solve(const MacField& src, MacField& u, Field& p, const Walls& walls) {
  slab_->set_coefficients(alpha_, beta_ * mu_ref_);
  slab_->solve(src, u, &p, walls);
  slab_->gather(u, 0, g_.nz, &p);
}

KrylovReport StokesVarMu::solve(const MacField& f, MacField& u, Field& p, const Walls& walls, bool guess) {
  if (opt_.method == KrylovOptions::Method::Local) return solve_local(f, u, p, walls, guess);
  return solve_gmres(f, u, p, walls, guess);
}

// r0_ = b - A x0 for x0 = (u, p), with the inhomogeneous walls: (f - alpha u + beta S_mu u - G p, -D u).
void StokesVarMu::gmres_residual(const MacField& f, const MacField& u, const Field& p, const Walls& walls) {
  MacField& r = tr_;
  MacField& gp = tg_;
  viscous(g_, &mu_, 1.0, u, walls, r, ViscPart::Full, beta_);
  r.axpy(-alpha_, u);
  gradient(g_, p, gp);
  r.axpy(-1.0, gp);
  r.axpy(1.0, f);
  for (std::size_t k = 0; k < g_.plane(); ++k) r.w[k] = r.w[g_.cells() + k] = 0;
  Field& rq = tq_;
  divergence(g_, u, rq);
  for (double& q : rq) q = -q;
  pack(r, rq, r0_.data());
}

// One GMRES cycle from the residual res_ of norm rn: up to `restart` steps on the right-
// preconditioned operator A M^{-1}, then x_ += M^{-1} V y and the true residual res_ = r0_ - A x_.
// Returns its norm.
double StokesVarMu::gmres_cycle(GmresCycle& C, double rn, double target, KrylovReport& rep) {
  Eigen::MatrixXd& V = V_;
  C.start(V, res_, rn);
  int j = 0;
  for (; j < opt_.restart && rep.iterations < opt_.max_iter; ++j) {
    ++rep.iterations;
    precond(V.col(j).data(), z_.data());
    apply(z_.data(), w_.data());
    C.step(V, w_, j);
    if (std::abs(C.s(j + 1)) <= target) {
      ++j;
      break;
    }
  }
  const Eigen::VectorXd y = C.solve(j);
  w_ = V.leftCols(j) * y;
  precond(w_.data(), z_.data());
  x_ += z_;
  apply(x_.data(), w_.data());
  res_ = r0_ - w_;
  return res_.norm();
}

// Restarted right-preconditioned GMRES (Saad, Alg. 9.5); the preconditioner is a fixed linear map.
KrylovReport StokesVarMu::solve_gmres(const MacField& f, MacField& u, Field& p, const Walls& walls, bool guess) {
  const Eigen::Index n = Eigen::Index(nvel(g_) + g_.cells());
  for (Eigen::VectorXd* v : {&r0_, &x_, &w_, &z_, &b_, &res_})
    if (v->size() != n) v->resize(n);  // kept between solves
  // x0: the given (u, p), or the uniform-viscosity solution carrying the walls
  if (!guess || u.u.size() != g_.size(Comp::U) || p.size() != g_.cells()) pre_.solve(f, u, p, walls);
  gmres_residual(f, u, p, walls);
  x_.setZero();
  const double beta0 = r0_.norm();
  tp_.assign(g_.cells(), 0.0);
  pack(f, tp_, b_.data());
  // relative to ||r0|| from the uniform-viscosity guess, to ||b|| from a given guess; round-off floor
  const double target = std::max(opt_.tol * (guess ? b_.norm() : beta0), 1e-15 * b_.norm());
  KrylovReport rep;
  if (beta0 <= target) {
    rep.converged = true;
    return last_ = rep;
  }
  const int m = opt_.restart;
  if (V_.rows() != n || V_.cols() != m + 1) V_.resize(n, m + 1);  // kept: no page faults per solve
  GmresCycle C(m);
  res_ = r0_;
  double rn = beta0;
  int cycles = 0;
  while (rep.iterations < opt_.max_iter && rn > target) {
    ++cycles;
    rn = gmres_cycle(C, rn, target, rep);
  }
  rep.rel_residual = rn / beta0;
  rep.converged = rn <= target;
  rep.solves = rep.iterations + cycles + (guess ? 0 : 1);
  // u += delta u, p += delta p
  unpack(x_.data(), tu_, tp_);
  u.axpy(1.0, tu_);
  for (std::size_t k = 0; k < p.size(); ++k) p[k] += tp_[k];
  return last_ = rep;
}

}  // namespace capsflow::fluid
