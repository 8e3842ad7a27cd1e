#include "coupling/bodies/stresslet.hpp"

namespace capsflow::coupling {

Eigen::Matrix3d force_stresslet(const Points& X, const Points& F, const Eigen::Vector3d& c) {
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (Eigen::Index I = 0; I < X.rows(); ++I) S -= F.row(I).transpose() * (X.row(I).transpose() - c).transpose();
  return 0.5 * (S + S.transpose());
}

Eigen::Matrix3d contrast_stresslet(const Points& U, const Points& n_area, double mu, double lambda) {
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (Eigen::Index q = 0; q < U.rows(); ++q) {
    const Eigen::Matrix3d un = U.row(q).transpose() * n_area.row(q);
    S -= mu * (1 - lambda) * (un + un.transpose());
  }
  return S;
}

}  // namespace capsflow::coupling
