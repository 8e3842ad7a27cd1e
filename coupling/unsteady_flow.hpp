#pragma once
// FlowSolver at finite Reynolds number on the fluid module's fast unsteady path (implicit viscous +
// pressure by the exact per-mode Stokes solve, AB2 advection). solve() starts every trial step from
// the committed state u^n and returns the time-centred velocity (u^n + u^{n+1})/2 — the u^{n+1/2} of
// the paper's update (67); commit() accepts the last trial. Backward Euler (theta = 1) below
// Re = 1 (quasi-steady flow, L-stable), Crank-Nicolson above.
#include "coupling/interface.hpp"
#include "fluid/unsteady.hpp"

namespace capsflow::coupling {

class UnsteadyFlow : public FlowSolver {
public:
  UnsteadyFlow(const fluid::Grid& g, double Re, double shear_rate);
  const fluid::Grid& grid() const override { return g_; }
  void solve(const fluid::MacField& f, double dt, fluid::MacField& u, bool background = true) override;
  void commit() override { committed_ = flow_.state(); }
  bool set_viscosity(const fluid::Field* mu) override;
  long solves() const override { return solves_; }
  void save_state(std::ostream& os) const override;
  void load_state(std::istream& is) override;
  double cfl_dt() const { return flow_.cfl_dt(); }

private:
  fluid::Grid g_;
  fluid::UnsteadyStokes flow_;
  fluid::UnsteadyStokes::State committed_;
  long solves_ = 0;
};

}  // namespace capsflow::coupling
