#include "fluid/unsteady.hpp"

#include <limits>

#include "common/error.hpp"
#include "common/profile.hpp"
#include "fluid/stokes_slab.hpp"

namespace capsflow::fluid {

UnsteadyStokes::UnsteadyStokes(const Grid& g, const FlowParams& prm, double theta, const KrylovOptions& kopt,
                               bool measure, bool distributed)
    : g_(g), prm_(prm), theta_(theta), walls_(Walls::shear(prm.shear_rate, g)), fft_(g, 0.0, prm.mu, measure),
      kopt_(kopt), rhs_(g), tmp_(g), nprev_(g) {
  if (distributed) slab_ = std::make_unique<StokesSlab>(g, 0.0, prm.mu);  // (throws without MPI)
  reset();
}

UnsteadyStokes::~UnsteadyStokes() = default;

void UnsteadyStokes::reset() {
  couette(g_, prm_.shear_rate, u_);
  p_.assign(g_.cells(), 0.0);
  have_prev_ = false;
}

void UnsteadyStokes::set_viscosity(const Field* mu) {
  varmu_on_ = mu != nullptr;
  if (!mu) return;
  if (!varmu_) varmu_ = std::make_unique<StokesVarMu>(g_, 0.0, 1.0, kopt_);
  emu_.build(g_, *mu);
  varmu_->set_viscosity(*mu);
}

double UnsteadyStokes::cfl_dt(double cfl) const {
  if (prm_.rho == 0 || !prm_.advection) return std::numeric_limits<double>::infinity();
  return fluid::cfl_dt(g_, u_, cfl);
}

void UnsteadyStokes::step(const MacField& f, double dt) {
  const profile::Scope prof(profile::kFluid);
  const double rho = prm_.rho;
  const bool steady = rho == 0;
  const double alpha = steady ? 0.0 : rho / dt, th = steady ? 1.0 : theta_;
  rhs_ = f;
  if (!steady) {
    rhs_.axpy(alpha, u_);
    if (th < 1) viscous(g_, varmu_on_ ? &emu_ : nullptr, prm_.mu, u_, walls_, rhs_, ViscPart::Full, 1 - th, true);
    if (prm_.advection) {
      advection(g_, u_, tmp_);
      rhs_.axpy(have_prev_ ? -1.5 * rho : -rho, tmp_);  // AB2 (Euler on the first step)
      if (have_prev_) rhs_.axpy(0.5 * rho, nprev_);
      std::swap(tmp_, nprev_);
      have_prev_ = true;
    }
  }
  for (std::size_t n = 0; n < g_.plane(); ++n) rhs_.w[n] = rhs_.w[g_.cells() + n] = 0;
  if (slab_) {
    if (varmu_on_) throw Error("UnsteadyStokes: no variable viscosity in a distributed solve");
    slab_->set_coefficients(alpha, th * prm_.mu);
    slab_->solve(rhs_, u_, &p_, walls_);
    slab_->gather(u_, 0, g_.nz, &p_);
  } else if (!varmu_on_) {
    fft_.set_coefficients(alpha, th * prm_.mu);  // free: no stored factors
    fft_.solve(rhs_, u_, p_, walls_);
  } else {
    varmu_->set_coefficients(alpha, th);  // refactorises only when dt changed
    krep_ = varmu_->solve(rhs_, u_, p_, walls_);
  }
}

}  // namespace capsflow::fluid
