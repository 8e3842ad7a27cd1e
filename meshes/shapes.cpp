#include "meshes/shapes.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "common/error.hpp"

namespace capsflow::meshes {

Shape parse_shape(const std::string& name) {
  if (name == "sphere") return Shape::Sphere;
  if (name == "spheroid") return Shape::Spheroid;
  if (name == "biconcave") return Shape::Biconcave;
  throw Error("--shape: unknown shape '" + name + "' (expected sphere, spheroid or biconcave)");
}

std::string shape_name(Shape s) {
  switch (s) {
    case Shape::Sphere:
      return "sphere";
    case Shape::Spheroid:
      return "spheroid";
    case Shape::Biconcave:
      return "biconcave";
  }
  return "?";
}

static void require_ratio(double ratio) {
  if (!(ratio > 0.0 && ratio <= 1.0))
    throw Error("--ratio: the aspect ratio b/a must be in (0, 1], got " + std::to_string(ratio));
}

double spheroid_radius(double ratio) {
  require_ratio(ratio);
  return std::cbrt(1.0 / ratio);
}

// V = 2 pi int_0^1 r sqrt(1 - r^2) (C0 + C1 r^2 + C2 r^4) dr; with u = r^2 each term is
// (1/2) B(k + 1, 3/2) = 1/3, 2/15, 8/105.
double biconcave_unit_volume(const BiconcaveCoeffs& c) {
  return M_PI * (2.0 * c.C0 / 3.0 + 4.0 * c.C1 / 15.0 + 16.0 * c.C2 / 105.0);
}

double biconcave_radius(const BiconcaveCoeffs& c) {
  const double v1 = biconcave_unit_volume(c);
  if (!(v1 > 0)) throw Error("biconcave coefficients give a non-positive volume");
  return std::cbrt(4.0 * M_PI / 3.0 / v1);
}

Eigen::Vector3d spheroid_point(const Eigen::Vector3d& p, double ratio) {
  const double R = spheroid_radius(ratio);
  const Eigen::Vector3d u = p.normalized();
  return {R * u.x(), R * u.y(), ratio * R * u.z()};
}

// Eq. (74): z = +-0.5 R sqrt(1 - r^2)(C0 + C1 r^2 + C2 r^4); on the unit sphere sqrt(1 - r^2) = |z0|
// with the sign of z0, so z = 0.5 R z0 (...) — a smooth map of the whole sphere.
Eigen::Vector3d biconcave_point(const Eigen::Vector3d& p, const BiconcaveCoeffs& c) {
  const double R = biconcave_radius(c);
  const Eigen::Vector3d u = p.normalized();
  const double r2 = u.x() * u.x() + u.y() * u.y();
  return {R * u.x(), R * u.y(), 0.5 * R * u.z() * (c.C0 + c.C1 * r2 + c.C2 * r2 * r2)};
}

Eigen::Matrix3d rotation_about_y(double theta0) {
  // Right-handed rotation about y by -theta0: (1,0,0) -> (cos, 0, sin).
  return Eigen::AngleAxisd(-theta0, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

void map_to_spheroid(SurfaceMesh& m, double ratio) {
  require_ratio(ratio);
  for (int i = 0; i < m.num_nodes(); ++i)
    m.x.row(i) = spheroid_point(m.x.row(i).transpose(), ratio).transpose();
}

void map_to_biconcave(SurfaceMesh& m, const BiconcaveCoeffs& c) {
  for (int i = 0; i < m.num_nodes(); ++i) m.x.row(i) = biconcave_point(m.x.row(i).transpose(), c).transpose();
}

void rotate_about_y(SurfaceMesh& m, double theta0) {
  if (!std::isfinite(theta0)) throw Error("--theta0: must be finite");
  const Eigen::Matrix3d Q = rotation_about_y(theta0);
  for (int i = 0; i < m.num_nodes(); ++i) m.x.row(i) = (Q * m.x.row(i).transpose()).transpose();
}

Eigen::Vector3d project_to_shape(const Eigen::Vector3d& p, Shape s, double ratio, const BiconcaveCoeffs& c) {
  const double rho = std::hypot(p.x(), p.y());
  const double cphi = rho > 0 ? p.x() / rho : 1.0, sphi = rho > 0 ? p.y() / rho : 0.0;
  // The meridian (rho(psi), z(psi)) is the map of the unit-sphere point (sin psi, 0, cos psi).
  auto point = [&](double psi) -> Eigen::Vector3d {
    const Eigen::Vector3d u(std::sin(psi), 0.0, std::cos(psi));
    return s == Shape::Spheroid    ? spheroid_point(u, ratio)
           : s == Shape::Biconcave ? biconcave_point(u, c)
                                   : u;
  };
  auto dist2 = [&](double psi) {
    const Eigen::Vector3d q = point(psi);
    return (q.x() - rho) * (q.x() - rho) + (q.z() - p.z()) * (q.z() - p.z());
  };
  const int n = 256;  // coarse search, then golden section on the bracketing interval
  int best = 0;
  double dbest = dist2(0.0);
  for (int i = 1; i <= n; ++i)
    if (const double d = dist2(M_PI * i / n); d < dbest) dbest = d, best = i;
  double a = M_PI * std::max(best - 1, 0) / n, b = M_PI * std::min(best + 1, n) / n;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = dist2(x1), f2 = dist2(x2);
  while (b - a > 1e-15) {
    if (f1 < f2)
      b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = dist2(x1);
    else
      a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = dist2(x2);
  }
  const Eigen::Vector3d q = point(0.5 * (a + b));
  return {q.x() * cphi, q.x() * sphi, q.z()};
}

void project_to_shape(SurfaceMesh& m, Shape s, double ratio, const BiconcaveCoeffs& c) {
  if (s == Shape::Spheroid) require_ratio(ratio);
  for (int i = 0; i < m.num_nodes(); ++i)
    m.x.row(i) = project_to_shape(m.x.row(i).transpose(), s, ratio, c).transpose();
}

double oblate_spheroid_area(double A, double c) {
  if (!(A > 0 && c > 0 && c <= A)) throw Error("oblate_spheroid_area: need 0 < c <= A");
  const double e2 = 1.0 - c * c / (A * A);
  if (e2 < 1e-12) return 4.0 * M_PI * A * A * (1.0 - e2 / 3.0);  // series near the sphere
  const double e = std::sqrt(e2), q = c / A;
  // atanh(e) = log((1 + e) / q) since 1 - e = q^2 / (1 + e): no cancellation in the flat limit.
  return 2.0 * M_PI * A * A * (1.0 + q * q / e * std::log((1.0 + e) / q));
}

SurfaceMesh make_shape(const ShapeSpec& spec) {
  SurfaceMesh m = make_sphere(spec.base, spec.refine, 1.0);
  switch (spec.shape) {
    case Shape::Sphere:
      break;
    case Shape::Spheroid:
      map_to_spheroid(m, spec.ratio);
      m.source = "spheroid b/a=" + std::to_string(spec.ratio) + " from " + m.source;
      break;
    case Shape::Biconcave:
      map_to_biconcave(m);
      m.source = "biconcave disc from " + m.source;
      break;
  }
  if (spec.theta0 != 0.0) rotate_about_y(m, spec.theta0);
  return m;
}

}  // namespace capsflow::meshes
