#pragma once
// The narrow interface between the immersed body and the flow (docs/developer/README.md, "Module map").
// Neither side includes the other: shell/ knows nothing of fluid/, fluid/ nothing of shell/.
#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Sparse>

#include "fluid/field.hpp"
#include "fluid/grid.hpp"
#include "meshes/surface_mesh.hpp"

namespace capsflow::coupling {

using meshes::Points;

// What the flow side may know of an immersed body.
class Structure {
public:
  virtual ~Structure() = default;
  virtual int num_markers() const = 0;
  // Lagrangian force F_I at each marker (a force, not a density) for marker positions X.
  virtual void force(const Points& X, Points& F) = 0;
  // Optional: the stiffness K = -dF/dX (3N x 3N, dof 3I+c) at X, for preconditioning.
  virtual const Eigen::SparseMatrix<double>* stiffness(const Points& /*X*/) { return nullptr; }
  // Surface for the indicator function and diagnostics (connectivity of the markers).
  virtual const meshes::SurfaceMesh& surface() const = 0;
  // Node positions of surface() for marker positions X (the markers themselves unless the body's
  // markers are not the surface's nodes, e.g. the control points of a subdivision shell).
  virtual void surface_positions(const Points& X, Points& P) const { P = X; }
  // Elastic energy at the last force() (for the run checks' energy-growth test).
  virtual double last_energy() const = 0;
  // Principal tensions (t1 >= t2) and deformed area of each element of surface() at X (or of each
  // of its sub-elements), for the diagnostics; false if the structure has none per element (the
  // subdivision shell: `capsflow tensions` evaluates them from a checkpoint).
  struct ElementTension {
    double t1 = 0, t2 = 0, area = 0;
  };
  virtual bool element_tensions(const Points& /*X*/, std::vector<ElementTension>& /*out*/) const { return false; }
};

// What the structure side may know of the flow: the MAC velocity due to a MAC force field.
class FlowSolver {
public:
  virtual ~FlowSolver() = default;
  virtual const fluid::Grid& grid() const = 0;
  // Velocity u, in the background flow (background_flow.hpp), for the force density f over a step
  // dt from the last committed state (dt is ignored by steady solvers).
  virtual void solve(const fluid::MacField& f, double dt, fluid::MacField& u) = 0;
  // Steady solvers: the velocity due to f alone (no background flow, walls at rest): the linear
  // response the mobility needs. Others throw.
  virtual bool steady() const { return false; }
  virtual void solve_disturbance(const fluid::MacField& f, fluid::MacField& u);
  virtual void commit() {}            // accept the last solve as the new state (unsteady solvers)
  // The flow field for output, on the whole box: a steady solver solves for f (velocity and
  // pressure); a stepping one gives its committed state (f unused). False if it cannot.
  virtual bool field(const fluid::MacField& /*f*/, fluid::MacField& /*u*/, fluid::Field& /*p*/) { return false; }
  // Cell-centred viscosity field for the next solves (nullptr: uniform). False if unsupported.
  virtual bool set_viscosity(const fluid::Field* /*mu*/) { return false; }
  // A hint before set_viscosity: the field differs from the exterior viscosity only on the cell
  // planes [k0, k1) (a solver may then update only those and the previous field's planes).
  virtual void set_viscosity_planes(int /*k0*/, int /*k1*/) {}
  // A hint before the next solve: f vanishes off the cell planes [k0, k1) (u, v) and the face
  // planes [k0, k1] (w); a solver may then skip the others without scanning them.
  virtual void set_force_planes(int /*k0*/, int /*k1*/) {}
  // A hint before the next solve: an iterative solver may warm-start from (1 + r) x_1 - r x_0, its
  // last two solutions (r: the new state's step over the last one's; 0: from the last one).
  virtual void set_warm_extrapolation(double /*r*/) {}
  virtual long solves() const = 0;    // number of solves so far (cost accounting)
  // Uniform-viscosity solves inside them (variable viscosity: Krylov iterations); = solves() otherwise.
  virtual long uniform_solves() const { return solves(); }
  // Relative residual of iterative (variable-viscosity) solves; ignored by direct ones.
  virtual void set_tolerance(double /*rtol*/) {}
  // The caller reads u only at heights zmin <= z <= zmax and at ymin <= y <= ymax (y periodic: the
  // range may cross the box's seam), and f vanishes outside them (the reach of the markers'
  // kernels). A steady solver may then solve on those planes only (a window), transform only those
  // rows, and leave the rest of u stale. Default: the whole field.
  virtual void set_region(double /*zmin*/, double /*zmax*/, double /*ymin*/, double /*ymax*/) {}
  // An MPI run's solver: the cell planes [k0, k1) this rank owns (its solves read f there only, and
  // u is valid there and on the planes its kernels reach); nullptr: one process, the whole box.
  virtual const int* rank_planes() const { return nullptr; }
  // Committed state for checkpoints (steady solvers have none).
  virtual void save_state(std::ostream& /*os*/) const {}
  virtual void load_state(std::istream& /*is*/) {}
  // The same for a rollback point: what only speeds up the next solve (a warm start) may be left
  // out, so that saving it at every step costs nothing; load_state reads it.
  virtual void save_rollback_state(std::ostream& os) const { save_state(os); }
};

}  // namespace capsflow::coupling
