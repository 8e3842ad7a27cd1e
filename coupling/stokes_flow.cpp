#include "coupling/stokes_flow.hpp"

#include "common/error.hpp"

namespace capsflow::coupling {

SteadyStokesFlow::SteadyStokesFlow(const fluid::Grid& g, double viscosity, double shear_rate, bool measure)
    : g_(g), mu_(viscosity), shear_(shear_rate), fft_(g, 0.0, viscosity, measure), p_(g.cells()) {
  if (!(viscosity > 0)) throw Error("viscosity must be positive");
}

bool SteadyStokesFlow::set_viscosity(const fluid::Field* mu) {
  varmu_on_ = mu != nullptr;
  if (!mu) return true;
  if (!varmu_) varmu_ = std::make_unique<fluid::StokesVarMu>(g_, 0.0, 1.0, fluid::KrylovOptions{}, false);
  varmu_->set_viscosity(*mu);
  return true;
}

void SteadyStokesFlow::solve(const fluid::MacField& f, double, fluid::MacField& u, bool background) {
  ++solves_;
  const fluid::Walls walls = background ? fluid::Walls::shear(shear_, g_) : fluid::Walls{};
  if (u.u.size() != g_.size(fluid::Comp::U)) u = fluid::MacField(g_);
  if (varmu_on_) {
    const fluid::KrylovReport r = varmu_->solve(f, u, p_, walls, false);
    last_krylov_ = r.iterations;
    if (!r.converged) throw Error("variable-viscosity Stokes solve did not converge (" + std::to_string(r.iterations) +
                                  " iterations, residual " + std::to_string(r.rel_residual) + ")");
  } else {
    fft_.solve(f, u, p_, walls);
  }
}

}  // namespace capsflow::coupling
