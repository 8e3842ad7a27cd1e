#include "coupling/bodies/subdivision_structure.hpp"

#include "common/error.hpp"

namespace capsflow::coupling {

MarkerChoice parse_marker_choice(const std::string& s) {
  if (s == "control") return MarkerChoice::Control;
  if (s == "limit") return MarkerChoice::Limit;
  throw Error("shell.markers: expected control or limit, got '" + s + "'");
}

SubdivisionStructure::SubdivisionStructure(const meshes::ControlMesh& control, const shell::ShellOptions& opt,
                                           MarkerChoice markers)
    : shell_(control, opt), markers_(markers), sampling_(meshes::sample_limit_surface(shell_.surface())) {
  X0_ = control.x;
  if (markers_ == MarkerChoice::Limit) {
    L_ = meshes::limit_point_matrix(control);
    lu_.compute(L_);
    const Eigen::SparseMatrix<double> Lt = L_.transpose();
    lut_.compute(Lt);
    if (lu_.info() != Eigen::Success || lut_.info() != Eigen::Success)
      throw Error(control.source, 0, "limit-point matrix is singular");
    X0_ = L_ * control.x;
  }
}

Points SubdivisionStructure::control_points(const Points& X) const {
  if (markers_ == MarkerChoice::Control) return X;
  const Eigen::MatrixXd rhs = X;
  const Eigen::MatrixXd c = lu_.solve(rhs);
  return c;
}

void SubdivisionStructure::force(const Points& X, Points& F) {
  if (markers_ == MarkerChoice::Control) {
    energy_ = shell_.internal_force(X, F);
    if (gc_.on()) energy_ += add_global_constraints(*measure_, gc_, X, F, tmp_);
    F = -F;
    return;
  }
  const Points c = control_points(X);
  energy_ = shell_.internal_force(c, fc_);
  if (gc_.on()) energy_ += add_global_constraints(*measure_, gc_, c, fc_, tmp_);
  const Eigen::MatrixXd rhs = -fc_;
  const Eigen::MatrixXd f = lut_.solve(rhs);
  F = f;
}

void SubdivisionStructure::set_global_constraints(double k_area, double k_volume) {
  gc_ = {k_area, k_volume, 0, 0};
  if (!gc_.on()) return measure_.reset();
  measure_ = std::make_unique<shell::SubdivisionVolume>(shell_);
  const Points& c0 = shell_.reference_positions();
  gc_.A0 = measure_->area(c0);
  gc_.V0 = measure_->volume(c0);
}

const Eigen::SparseMatrix<double>* SubdivisionStructure::stiffness(const Points& X) {
  return &shell_.tangent(control_points(X));
}

void SubdivisionStructure::surface_positions(const Points& X, Points& P) const { P = sampling_.P * control_points(X); }

}  // namespace capsflow::coupling
