// StokesSlab in a build without MPI: it cannot be made (comm::active() is never true there, so
// no run asks for one); the other members exist only for the linker.
#include "fluid/stokes_slab.hpp"

#include "common/error.hpp"

namespace capsflow::fluid {

StokesSlab::StokesSlab(const Grid& g, double alpha, double beta) : g_(g), alpha_(alpha), beta_(beta) {
  throw Error("this capsflow was built without MPI (libopenmpi-dev, libfftw3-mpi-dev; CMake option CAPSFLOW_MPI)");
}
StokesSlab::~StokesSlab() = default;
void StokesSlab::solve(const MacField&, MacField&, Field*, const Walls&) {}
void StokesSlab::gather(MacField&, int, int, Field*) const {}
void StokesSlab::exchange_ghosts(MacField&, int) const {}

}  // namespace capsflow::fluid
