#include "coupling/ib/ib_model.hpp"

#include <sstream>
#include <streambuf>
#include <string>

#include <algorithm>
#include <cmath>

#include "common/comm.hpp"
#include "common/error.hpp"
#include "common/profile.hpp"
#include "coupling/ib/ib_kernel.hpp"
#include "coupling/ib/indicator.hpp"

namespace capsflow::coupling {

IBModel::IBModel(Structure& body, FlowSolver& flow)
    : body_(body), flow_(flow), f_(flow.grid()), u_(flow.grid()) {}

void IBModel::set_viscosity_ratio(double lambda) {
  lambda_ = lambda;
  if (lambda == 1.0) {
    flow_.set_viscosity(nullptr);
    return;
  }
  if (!poisson_) poisson_ = std::make_unique<fluid::PoissonFFT>(flow_.grid(), fluid::PoissonFFT::Method::DCT, false);
  mu_.assign(flow_.grid().cells(), 1.0);
  if (!flow_.set_viscosity(&mu_)) throw Error("this flow solver does not support a viscosity contrast (lambda != 1)");
}

// With the cut-off the indicator is solved on the capsule's planes and 6 cells either side (the
// Poisson indicator's noise there is below the cut-off: fluid::indicator_window reproduces the
// whole box's Psi, tested), and mu is updated there and on the previous planes only.
void IBModel::update_viscosity(const Points& X) {
  if (lambda_ == 1.0) return;
  Points Xs;
  body_.surface_positions(X, Xs);
  const fluid::Grid& g = flow_.grid();
  const double reach = kernel_reach(kernel_);
  const int k0 = std::max(0, int(std::floor((Xs.col(2).minCoeff() - g.z0()) / g.hz - reach)) - 6);
  const int k1 = std::min(g.nz, int(std::ceil((Xs.col(2).maxCoeff() - g.z0()) / g.hz + reach)) + 6);
  const std::size_t pl = g.plane();
  if (cutoff_ > 0 && k1 - k0 <= (3 * g.nz) / 5) {
    if (!pwin_) pwin_ = std::make_unique<fluid::PoissonWindow>(g);
    indicator_gradient(g, body_.surface(), Xs, G_, 4, kernel_, gstencil_, g_nonzero_);
    if (pwin_->k0() > k0 || pwin_->k1() < k1) pwin_->set_window(std::max(0, k0 - 2), std::min(g.nz, k1 + 2));
    if (psi_.size() != g.cells()) psi_.assign(g.cells(), 0.0);
    const int a = std::min(psi_k0_, pwin_->k0()), b = std::max(psi_k1_, pwin_->k1());
    for (int k = a; k < b; ++k)  // clear the previous planes outside the new window
      if (k < pwin_->k0() || k >= pwin_->k1()) std::fill(psi_.begin() + std::ptrdiff_t(k * pl), psi_.begin() + std::ptrdiff_t((k + 1) * pl), 0.0);
    fluid::indicator_window(g, *pwin_, G_, psi_, cutoff_);
    double vol = 0;
    for (std::size_t n = std::size_t(a) * pl; n < std::size_t(b) * pl; ++n) {
      mu_[n] = 1.0 + (lambda_ - 1.0) * psi_[n];  // eq. (3)
      vol += psi_[n];
    }
    psi_volume_ = vol * g.hx * g.hy * g.hz;
    psi_k0_ = pwin_->k0();
    psi_k1_ = pwin_->k1();
    flow_.set_viscosity_planes(psi_k0_, psi_k1_);
    flow_.set_viscosity(&mu_);
    return;
  }
  indicator_function(g, *poisson_, body_.surface(), Xs, psi_, &G_, 4, cutoff_, kernel_);
  g_nonzero_ = ForceSupport{};  // (G_ written whole: anywhere)
  psi_volume_ = indicator_volume(g, psi_);
  for (std::size_t i = 0; i < psi_.size(); ++i) mu_[i] = 1.0 + (lambda_ - 1.0) * psi_[i];  // eq. (3)
  psi_k0_ = 0;
  psi_k1_ = g.nz;
  flow_.set_viscosity(&mu_);
}

void IBModel::set_region(const Points& X) {
  const double reach = kernel_reach(kernel_) * flow_.grid().hz;
  const double ry = kernel_reach(kernel_) * flow_.grid().hy;
  flow_.set_region(X.col(2).minCoeff() - reach, X.col(2).maxCoeff() + reach, X.col(1).minCoeff() - ry,
                   X.col(1).maxCoeff() + ry);
}

// Eq. (49) onto the grid: the whole box, or an MPI rank's own planes (all its solve reads).
void IBModel::spread_forces(const Points& F) {
  if (const int* own = flow_.rank_planes()) spread(stencil_, F, f_, f_nonzero_, own[0], own[1]);
  else spread(stencil_, F, f_, f_nonzero_);
}

// Eq. (57) at the markers; in an MPI run each rank its own markers, summed over the ranks (each
// row is one rank's value plus zeros: exactly the serial value on every rank).
void IBModel::interpolate_velocity(Points& U) {
  const int* own = flow_.rank_planes();
  if (!own) {
    interpolate(stencil_, u_, U);
    return;
  }
  interpolate_owned(stencil_, u_, U, own[0], own[1]);
  const profile::Scope prof(profile::kSpread);
  comm::sum_in_place(U.data(), long(U.size()));
}

void IBModel::velocity(const Points& X, double dt, Points& U) {
  set_region(X);
  update_viscosity(X);
  stencil_.build(flow_.grid(), X, "marker", kernel_);
  body_.force(X, F_);
  if (!F_.allFinite()) throw Error("elastic forces are not finite (inverted element?): the run went unstable");
  spread_forces(F_);
  flow_.set_force_planes(f_nonzero_.k0, f_nonzero_.k1);
  if (lambda_ != 1.0) flow_.set_warm_extrapolation(warm_extrapolation(X));
  flow_.solve(f_, dt, u_);
  interpolate_velocity(U);
}

// The warm start's extrapolation in time, from the markers: r fits X - X_1 = r (X_1 - X_0) by
// least squares (along a trajectory r is the ratio of the time steps: 1 from a midpoint stage to
// the step's end, dt_new / dt from there to the next stage; -1 back to X_0 after a rejected step).
// 0 (the last solution) without two states, or for a ratio outside [-1.5, 2] (a restart).
double IBModel::warm_extrapolation(const Points& X) {
  double r = 0;
  if (nh_ == 2 && X.rows() == Xh_[1].rows()) {
    const double d2 = (Xh_[1] - Xh_[0]).squaredNorm();
    const double c = ((X - Xh_[1]).array() * (Xh_[1] - Xh_[0]).array()).sum();
    r = d2 > 0 ? c / d2 : 0.0;
    if (!(r >= -1.5 && r <= 2.0)) r = 0;
  }
  std::swap(Xh_[0], Xh_[1]);
  Xh_[1] = X;
  nh_ = std::min(nh_ + 1, 2);
  return r;
}

bool IBModel::flow_field(const Points& X, fluid::MacField& u, fluid::Field& p) {
  update_viscosity(X);
  stencil_.build(flow_.grid(), X, "marker", kernel_);
  body_.force(X, F_);
  spread_forces(F_);
  return flow_.field(f_, u, p);
}

void IBModel::mobility(const Points& X, const Points& F, Points& U) {
  set_region(X);
  update_viscosity(X);
  stencil_.build(flow_.grid(), X, "marker", kernel_);
  spread_forces(F);
  flow_.set_force_planes(f_nonzero_.k0, f_nonzero_.k1);
  nh_ = 0;  // (the flow's next full solve starts cold: another kind of solve)
  flow_.solve_disturbance(f_, u_);
  interpolate_velocity(U);
}

double IBModel::self_mobility(const Points& X, int samples) {
  const int n = static_cast<int>(X.rows());
  double m = 0;
  int count = 0;
  Points F = Points::Zero(n, 3), U;
  for (int s = 0; s < samples; ++s) {
    const int I = static_cast<int>((static_cast<long>(s) * 7919 + 13) % n);
    for (int c = 0; c < 3; ++c) {
      F.setZero();
      F(I, c) = 1.0;
      mobility(X, F, U);
      m += U(I, c);
      ++count;
    }
  }
  return m / count;
}

namespace {
// An output stream's buffer appending to a string that keeps its capacity between uses (the
// rollback point is saved at every sound step).
class StringSink : public std::streambuf {
public:
  explicit StringSink(std::string& s) : s_(s) { s_.clear(); }

protected:
  std::streamsize xsputn(const char* p, std::streamsize n) override {
    s_.append(p, std::size_t(n));
    return n;
  }
  int_type overflow(int_type c) override {
    if (!traits_type::eq_int_type(c, traits_type::eof())) s_.push_back(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }

private:
  std::string& s_;
};
}  // namespace

std::string IBModel::save_state() const {
  std::string s;
  s.reserve(state_bytes_);  // (the last state's size: no regrowth)
  StringSink sink(s);
  std::ostream o(&sink);
  flow_.save_state(o);
  if (lambda_ == 1.0) return s;
  o.write(reinterpret_cast<const char*>(&nh_), sizeof nh_);  // the extrapolation's markers
  for (int h = 2 - nh_; h < 2; ++h) {
    const long n = long(Xh_[h].rows());
    o.write(reinterpret_cast<const char*>(&n), sizeof n);
    o.write(reinterpret_cast<const char*>(Xh_[h].data()), std::streamsize(sizeof(double) * Xh_[h].size()));
  }
  state_bytes_ = s.size();
  return s;
}

void IBModel::save_rollback_state(std::string& out) const {
  StringSink sink(out);
  std::ostream o(&sink);
  flow_.save_rollback_state(o);
  if (lambda_ == 1.0) return;
  const int nh = 0;  // (the warm start is dropped, and with it the markers of its extrapolation)
  o.write(reinterpret_cast<const char*>(&nh), sizeof nh);
}

void IBModel::load_state(const std::string& bytes) {
  std::istringstream in(bytes);
  flow_.load_state(in);
  nh_ = 0;
  if (lambda_ == 1.0 || in.peek() == std::char_traits<char>::eof()) return;  // (none saved)
  int nh = -1;
  in.read(reinterpret_cast<char*>(&nh), sizeof nh);
  if (!in || nh < 0 || nh > 2) throw Error("corrupt checkpoint (marker history)");
  for (int h = 2 - nh; h < 2; ++h) {
    long n = -1;
    in.read(reinterpret_cast<char*>(&n), sizeof n);
    if (!in || n < 0 || n > (1L << 30)) throw Error("corrupt checkpoint (marker history)");
    Xh_[h].resize(n, 3);
    in.read(reinterpret_cast<char*>(Xh_[h].data()), std::streamsize(sizeof(double) * Xh_[h].size()));
    if (!in) throw Error("truncated checkpoint (marker history)");
  }
  nh_ = nh;
}

}  // namespace capsflow::coupling
