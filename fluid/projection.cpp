#include "fluid/projection.hpp"

#include "common/error.hpp"
#include "fluid/adi.hpp"

namespace capsflow::fluid {

void couette(const Grid& g, double shear_rate, MacField& u) {
  u = MacField(g);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) u.u[g.idx(i, j, k)] = shear_rate * g.pos(Comp::U, i, j, k)[2];
}

ProjectionADI::ProjectionADI(const Grid& g, const FlowParams& prm, PoissonFFT::Method m, bool measure)
    : g_(g), prm_(prm), walls_(Walls::shear(prm.shear_rate, g)), poisson_(g, m, measure), d_(g), tmp_(g),
      nprev_(g) {
  if (!(prm.rho > 0)) throw Error("fluid::ProjectionADI: the projection scheme needs rho > 0");
  if (g.nx < 3 || g.ny < 3) throw Error("fluid::ProjectionADI: need nx, ny >= 3 (cyclic ADI lines)");
  reset();
}

void ProjectionADI::set_viscosity(const Field* mu) {
  mu_ = nullptr;
  if (!mu) return;
  emu_.build(g_, *mu);
  mu_ = &emu_;
}

void ProjectionADI::reset() {
  couette(g_, prm_.shear_rate, u_);
  p_.assign(g_.cells(), 0.0);
  have_prev_ = false;
}

double ProjectionADI::step(const MacField& f, double dt) {
  const double rho = prm_.rho, s = dt / rho;
  // R = -rho (u.grad u)^{n+1/2} - G p^{n-1/2} + div(mu [grad u^n + grad u^nT]) + f      eq. (52)
  viscous(g_, mu_, prm_.mu, u_, walls_, d_, ViscPart::Full);
  gradient(g_, p_, tmp_);
  d_.axpy(-1.0, tmp_);
  d_.axpy(1.0, f);
  if (prm_.advection) {
    advection(g_, u_, tmp_);
    d_.axpy(have_prev_ ? -1.5 * rho : -rho, tmp_);  // eq. (53); Euler on the first step
    if (have_prev_) d_.axpy(0.5 * rho, nprev_);
    std::swap(tmp_, nprev_);
    have_prev_ = true;
  }
  for (std::size_t n = 0; n < g_.plane(); ++n) d_.w[n] = d_.w[g_.cells() + n] = 0;
  last_incr_ = d_.max_abs();
  // (rho/dt - A)(u* - u^n) = R by ADI in delta form
  for (int c = 0; c < 3; ++c)
    for (double& x : d_[c]) x *= s;
  adi_solve(g_, mu_, prm_.mu, s, d_, adi_work_);
  u_.axpy(1.0, d_);
  // projection                                                                          eqs. (54)–(56)
  divergence(g_, u_, div_);
  for (double& x : div_) x *= rho / dt;
  poisson_.solve(div_, phi_);
  gradient(g_, phi_, tmp_);
  u_.axpy(-s, tmp_);
  for (std::size_t n = 0; n < p_.size(); ++n) p_[n] += phi_[n];
  divergence(g_, u_, div_);
  return max_abs(div_);
}

}  // namespace capsflow::fluid
