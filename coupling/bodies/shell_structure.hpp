#pragma once
// The shell as an immersed Structure: forces from shell::IBForceEvaluator (nodal -dE/dx by
// default, or the paper's redistribution (66)), stiffness = the shell's consistent tangent.
#include <memory>

#include "coupling/bodies/global_constraints.hpp"
#include "coupling/ib/interface.hpp"
#include "shell/enclosed_volume.hpp"
#include "shell/ib_force.hpp"
#include "shell/shell_model.hpp"

namespace capsflow::coupling {

class ShellStructure : public Structure {
public:
  ShellStructure(const meshes::SurfaceMesh& reference, const shell::ShellOptions& opt,
                 shell::IBForceMethod method = shell::IBForceMethod::Nodal);
  int num_markers() const override { return model_.num_nodes(); }
  void force(const Points& X, Points& F) override;
  const Eigen::SparseMatrix<double>* stiffness(const Points& X) override;
  const meshes::SurfaceMesh& surface() const override { return model_.reference(); }
  const shell::ShellModel& model() const { return model_; }
  double last_energy() const override { return energy_; }
  bool element_tensions(const Points& X, std::vector<ElementTension>& out) const override;
  long force_evaluations() const { return evaluations_; }
  // The global area and volume constraints (global_constraints.hpp; moduli in units of E h, E h / a).
  void set_global_constraints(double k_area, double k_volume);

private:
  shell::ShellModel model_;
  shell::IBForceEvaluator ib_;
  shell::IBForceMethod method_;
  shell::IBForce out_;
  double energy_ = 0;
  long evaluations_ = 0;
  GlobalConstraints gc_;
  std::unique_ptr<shell::EnclosedVolume> measure_;
  Points tmp_;
};

}  // namespace capsflow::coupling
