#pragma once
// The immersed-boundary velocity model: marker positions to marker velocities (Stokes:
// instantaneous),
//   U(X) = J(X) u[ f = S(X) F(X) ]      spreading (49), flow solve, interpolation (57),
// for every body's markers at once (a BodySet is a Structure), plus its linear response to given
// forces (the mobility M = J A^-1 S) used by the preconditioned implicit update.
#include <array>
#include <limits>
#include <memory>
#include <string>

#include "coupling/ib/interface.hpp"
#include "coupling/time/velocity_model.hpp"
#include "coupling/ib/spreading.hpp"
#include "fluid/poisson.hpp"
#include "fluid/poisson_window.hpp"

namespace capsflow::coupling {

class IBModel : public VelocityModel {
public:
  IBModel(Structure& body, FlowSolver& flow);
  Structure& body() { return body_; }
  // Viscosity ratio lambda (3): when != 1, every velocity evaluation first updates the indicator
  // function (58)-(59) and the viscosity mu = 1 + (lambda - 1) Psi at the current positions
  // (step 2 of §3.3, inside the implicit iteration).
  void set_viscosity_ratio(double lambda);
  void set_indicator_cutoff(double c) { cutoff_ = c; }  // see fluid::indicator
  void set_kernel(Kernel k) { kernel_ = k; }              // transfer kernel (ib_kernel.hpp)
  Kernel kernel() const { return kernel_; }
  double last_indicator_volume() const { return psi_volume_; }
  FlowSolver& flow() { return flow_; }

  // VelocityModel: the markers at X under their own elastic forces F(X), over a step dt
  void velocity(const Points& X, double dt, Points& U) override;
  long evaluations() const override { return flow_.solves(); }
  void commit() override { flow_.commit(); }
  bool steady() const override { return flow_.steady(); }
  const Eigen::SparseMatrix<double>* stiffness(const Points& X) override { return body_.stiffness(X); }
  bool has_mobility() const override { return flow_.steady(); }
  // Velocity at X due to given forces F at X (no background flow): U = J S F (via the flow solve).
  void mobility(const Points& X, const Points& F, Points& U) override;
  std::string save_state() const override;
  void save_rollback_state(std::string& out) const override;  // no warm start: the next solve is cold
  void load_state(const std::string& bytes) override;
  // The flow field (whole box, velocity and pressure) of the markers at X under their forces, for
  // output (FlowSolver::field); false if the flow solver has none.
  bool flow_field(const Points& X, fluid::MacField& u, fluid::Field& p);
  // Measured self-mobility m0 = U_I . e / |F| for unit forces on a few markers (mean of them).
  double self_mobility(const Points& X, int samples = 3);
  const fluid::MacField& last_velocity_field() const { return u_; }

private:
  void spread_forces(const Points& F);
  void interpolate_velocity(Points& U);
  void update_viscosity(const Points& X);
  void set_region(const Points& X);  // the flow need only be exact within the markers' kernels
  double warm_extrapolation(const Points& X);  // r for the flow's warm start; keeps X
  Structure& body_;
  double lambda_ = 1.0, psi_volume_ = 0, cutoff_ = 0.0;
  Kernel kernel_ = Kernel::Roma3;
  std::unique_ptr<fluid::PoissonFFT> poisson_;
  std::unique_ptr<fluid::PoissonWindow> pwin_;  // the indicator on the capsule's planes (cut-off > 0)
  int psi_k0_ = 0, psi_k1_ = 0;                  // planes where psi_, mu_ may differ from 0, 1
  fluid::Field psi_, mu_;
  FlowSolver& flow_;
  Stencil stencil_;
  fluid::MacField f_, u_, G_;
  ForceSupport f_nonzero_;  // planes and rows of f_ that may be nonzero
  Stencil gstencil_;        // the indicator's surface quadrature points
  ForceSupport g_nonzero_;  // planes and rows of G_ that may be nonzero
  Points F_;
  Points Xh_[2];  // lambda != 1: the markers of the last two velocity evaluations (Xh_[1] the last)
  int nh_ = 0;    // how many of them hold
  mutable std::size_t state_bytes_ = 0;  // the last saved state's size
};

}  // namespace capsflow::coupling
