// The distributed exact Stokes solve (StokesSlab) against the serial one (StokesFFT), run by ctest
// under mpirun with 1, 2 and 3 ranks: the velocity and pressure gathered to every rank equal the
// serial solve's — bitwise where the plane chunks of the slabs coincide with the serial chunks
// (even slabs), to round-off otherwise — on grids with even and odd plane counts, walls moving and
// at rest, steady and unsteady coefficients. Exit code 1 on any failure (each one printed).
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "fluid/stokes_fft.hpp"
#include "fluid/stokes_slab.hpp"
#include "fluid/tests/random_force.hpp"

using namespace capsflow::fluid;
using capsflow::fluid::testing::random_force;

namespace {
int failures = 0, rank = 0, size = 1;

void check(bool ok, const char* what, double value) {
  if (ok) return;
  ++failures;
  std::fprintf(stderr, "test_stokes_slab (rank %d of %d): FAILED %s (%.3e)\n", rank, size, what, value);
}


// One case: the slab solve (all planes gathered) against the serial solve of the same force.
void compare(const Grid& g, double alpha, const Walls& walls) {
  const MacField f = random_force(g, 11);
  StokesFFT serial(g, alpha, 1.3, false);
  MacField us;
  Field ps;
  serial.solve(f, us, ps, walls);
  StokesSlab slab(g, alpha, 1.3);
  MacField u(g);
  Field p(g.cells(), 0.0);
  slab.solve(f, u, &p, walls);
  slab.gather(u, 0, g.nz, &p);
  const double du = max_abs_diff(u, us), dp = max_abs_diff(p, ps);
  const bool even_chunks = slab.k0() % 2 == 0 && (slab.k1() - slab.k0()) % 2 == 0;
  check(du <= 1e-13 * (1 + us.max_abs()), "velocity equals the serial solve's to round-off", du);
  check(dp <= 1e-12 * (1 + max_abs(ps)), "pressure equals the serial solve's to round-off", dp);
  int all_even = even_chunks ? 1 : 0;  // bitwise where every rank's chunks are the serial ones
  MPI_Allreduce(MPI_IN_PLACE, &all_even, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (all_even) check(du == 0 && dp == 0, "bitwise equal to the serial solve (even slabs)", std::max(du, dp));
  // a gather of a few planes leaves the others as they were
  MacField v(g);
  slab.solve(f, v, nullptr, walls);
  slab.gather(v, 2, 4);
  for (int k = 2; k < 4; ++k)
    for (std::size_t n = 0; n < g.plane(); ++n) {
      const std::size_t i = k * g.plane() + n;
      if (v.u[i] != u.u[i] || v.v[i] != u.v[i] || v.w[i] != u.w[i]) {
        check(false, "a partial gather gives the gathered planes", std::abs(v.u[i] - u.u[i]));
        return;
      }
    }
  if (rank == 0)
    std::printf("grid %dx%dx%d alpha %g walls (%g, %g) on %d ranks: |du| %.2e |dp| %.2e%s\n", g.nx, g.ny, g.nz, alpha,
                walls.u_bottom, walls.u_top, size, du, dp, all_even ? " (bitwise case)" : "");
}
}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  compare(Grid(16, 12, 12, 1.0, 0.8, 1.3), 0.0, Walls{-0.3, 0.5});
  compare(Grid(16, 12, 12, 1.0, 0.8, 1.3), 0.0, Walls{});
  compare(Grid(8, 16, 14, 1.0, 1.0, 1.0), 25.0, Walls{0.2, -0.1});
  compare(Grid(16, 16, 15, 2.0, 2.0, 2.0), 0.0, Walls{-1.0, 1.0});
  // too many ranks for the planes is refused with a message, not a crash
  if (size > 1) {
    bool refused = false;
    try {
      StokesSlab s(Grid(8, 8, 2 * size - 1, 1, 1, 1), 0, 1);
    } catch (const std::exception&) {
      refused = true;
    }
    check(refused, "fewer than 2 planes per rank refused", 0);
  }
  int total = failures;
  MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (rank == 0) std::printf("%s\n", total == 0 ? "all checks passed" : "FAILED");
  MPI_Finalize();
  return total == 0 ? 0 : 1;
}
