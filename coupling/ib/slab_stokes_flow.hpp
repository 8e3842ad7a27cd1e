#pragma once
// FlowSolver of an MPI run (Re = 0, uniform viscosity): the exact Stokes solve distributed in
// slabs of z-planes (fluid::StokesSlab). Every rank holds every body; it spreads the forces onto
// its own planes only, a solve computes the velocity there and takes the ghost planes its markers'
// kernels reach from the neighbours; each rank interpolates its own markers (IBModel) and a sum
// over the ranks gives every rank the same marker velocities, so all take the same steps. Flow
// output (field) gathers the whole box. The checkpoint state is that of SteadyStokesFlow without a window, so a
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
  void save_state(std::ostream& os) const override;
  void load_state(std::istream& is) override;
  const int* rank_planes() const override { return planes_; }
  int planes_k0() const;  // this rank's cell planes
  int planes_k1() const;
  // Seconds so far on this rank: plane FFTs, FFTW-MPI transposes, mode solves, gathers of planes.
  struct Cost {
    double fft = 0, transpose = 0, modes = 0, gather = 0;
  };
  const Cost& cost() const { return cost_; }

private:
  void run(const fluid::MacField& f, fluid::MacField& u, fluid::Field* p, bool background, int a, int b);
  fluid::Grid g_;
  const BackgroundFlow& bg_;
  std::unique_ptr<fluid::StokesSlab> slab_;
  long solves_ = 0;
  Cost cost_;
  int planes_[2] = {0, 0};
};

// True when this build can run distributed and MPI is running (mpirun).
bool distributed_flow_available();

}  // namespace capsflow::coupling
