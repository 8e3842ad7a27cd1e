#pragma once
// FlowSolver on the fluid module's exact steady Stokes solve (Re = 0, the fast path):
// uniform viscosity by StokesFFT, variable viscosity by StokesVarMu (Krylov preconditioned by it).
// Walls move with the imposed shear u = (shear_rate z, 0, 0).
#include <memory>

#include "coupling/interface.hpp"
#include "fluid/stokes_fft.hpp"
#include "fluid/stokes_varmu.hpp"

namespace capsflow::coupling {

class SteadyStokesFlow : public FlowSolver {
public:
  // measure = false (FFTW_ESTIMATE) keeps runs bitwise reproducible across processes (resume).
  SteadyStokesFlow(const fluid::Grid& g, double viscosity, double shear_rate, bool measure = false);
  const fluid::Grid& grid() const override { return g_; }
  void solve(const fluid::MacField& f, double dt, fluid::MacField& u, bool background = true) override;
  long solves() const override { return solves_; }
  // Variable viscosity (cell centred); nullptr returns to the uniform solve.
  bool set_viscosity(const fluid::Field* mu) override;
  int last_krylov_iterations() const { return last_krylov_; }

private:
  fluid::Grid g_;
  double mu_, shear_;
  fluid::StokesFFT fft_;
  std::unique_ptr<fluid::StokesVarMu> varmu_;
  bool varmu_on_ = false;
  fluid::Field p_;
  long solves_ = 0;
  int last_krylov_ = 0;
};

}  // namespace capsflow::coupling
