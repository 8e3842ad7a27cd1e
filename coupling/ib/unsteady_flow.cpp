#include "coupling/ib/unsteady_flow.hpp"

#include <istream>
#include <ostream>

#include "common/error.hpp"
#include "coupling/ib/slab_stokes_flow.hpp"

namespace capsflow::coupling {

namespace {
fluid::FlowParams params(double Re, double shear_rate) {
  if (!(Re > 0)) throw Error("time-stepping flow solvers need Re > 0 (the steady Stokes solver covers Re = 0)");
  fluid::FlowParams p;
  p.rho = Re;  // a = 1, shear rate 1, mu_e = 1: rho = Re (73)
  p.mu = 1.0;
  p.shear_rate = shear_rate;
  p.advection = true;
  return p;
}
void put_field(std::ostream& os, const fluid::Field& f) {
  os.write(reinterpret_cast<const char*>(f.data()), static_cast<std::streamsize>(sizeof(double) * f.size()));
}
void get_field(std::istream& is, fluid::Field& f) {
  is.read(reinterpret_cast<char*>(f.data()), static_cast<std::streamsize>(sizeof(double) * f.size()));
}
}  // namespace

template <class Stepper>
SteppedFlow<Stepper>::SteppedFlow(const fluid::Grid& g, std::unique_ptr<Stepper> stepper, const BackgroundFlow& background)
    : g_(g), flow_(std::move(stepper)), bg_(background), committed_(flow_->state()) {
  if (!bg_.driven()) return;
  for (int k = 0; k < g_.nz; ++k)  // the stepper starts from its walls' flow: the driven profile instead
    for (std::size_t n = std::size_t(k) * g_.plane(); n < std::size_t(k + 1) * g_.plane(); ++n)
      committed_.u.u[n] = bg_.u_at_plane(k, g_);
  flow_->restore(committed_);
}

template <class Stepper>
void SteppedFlow<Stepper>::solve(const fluid::MacField& f, double dt, fluid::MacField& u) {
  ++solves_;
  flow_->restore(committed_);
  if (bg_.driven()) {
    fb_ = f;
    for (int k = 0; k < g_.nz; ++k)
      for (std::size_t n = std::size_t(k) * g_.plane(); n < std::size_t(k + 1) * g_.plane(); ++n) fb_.u[n] += bg_.body_force(k, g_);
  }
  flow_->step(bg_.driven() ? fb_ : f, dt);
  u = flow_->velocity();
  for (int c = 0; c < 3; ++c) {  // time-centred u^{n+1/2}
    fluid::Field& a = u[c];
    const fluid::Field& b = committed_.u[c];
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = 0.5 * (a[i] + b[i]);
  }
}

template <class Stepper>
bool SteppedFlow<Stepper>::set_viscosity(const fluid::Field* mu) {
  flow_->set_viscosity(mu);
  return true;
}

template <class Stepper>
void SteppedFlow<Stepper>::save_state(std::ostream& os) const {
  for (int c = 0; c < 3; ++c) put_field(os, committed_.u[c]);
  for (int c = 0; c < 3; ++c) put_field(os, committed_.nprev[c]);
  put_field(os, committed_.p);
  const char h = committed_.have_prev ? 1 : 0;
  os.write(&h, 1);
}

template <class Stepper>
void SteppedFlow<Stepper>::load_state(std::istream& is) {
  for (int c = 0; c < 3; ++c) get_field(is, committed_.u[c]);
  for (int c = 0; c < 3; ++c) get_field(is, committed_.nprev[c]);
  get_field(is, committed_.p);
  char h = 0;
  is.read(&h, 1);
  if (!is) throw Error("checkpoint: truncated flow state");
  committed_.have_prev = h != 0;
  flow_->restore(committed_);
}

template class SteppedFlow<fluid::UnsteadyStokes>;
template class SteppedFlow<fluid::ProjectionADI>;

std::unique_ptr<FlowSolver> make_unsteady_flow(const fluid::Grid& g, double Re, const BackgroundFlow& background) {
  return std::make_unique<UnsteadyFlow>(
      g, std::make_unique<fluid::UnsteadyStokes>(g, params(Re, background.shear_rate()), Re < 1.0 ? 1.0 : 0.5, fluid::KrylovOptions{},
                                                 false, distributed_flow_available()),
      background);
}

std::unique_ptr<FlowSolver> make_paper_flow(const fluid::Grid& g, double Re, const BackgroundFlow& background) {
  return std::make_unique<PaperFlow>(
      g, std::make_unique<fluid::ProjectionADI>(g, params(Re, background.shear_rate()), fluid::PoissonFFT::Method::Tridiagonal, false),
      background);
}

}  // namespace capsflow::coupling
