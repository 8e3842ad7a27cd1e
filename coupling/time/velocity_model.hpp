#pragma once
// What the time integrators see of the physics: the velocity of every marker (all bodies, stacked)
// at given positions. The immersed-boundary flow (coupling/ib/ib_model.hpp) and the boundary
// integral solver (bim/bim_physics.hpp) implement it; so can a small ODE in a test.
#include <string>

#include <Eigen/Sparse>

#include "meshes/surface_mesh.hpp"

namespace capsflow::coupling {

using meshes::Points;

class VelocityModel {
public:
  virtual ~VelocityModel() = default;
  // U = dX/dt at positions X for a step of length dt (dt matters to time-stepping flows only).
  virtual void velocity(const Points& X, double dt, Points& U) = 0;
  // Velocity evaluations so far (fluid solves: the unit of cost).
  virtual long evaluations() const = 0;
  // The last evaluation belongs to an accepted step (a time-stepping flow keeps its state).
  virtual void commit() {}
  // True when velocity() depends on X only (no flow state, dt ignored): Re = 0.
  virtual bool steady() const { return true; }

  // Optional, for preconditioned implicit steps:
  // the structures' stiffness K = -dF/dX (3N x 3N, dof 3I+c) at X, nullptr if none;
  virtual const Eigen::SparseMatrix<double>* stiffness(const Points& /*X*/) { return nullptr; }
  // the velocity due to forces F at X alone (no background flow, no elastic forces): U = M(X) F.
  virtual bool has_mobility() const { return false; }
  virtual void mobility(const Points& X, const Points& F, Points& U);

  // State carried between steps (a time-stepping flow's fields), for checkpoints and rollbacks.
  virtual std::string save_state() const { return {}; }
  virtual void load_state(const std::string& /*bytes*/) {}
  // The state of a rollback point (saved at every sound step) into out, whose storage may be reused;
  // it may leave out what only speeds up the next evaluation (a warm start). load_state reads it.
  virtual void save_rollback_state(std::string& out) const { out = save_state(); }
};

}  // namespace capsflow::coupling
