#pragma once
// FlowSolver on the fluid module's exact steady Stokes solve (Re = 0, the fast path):
// uniform viscosity by StokesFFT, variable viscosity by StokesVarMu (Krylov preconditioned by it,
// warm-started from the defect of the previous solve of the same kind — with or without the
// background shear — which goes into checkpoints so that a resumed run repeats the same numbers).
// The walls move with the background flow (background_flow.hpp). With set_region() the solves run on
// a window of z-planes around the capsule (fluid::StokesWindow, and StokesVarMu's window): the
// velocity is exact there and stale elsewhere; the window grows only when the capsule leaves it.
// At uniform viscosity the window's x-transforms also run on the capsule's rows (y) only
// (fluid::PlaneRowsFFT): the range rounded out to multiples of 4 rows, so that it depends on the
// markers alone (a resumed run picks the same rows).
#include <memory>

#include "coupling/ib/background_flow.hpp"
#include "coupling/ib/interface.hpp"
#include "fluid/stokes_fft.hpp"
#include "fluid/stokes_varmu.hpp"
#include "fluid/stokes_window.hpp"

namespace capsflow::coupling {

class SteadyStokesFlow : public FlowSolver {
public:
  // measure = false (FFTW_ESTIMATE) keeps runs bitwise reproducible across processes (resume).
  SteadyStokesFlow(const fluid::Grid& g, double viscosity, const BackgroundFlow& background, bool measure = false);
  void use_window(bool on) { use_window_ = on; }  // off: every solve on the whole box
  // An MPI run: the variable-viscosity solve's uniform solves distributed (whole box, no window).
  void distribute() { distributed_ = true, use_window_ = false; }
  // Makes the FFT plans of every solve this flow may run (the window's too), now rather than at
  // its first use: with measured plans, a checkpoint's wisdom then holds all of them.
  void make_plans();
  void use_warm_start(bool on) { use_warm_ = on; }
  const fluid::Grid& grid() const override { return g_; }
  void solve(const fluid::MacField& f, double dt, fluid::MacField& u) override;
  bool steady() const override { return true; }
  void solve_disturbance(const fluid::MacField& f, fluid::MacField& u) override;
  bool field(const fluid::MacField& f, fluid::MacField& u, fluid::Field& p) override;
  long solves() const override { return solves_; }
  long uniform_solves() const override { return uniform_solves_; }
  void set_tolerance(double rtol) override;
  void set_region(double zmin, double zmax, double ymin, double ymax) override;
  // current cyclic range of rows [r0, r1) of the window solves (r1 = 0: all rows)
  int rows_r0() const { return ry0_; }
  int rows_r1() const { return ry1_; }
  // current window of cell planes [k0, k1) (k1 = 0: the whole box)
  int window_k0() const { return wk0_; }
  int window_k1() const { return wk1_; }
  void save_state(std::ostream& os) const override;
  void save_rollback_state(std::ostream& os) const override;  // without the warm start
  void load_state(std::istream& is) override;
  // Variable viscosity (cell centred); nullptr returns to the uniform solve.
  bool set_viscosity(const fluid::Field* mu) override;
  void set_viscosity_planes(int k0, int k1) override { mk0_ = k0, mk1_ = k1; }
  void set_force_planes(int k0, int k1) override { fk0_ = k0, fk1_ = k1; }
  void set_warm_extrapolation(double r) override {
    if (varmu_) varmu_->set_extrapolation(r);
  }
  int last_krylov_iterations() const { return last_krylov_; }
  // Variable-viscosity solves of the run's velocities: how many, their Krylov iterations, and of
  // the warm-started ones the relative residual of the start, summed (cost accounting).
  struct ViscousStats {
    long solves = 0, iterations = 0, warm = 0;
    double first_residual = 0;
  };
  const ViscousStats& viscous_stats() const { return vstats_; }

private:
  fluid::Grid g_;
  double mu_;
  const BackgroundFlow& bg_;
  bool measure_;  // FFTW planning of every solver made here (false: reproducible across processes)
  fluid::StokesFFT fft_;
  std::unique_ptr<fluid::StokesVarMu> varmu_;
  bool varmu_on_ = false;
  fluid::Field p_;
  long solves_ = 0, uniform_solves_ = 0;
  int last_krylov_ = 0;
  ViscousStats vstats_;
  double rtol_ = 1e-8;
  int warm_ = -1;  // kind of solve the warm state belongs to (1: full, 0: disturbance, -1: none)
  int wk0_ = 0, wk1_ = 0;                    // window of cell planes (wk1_ = 0: none)
  int ry0_ = 0, ry1_ = 0;                    // cyclic range of rows of the window solves (ry1_ = 0: all)
  bool use_window_ = true, use_warm_ = true, distributed_ = false;
  int mk0_ = 0, mk1_ = -1;  // planes of the next viscosity field (-1: the whole box)
  int fk0_ = 0, fk1_ = 0;   // planes of the next force field (fk1_ <= fk0_: unknown, scanned)
  std::unique_ptr<fluid::StokesWindow> win_;  // lambda = 1 solves on the window
  void apply_window();
  void run(const fluid::MacField& f, fluid::MacField& u, bool background);
  const fluid::MacField& driving(const fluid::MacField& f);
  void add_driven(fluid::MacField& u, int k0, int k1, int j0, int j1) const;
  fluid::MacField fb_;  // f + the background's body force (driven backgrounds, variable viscosity)
  void set_rows(double ymin, double ymax);
};

}  // namespace capsflow::coupling
