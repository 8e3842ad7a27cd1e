#pragma once
// FlowSolver of an MPI run (Re = 0, uniform viscosity): the exact Stokes solve distributed in
// slabs of z-planes (fluid::StokesSlab). Every rank holds the bodies and spreads their forces; a
// solve computes the velocity on the rank's planes and gathers the planes the markers' kernels
// reach (set_region) to every rank, so that every rank interpolates the same marker velocities
// and takes the same steps. The checkpoint state is that of SteadyStokesFlow without a window, so a
// run resumes on any number of ranks, or serially.
#include <memory>

#include "coupling/ib/background_flow.hpp"
#include "coupling/ib/interface.hpp"

namespace capsflow::fluid {
class StokesSlab;
}

namespace capsflow::coupling {

class SlabStokesFlow : public FlowSolver {
public:
  SlabStokesFlow(const fluid::Grid& g, double viscosity, const BackgroundFlow& background);
  ~SlabStokesFlow() override;
  const fluid::Grid& grid() const override { return g_; }
  void solve(const fluid::MacField& f, double dt, fluid::MacField& u) override;
  bool steady() const override { return true; }
  void solve_disturbance(const fluid::MacField& f, fluid::MacField& u) override;
  bool field(const fluid::MacField& f, fluid::MacField& u, fluid::Field& p) override;
  long solves() const override { return solves_; }
  void set_region(double zmin, double zmax, double ymin, double ymax) override;
  void save_state(std::ostream& os) const override;
  void load_state(std::istream& is) override;
  int planes_k0() const;  // this rank's cell planes
  int planes_k1() const;

private:
  void run(const fluid::MacField& f, fluid::MacField& u, fluid::Field* p, bool background, int a, int b);
  fluid::Grid g_;
  const BackgroundFlow& bg_;
  std::unique_ptr<fluid::StokesSlab> slab_;
  long solves_ = 0;
  int rk0_ = 0, rk1_ = -1;  // planes gathered after a solve (rk1_ < 0: all)
};

// True when this build can run distributed and MPI is running (mpirun).
bool distributed_flow_available();

}  // namespace capsflow::coupling
