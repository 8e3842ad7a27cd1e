// Shape maps: volume normalisation (analytic and on the mesh), nodes on the exact surface,
// rotation about y, bad arguments.
#include <doctest/doctest.h>

#include <cmath>

#include "common/error.hpp"
#include "meshes/geometry.hpp"
#include "meshes/shapes.hpp"

using namespace capsflow::meshes;

TEST_CASE("spheroid and biconcave radii give the unit-sphere volume") {
  CHECK(spheroid_radius(1.0) == doctest::Approx(1.0));
  CHECK(std::pow(spheroid_radius(0.3), 3) * 0.3 == doctest::Approx(1.0));
  // Biconcave volume by an independent quadrature of 2 pi int r * 2 z(r) dr, z from eq. (74), R = 1.
  const BiconcaveCoeffs c;
  double V = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {  // substitution r = sin(t) removes the sqrt singularity at r = 1
    const double t = (i + 0.5) * (M_PI / 2) / n, r = std::sin(t), r2 = r * r;
    const double z = 0.5 * std::cos(t) * (c.C0 + c.C1 * r2 + c.C2 * r2 * r2);
    V += 2 * M_PI * r * 2 * z * std::cos(t) * (M_PI / 2) / n;
  }
  CHECK(biconcave_unit_volume() == doctest::Approx(V).epsilon(1e-9));
  const double R = biconcave_radius();
  CHECK(R * R * R * V == doctest::Approx(4 * M_PI / 3).epsilon(1e-9));
  MESSAGE("biconcave R = " << R);
}

TEST_CASE("mapped meshes: nodes on the exact surface, volume 4 pi / 3 to discretisation error") {
  for (Shape sh : {Shape::Spheroid, Shape::Biconcave}) {
    ShapeSpec s;
    s.shape = sh;
    s.ratio = 0.3;
    s.refine = 4;
    const SurfaceMesh m = make_shape(s);
    CAPTURE(shape_name(sh));
    const double R = sh == Shape::Spheroid ? spheroid_radius(0.3) : biconcave_radius();
    const BiconcaveCoeffs c;
    for (int i = 0; i < m.num_nodes(); ++i) {
      const Eigen::Vector3d x = m.x.row(i);
      if (sh == Shape::Spheroid) {
        const double c2 = 0.3 * R;
        CHECK((x.x() * x.x() + x.y() * x.y()) / (R * R) + x.z() * x.z() / (c2 * c2) == doctest::Approx(1.0));
      } else {  // |z| = 0.5 R sqrt(1 - r^2)(C0 + C1 r^2 + C2 r^4), r = rho / R
        const double r2 = (x.x() * x.x() + x.y() * x.y()) / (R * R);
        const double z = 0.5 * R * std::sqrt(std::max(0.0, 1 - r2)) * (c.C0 + c.C1 * r2 + c.C2 * r2 * r2);
        CHECK(std::abs(x.z()) == doctest::Approx(z).epsilon(1e-7).scale(R));
      }
    }
    CHECK(enclosed_volume(m) == doctest::Approx(4 * M_PI / 3).epsilon(1e-3));
  }
}

TEST_CASE("rotation by theta0 about y tilts the x axis towards +z and keeps the volume") {
  const Eigen::Matrix3d Q = rotation_about_y(M_PI / 4);
  const Eigen::Vector3d ex = Q * Eigen::Vector3d::UnitX();
  CHECK(ex.x() == doctest::Approx(std::sqrt(0.5)));
  CHECK(ex.z() == doctest::Approx(std::sqrt(0.5)));
  CHECK((Q * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY()).norm() < 1e-15);
  ShapeSpec s;
  s.shape = Shape::Spheroid;
  s.ratio = 0.5;
  s.refine = 2;
  const double V0 = enclosed_volume(make_shape(s));
  s.theta0 = M_PI / 4;
  const SurfaceMesh m = make_shape(s);
  CHECK(enclosed_volume(m) == doctest::Approx(V0).epsilon(1e-13));
  // the equatorial rim point (R, 0, 0) went to R (cos, 0, sin)
  const double R = spheroid_radius(0.5);
  bool found = false;
  for (int i = 0; i < m.num_nodes(); ++i) found |= (m.x.row(i).transpose() - R * ex).norm() < 1e-12;
  CHECK(found);
}

TEST_CASE("projection onto the exact surface: fixed points on it, pulls nearby points onto it") {
  for (Shape sh : {Shape::Spheroid, Shape::Biconcave}) {
    CAPTURE(shape_name(sh));
    ShapeSpec s;
    s.shape = sh;
    s.ratio = 0.4;
    s.refine = 2;
    const SurfaceMesh m = make_shape(s);
    SurfaceMesh q = m;
    project_to_shape(q, sh, 0.4);
    CHECK((q.x - m.x).cwiseAbs().maxCoeff() < 1e-9);
    // push points off the surface radially by 1 %: they come back to the surface (same map)
    SurfaceMesh p = m;
    p.x *= 1.01;
    project_to_shape(p, sh, 0.4);
    for (int i = 0; i < p.num_nodes(); ++i) {
      const Eigen::Vector3d y = p.x.row(i);
      const Eigen::Vector3d back = project_to_shape(y, sh, 0.4);
      CHECK((back - y).norm() < 1e-9);
      CHECK((y - m.x.row(i).transpose()).norm() < 0.05);
    }
  }
}

TEST_CASE("shape arguments are checked") {
  CHECK(parse_shape("biconcave") == Shape::Biconcave);
  CHECK_THROWS_WITH_AS(parse_shape("cube"), doctest::Contains("--shape"), capsflow::Error);
  CHECK_THROWS_WITH_AS(spheroid_radius(0.0), doctest::Contains("--ratio"), capsflow::Error);
  CHECK_THROWS_WITH_AS(spheroid_radius(1.5), doctest::Contains("--ratio"), capsflow::Error);
  CHECK_THROWS_AS(spheroid_radius(std::nan("")), capsflow::Error);
}
