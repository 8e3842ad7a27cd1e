#include "coupling/bodies/shell_structure.hpp"

#include "common/profile.hpp"
#include "shell/tensions.hpp"

namespace capsflow::coupling {

ShellStructure::ShellStructure(const meshes::SurfaceMesh& reference, const shell::ShellOptions& opt,
                               shell::IBForceMethod method)
    : model_(reference, opt), ib_(model_), method_(method) {}

void ShellStructure::force(const Points& X, Points& F) {
  const profile::Scope prof(profile::kShell);
  ++evaluations_;
  if (method_ == shell::IBForceMethod::Nodal) {  // no areas needed: F = -dE/dx
    energy_ = model_.internal_force(X, F);
    if (gc_.on()) energy_ += add_global_constraints(*measure_, gc_, X, F, tmp_);
    F = -F;
    return;
  }
  ib_.evaluate(X, method_, out_);
  energy_ = out_.energy;
  F = out_.force;
  if (gc_.on()) {
    Points g = Points::Zero(F.rows(), 3);
    energy_ += add_global_constraints(*measure_, gc_, X, g, tmp_);
    F -= g;
  }
}

void ShellStructure::set_global_constraints(double k_area, double k_volume) {
  gc_ = {k_area, k_volume, 0, 0};
  if (!gc_.on()) return measure_.reset();
  measure_ = std::make_unique<shell::EnclosedVolume>(model_.reference());
  gc_.A0 = measure_->area(model_.reference().x);
  gc_.V0 = measure_->volume(model_.reference().x);
}

const Eigen::SparseMatrix<double>* ShellStructure::stiffness(const Points& X) {
  const profile::Scope prof(profile::kShell);
  return &model_.tangent(X);
}

bool ShellStructure::element_tensions(const Points& X, std::vector<ElementTension>& out) const {
  out.clear();
  for (const shell::ElementTensions& t : shell::principal_tensions(model_, X)) out.push_back({t.t1, t.t2, t.area});
  return true;
}

}  // namespace capsflow::coupling
