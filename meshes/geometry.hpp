#pragma once
// Geometry of the curved (quadratic) surface x(xi) = sum_I N^I(xi) x_I by Gauss quadrature on each
// element. With n dS = a_1 x a_2 dxi and the divergence theorem:
//   V = (1/3) int x . n dS          (degree 4 in xi: exact with the degree-4 rule)
//   int_V x dV = (1/4) int x (x . n) dS             (degree 6)
//   int_V x x^T dV = (1/5) int x x^T (x . n) dS     (degree 8)
// Area int |a_1 x a_2| dxi is not polynomial: a degree-6 rule by default.
#include <Eigen/Core>

#include "meshes/surface_mesh.hpp"

namespace capsflow::meshes {

double surface_area(const SurfaceMesh& m, int rule_degree = 6);
double enclosed_volume(const SurfaceMesh& m);  // signed: > 0 for outward normals
Eigen::Vector3d volume_centroid(const SurfaceMesh& m);
// S = int_V (x - c)(x - c)^T dV about the point c (default: the centroid).
Eigen::Matrix3d second_moment(const SurfaceMesh& m, const Eigen::Vector3d& c);
Eigen::Matrix3d second_moment(const SurfaceMesh& m);
// Volume inertia tensor (unit density) int_V (|x - c|^2 I - (x - c)(x - c)^T) dV = tr(S) I - S.
Eigen::Matrix3d inertia_tensor(const SurfaceMesh& m);

// The ellipsoid with the same second-moment (inertia) tensor: S = (4 pi / 15) a1 a2 a3 diag(a_i^2)
// in its principal frame. Semi-axes in decreasing order, axes(:, i) the unit direction of a_i.
struct InertiaEllipsoid {
  Eigen::Vector3d semi_axes;
  Eigen::Matrix3d axes;
};
InertiaEllipsoid equal_inertia_ellipsoid(const Eigen::Matrix3d& S);
InertiaEllipsoid equal_inertia_ellipsoid(const SurfaceMesh& m);

// Everything at once (one pass per moment).
struct MassProperties {
  double area = 0, volume = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second_moment = Eigen::Matrix3d::Zero();  // about the centroid
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();        // about the centroid
};
MassProperties mass_properties(const SurfaceMesh& m);

}  // namespace capsflow::meshes
