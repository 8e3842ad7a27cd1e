#pragma once
// Spreading (49) and interpolation (57) between Lagrangian points and the MAC grid, with a kernel of
// ib_kernel.hpp (the paper's 3-point kernel, or the divergence-free composite B-splines) applied to
// each staggered component at its own face positions (fluid/grid.hpp), periodic in x and y.
//
// Walls: a point whose kernel reaches a wall, |z| > Lz/2 - r hz (r = kernel_reach), stops the run
// (capsflow::Error naming the point and its position). Inside that band every stencil of u, v
// lies in k = 0..nz-1 and every stencil of w in the interior planes k = 1..nz-1 (a w stencil point
// on a wall plane, k = 0 or nz, could only occur at the limit and carries weight exactly zero; it
// is skipped by both operators, so they stay adjoint). No one-sided or reflected kernels.
//
// A Stencil holds, per point and component, the (3 or 4) indices and 1D weights per direction;
// build it once per position set and reuse it for every spread/interpolate at those positions.
//
// Threads (fluid::threads()): interpolation is parallel over points. Spreading is parallel over
// slabs of z-planes ("owner computes"): each thread walks all points in index order and adds only
// into its own planes, so each grid value receives its contributions in point order, exactly as
// the serial loop does: the result is bitwise the same for any thread count.
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "fluid/field.hpp"
#include "fluid/grid.hpp"
#include "coupling/ib/ib_kernel.hpp"
#include "meshes/surface_mesh.hpp"

namespace capsflow::coupling {

using meshes::Points;

// Throws capsflow::Error if any point's kernel reaches a wall or a position is not finite.
// `what` names the points in the message ("marker", "quadrature point", ...).
void check_wall_clearance(const fluid::Grid& g, const Points& X, const char* what = "marker", Kernel k = Kernel::Roma3);

class Stencil {
public:
  struct Entry {  // one point, one component
    std::array<std::uint32_t, 4> ix{}, iy{};  // wrapped periodic indices
    int k0 = 0;                               // planes k0 .. k0 + nz - 1
    int nx = 3, ny = 3, nz = 3;               // nodes per direction (3, or 4 for B3)
    std::array<double, 4> wx{}, wy{}, wz{};   // phi in grid units (w of a wall plane is 0)
  };

  Stencil() = default;
  Stencil(const fluid::Grid& g, const Points& X, const char* what = "marker", Kernel k = Kernel::Roma3) {
    build(g, X, what, k);
  }
  // Checks the wall clearance (throws) and computes the stencils.
  void build(const fluid::Grid& g, const Points& X, const char* what = "marker", Kernel k = Kernel::Roma3);
  Kernel kernel() const { return kernel_; }

  int size() const { return n_; }
  const fluid::Grid& grid() const { return g_; }
  const Entry& entry(int point, int comp) const { return e_[3 * std::size_t(point) + comp]; }
  // The planes [k0, k0 + nz) of entry(point, comp), stored apart from the entries.
  const std::array<int, 2>& span(int point, int comp) const { return span_[3 * std::size_t(point) + comp]; }
  // Stencil rows (point x component x z-offset) per plane k = 0..nz: the work of each plane.
  const std::vector<int>& plane_load() const { return plane_load_; }
  // The grid rows (y) the stencils touch, unwrapped: [j0, j1), row j at j mod ny (j1 - j0 >= ny:
  // every row). Markers of one capsule give a band even across the periodic seam.
  std::array<int, 2> rows() const { return rows_; }

private:
  fluid::Grid g_;
  Kernel kernel_ = Kernel::Roma3;
  int n_ = 0;
  std::vector<Entry> e_;
  std::vector<std::array<int, 2>> span_;
  std::vector<int> plane_load_;  // stencil rows per plane k = 0..nz (all components), for slabs
  std::array<int, 2> rows_{0, 0};
};

// Where an overwriting spread may have left nonzero values: planes [k0, k1), rows [j0, j1)
// (unwrapped as Stencil::rows). The default: anywhere.
struct ForceSupport {
  int k0 = 0, k1 = std::numeric_limits<int>::max(), j0 = 0, j1 = std::numeric_limits<int>::max();
};

// Eq. (49): f(x) = sum_I F_I D_h(x - x_I) on each component (F_I a force, not a density; f a force
// density). accumulate = false overwrites f (resized to the grid if needed); the w wall planes are
// left untouched (zero when f is overwritten).
void spread(const Stencil& s, const Points& F, fluid::MacField& f, bool accumulate = false);
// The same (overwriting), zeroing only where an earlier spread may have left values: `nonzero`
// (the planes and rows of f that may be nonzero) is read, then set to the stencil's planes and rows.
// A capsule spans a few of the box's planes and rows: this saves writing the rest.
void spread(const Stencil& s, const Points& F, fluid::MacField& f, ForceSupport& nonzero);
// The same, writing only the planes [p0, p1) of f (u, v cells; w faces): an MPI rank's own planes.
void spread(const Stencil& s, const Points& F, fluid::MacField& f, ForceSupport& nonzero, int p0, int p1);
// Eq. (57): U_I = sum_x u(x) D_h(x - x_I) hx hy hz on each component.
void interpolate(const Stencil& s, const fluid::MacField& u, Points& U);
// The same for the points owned by the planes [k0, k1) (the first plane of their u stencil there),
// zero rows for the others: summed over the ranks of an MPI job, every row once (exactly).
void interpolate_owned(const Stencil& s, const fluid::MacField& u, Points& U, int k0, int k1);

}  // namespace capsflow::coupling
