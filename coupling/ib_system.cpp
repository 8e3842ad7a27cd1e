#include "coupling/ib_system.hpp"

#include "common/error.hpp"
#include "coupling/indicator.hpp"

namespace capsflow::coupling {

IBSystem::IBSystem(Structure& body, FlowSolver& flow)
    : body_(body), flow_(flow), f_(flow.grid()), u_(flow.grid()) {}

void IBSystem::set_viscosity_ratio(double lambda) {
  lambda_ = lambda;
  if (lambda == 1.0) {
    flow_.set_viscosity(nullptr);
    return;
  }
  if (!poisson_) poisson_ = std::make_unique<fluid::PoissonFFT>(flow_.grid(), fluid::PoissonFFT::Method::DCT, false);
  mu_.assign(flow_.grid().cells(), 1.0);
  if (!flow_.set_viscosity(&mu_)) throw Error("this flow solver does not support a viscosity contrast (lambda != 1)");
}

void IBSystem::update_viscosity(const Points& X) {
  if (lambda_ == 1.0) return;
  Points Xs;
  body_.surface_positions(X, Xs);
  indicator_function(flow_.grid(), *poisson_, body_.surface(), Xs, psi_);
  psi_volume_ = indicator_volume(flow_.grid(), psi_);
  for (std::size_t i = 0; i < psi_.size(); ++i) mu_[i] = 1.0 + (lambda_ - 1.0) * psi_[i];  // eq. (3)
  flow_.set_viscosity(&mu_);
}

void IBSystem::marker_velocity(const Points& X, double dt, Points& U) {
  update_viscosity(X);
  stencil_.build(flow_.grid(), X);
  body_.force(X, F_);
  if (!F_.allFinite()) throw Error("elastic forces are not finite (inverted element?): the run went unstable");
  spread(stencil_, F_, f_);
  flow_.solve(f_, dt, u_, true);
  interpolate(stencil_, u_, U);
}

void IBSystem::mobility_apply(const Points& X, const Points& F, Points& U) {
  update_viscosity(X);
  stencil_.build(flow_.grid(), X);
  spread(stencil_, F, f_);
  flow_.solve(f_, 0.0, u_, false);
  interpolate(stencil_, u_, U);
}

double IBSystem::self_mobility(const Points& X, int samples) {
  const int n = static_cast<int>(X.rows());
  double m = 0;
  int count = 0;
  Points F = Points::Zero(n, 3), U;
  for (int s = 0; s < samples; ++s) {
    const int I = static_cast<int>((static_cast<long>(s) * 7919 + 13) % n);
    for (int c = 0; c < 3; ++c) {
      F.setZero();
      F(I, c) = 1.0;
      mobility_apply(X, F, U);
      m += U(I, c);
      ++count;
    }
  }
  return m / count;
}

}  // namespace capsflow::coupling
