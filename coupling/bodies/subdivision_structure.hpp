#pragma once
// The Loop subdivision shell as an immersed Structure (shell.element = "subdivision"). Forces are
// the nodal forces -dE/dX at the markers, which are either
//  * the limit points of the control vertices (shell.markers = "limit", default): X = L c with the
//    limit-position matrix L (sparse, invertible), c = L^-1 X, F = -L^-T dE/dc (the same power
//    F . dX = -dE); the stiffness handed out for preconditioning is the control-point tangent
//    (the exact L^-T K L^-1 is dense);
//  * the control points (shell.markers = "control"): F = -dE/dc, stiffness = the shell's
//    tangent; the markers lie off the limit surface by O(h^2) (outside a convex capsule).
// Measured (docs/validation/subdivision.md): limit markers reproduce the 6-node element's D at G = 0.1 to 4e-5,
// control markers give a 9e-4 larger D (a hydrodynamically larger capsule).
// The surface seen by the indicator function and the diagnostics is the limit surface sampled as
// a 6-node mesh (meshes::sample_limit_surface), positions from surface_positions().
#include <memory>

#include <Eigen/SparseLU>

#include "coupling/bodies/global_constraints.hpp"
#include "coupling/ib/interface.hpp"
#include "meshes/control_mesh.hpp"
#include "meshes/loop_patch.hpp"
#include "shell/subdivision_shell.hpp"

namespace capsflow::coupling {

enum class MarkerChoice { Control, Limit };
MarkerChoice parse_marker_choice(const std::string& s);  // "control" | "limit"

class SubdivisionStructure : public Structure {
public:
  SubdivisionStructure(const meshes::ControlMesh& control, const shell::ShellOptions& opt, MarkerChoice markers);
  int num_markers() const override { return shell_.num_nodes(); }
  void force(const Points& X, Points& F) override;
  const Eigen::SparseMatrix<double>* stiffness(const Points& X) override;
  const meshes::SurfaceMesh& surface() const override { return sampling_.mesh; }
  // The global area and volume constraints on the limit surface (global_constraints.hpp).
  void set_global_constraints(double k_area, double k_volume);
  void surface_positions(const Points& X, Points& P) const override;
  double last_energy() const override { return energy_; }
  const Points& reference_markers() const { return X0_; }
  const shell::SubdivisionShell& model() const { return shell_; }
  Points control_points(const Points& X) const;  // c(X)

private:
  shell::SubdivisionShell shell_;
  MarkerChoice markers_;
  meshes::LimitSampling sampling_;
  Eigen::SparseMatrix<double> L_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu_, lut_;  // L and L^T (limit markers)
  Points X0_, fc_;
  double energy_ = 0;
  GlobalConstraints gc_;
  std::unique_ptr<shell::SubdivisionVolume> measure_;
  Points tmp_;
};

}  // namespace capsflow::coupling
