// Standalone timing of the immersed boundary's transfer operators at the validation size (96^3,
// the 10242-node sphere): Stencil::build, interpolate and spread (accumulating), the mean of 50
// calls each, for the markers in mesh order and sorted by cell (plane, row, x). Behind the cost
// numbers of docs/coupling.md ("Threads and determinism"). Threads: OMP_NUM_THREADS.
//   bash verification/shear/transfer_loop/run.sh [BUILD_DIR] [KERNEL]   (KERNEL: divfree | roma3)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <vector>
#include "coupling/spreading.hpp"
#include "meshes/sphere.hpp"
using namespace capsflow;
static double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
int main(int argc, char** argv) {
  const int n = 96;
  const coupling::Kernel kern = argc > 1 ? coupling::parse_kernel(argv[1]) : coupling::Kernel::Roma3;
  fluid::Grid g(n, n, n, 10.0, 10.0, 10.0);
  meshes::SurfaceMesh m = meshes::make_sphere(meshes::SphereBase::Icosahedron, 4);
  const int N = m.x.rows();
  std::vector<int> perm(N);
  std::iota(perm.begin(), perm.end(), 0);
  meshes::Points Xs(N, 3);
  std::vector<int> sp = perm;
  std::sort(sp.begin(), sp.end(), [&](int a, int b) {
    auto key = [&](int i) { return std::make_tuple(int(std::floor((m.x(i, 2) + 5) / g.hz)), int(std::floor((m.x(i, 1) + 5) / g.hy)), m.x(i, 0)); };
    return key(a) < key(b);
  });
  for (int i = 0; i < N; ++i) Xs.row(i) = m.x.row(sp[i]);
  meshes::Points X = m.x;
  X.col(0).array() += 5.0; X.col(1).array() += 5.0; Xs.col(0).array() += 5.0; Xs.col(1).array() += 5.0;
  fluid::MacField u(g);
  for (auto* f : {&u.u, &u.v, &u.w}) for (std::size_t i = 0; i < f->size(); ++i) (*f)[i] = std::sin(0.001 * i);
  meshes::Points U, F = meshes::Points::Ones(N, 3);
  for (int rep = 0; rep < 3; ++rep)
    for (int which = 0; which < 2; ++which) {
      const meshes::Points& P = which ? Xs : X;
      double tb = 0, ti = 0, ts = 0;  // seconds over 50 calls
      for (int it = 0; it < 50; ++it) {
        double t0 = now();
        coupling::Stencil s(g, P, "marker", kern);
        double t1 = now();
        coupling::interpolate(s, u, U);
        double t2 = now();
        coupling::spread(s, F, u, true);
        double t3 = now();
        tb += t1 - t0; ti += t2 - t1; ts += t3 - t2;
      }
      std::printf("%s: build %.3f ms, interp %.3f ms, spread %.3f ms (%d points)\n", which ? "sorted  " : "original", tb / 50 * 1e3, ti / 50 * 1e3, ts / 50 * 1e3, N);
    }
}
