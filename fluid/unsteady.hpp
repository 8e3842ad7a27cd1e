#pragma once
// Fast-path time stepping (ours): implicit viscous + pressure per step by the exact per-mode Stokes
// solve (uniform mu) or the preconditioned Krylov solve (variable mu), advection explicit AB2:
//   (rho/dt) (u^{n+1} - u^n) + rho [3/2 N^n - 1/2 N^{n-1}]
//       = theta S(u^{n+1}) + (1 - theta) S(u^n) - G p^{n+1/2} + f^{n+1/2},   D u^{n+1} = 0,
// S(u) = div(mu [grad u + grad u^T]). theta = 1/2 (Crank–Nicolson, 2nd order) or 1 (backward Euler,
// L-stable, for very small Re). rho = 0 gives the steady Stokes solve every step.
#include <memory>

#include "fluid/stepper_state.hpp"

#include "fluid/projection.hpp"
#include "fluid/stokes_varmu.hpp"
#include "fluid/viscosity.hpp"

namespace capsflow::fluid {

class StokesSlab;

class UnsteadyStokes {
public:
  // distributed: the uniform-viscosity solve by StokesSlab over the ranks of an MPI run, the
  // velocity and pressure gathered to every rank after each step (the state stays whole on every
  // rank, so the step is the serial one, bit for bit); MPI builds only.
  UnsteadyStokes(const Grid& g, const FlowParams& prm, double theta = 0.5, const KrylovOptions& kopt = {},
                 bool measure = true, bool distributed = false);
  ~UnsteadyStokes();
  // Variable viscosity (copied; call again when it changes); nullptr: uniform mu (FFT path).
  void set_viscosity(const Field* mu);
  void step(const MacField& f, double dt);
  void set_theta(double theta) { theta_ = theta; }  // e.g. backward-Euler start-up steps (Rannacher)
  double theta() const { return theta_; }
  // Largest dt allowed by explicit advection: cfl min(h) / max|u| (infinite at rho = 0 or u = 0).
  double cfl_dt(double cfl = 0.5) const;
  const KrylovReport& last_krylov() const { return krep_; }

  MacField& velocity() { return u_; }
  const MacField& velocity() const { return u_; }
  const Field& pressure() const { return p_; }
  void reset();  // u = Couette, p = 0, no AB2 history

  // The whole time-stepping state, to try a step and go back (implicit coupling) or checkpoint.
  using State = StepperState;
  State state() const { return {u_, nprev_, p_, have_prev_}; }
  void restore(const State& s) {
    u_ = s.u;
    nprev_ = s.nprev;
    p_ = s.p;
    have_prev_ = s.have_prev;
  }

private:
  Grid g_;
  FlowParams prm_;
  double theta_;
  Walls walls_;
  StokesFFT fft_;
  std::unique_ptr<StokesSlab> slab_;
  std::unique_ptr<StokesVarMu> varmu_;
  KrylovOptions kopt_;
  bool varmu_on_ = false;
  EdgeMu emu_;
  MacField u_, rhs_, tmp_, nprev_;
  Field p_;
  bool have_prev_ = false;
  KrylovReport krep_;
};

}  // namespace capsflow::fluid
