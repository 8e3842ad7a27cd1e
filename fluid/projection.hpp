#pragma once
// The paper's scheme (§3.1, eqs. (52)–(56)): AB2 advection, viscous term
// div(mu [grad u* + (grad u^n)^T]) with the grad u* part implicit by ADI in delta form and the
// transpose part explicit, pressure-increment projection with an FFT Poisson solve.
#include <memory>

#include "fluid/stepper_state.hpp"

#include "fluid/operators.hpp"
#include "fluid/poisson.hpp"
#include "fluid/viscosity.hpp"

namespace capsflow::fluid {

struct FlowParams {
  double rho = 0.01;        // density (= Re with a = gamma_dot = mu_e = 1)
  double mu = 1.0;          // mu_e, the uniform (outer) viscosity
  double shear_rate = 1.0;  // walls at z = ±Lz/2 move with u = ±shear_rate Lz/2
  bool advection = true;    // AB2 advection (53); skipped when false or rho == 0
};

class ProjectionADI {
public:
  ProjectionADI(const Grid& g, const FlowParams& prm, PoissonFFT::Method m = PoissonFFT::Method::Tridiagonal,
                bool measure = true);
  // Variable viscosity (cell-centred, eq. 3; copied, edge values precomputed); nullptr: uniform mu.
  void set_viscosity(const Field* mu);
  // One step (52)–(56) with force f^{n+1/2}. Returns max |D u^{n+1}|.
  double step(const MacField& f, double dt);
  // Steady-state residual max |S(u) - G p + f| of the last step (R in (52) at Re = 0).
  double last_increment() const { return last_incr_; }

  MacField& velocity() { return u_; }
  const MacField& velocity() const { return u_; }
  Field& pressure() { return p_; }
  const Field& pressure() const { return p_; }
  void reset();  // u = Couette, p = 0, forget the AB2 history

  // The whole time-stepping state, to try a step and go back (implicit coupling) or checkpoint.
  using State = StepperState;
  State state() const { return {u_, nprev_, p_, have_prev_}; }
  void restore(const State& s) {
    u_ = s.u;
    nprev_ = s.nprev;
    p_ = s.p;
    have_prev_ = s.have_prev;
  }
  std::size_t memory_bytes() const {
    std::size_t b = poisson_.memory_bytes() + (p_.size() + div_.size() + phi_.size() + adi_work_.size()) * sizeof(double);
    for (const MacField* f : {&u_, &d_, &tmp_, &nprev_}) b += 3 * f->u.size() * sizeof(double);
    return b + 4 * emu_.c.size() * sizeof(double);
  }

private:
  Grid g_;
  FlowParams prm_;
  Walls walls_;
  PoissonFFT poisson_;
  const EdgeMu* mu_ = nullptr;
  EdgeMu emu_;
  MacField u_, d_, tmp_, nprev_;
  Field p_, div_, phi_;
  std::vector<double> adi_work_;
  bool have_prev_ = false;
  double last_incr_ = 0;
};

// Couette field u = shear_rate z on the MAC grid.
void couette(const Grid& g, double shear_rate, MacField& u);

}  // namespace capsflow::fluid
