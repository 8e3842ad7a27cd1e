// Area, volume, centroid and inertia on the quadratic surface: convergence to the exact values at
// the rate quadratic elements give (orders measured and printed), exactness where it must hold.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <Eigen/Geometry>

#include "meshes/geometry.hpp"
#include "meshes/p2_basis.hpp"
#include "meshes/shapes.hpp"
#include "meshes/sphere.hpp"
#include "meshes/triangle_quadrature.hpp"

using namespace capsflow::meshes;

namespace {

struct Errors {
  std::vector<double> h, area, volume;
};

// Observed order between successive refinements (h halves).
std::vector<double> orders(const std::vector<double>& e) {
  std::vector<double> p;
  for (std::size_t i = 1; i < e.size(); ++i) p.push_back(std::log2(e[i - 1] / e[i]));
  return p;
}

std::string show(const std::vector<double>& v) {
  std::string s;
  char buf[32];
  for (double x : v) {
    std::snprintf(buf, sizeof buf, " %.3g", x);
    s += buf;
  }
  return s;
}

Errors sweep(SphereBase base, int kmax, double ratio) {
  Errors r;
  const double R = spheroid_radius(ratio);
  const double A = ratio == 1.0 ? 4 * M_PI : oblate_spheroid_area(R, ratio * R);
  for (int k = 1; k <= kmax; ++k) {
    ShapeSpec s;
    s.shape = ratio == 1.0 ? Shape::Sphere : Shape::Spheroid;
    s.ratio = ratio;
    s.base = base;
    s.refine = k;
    const SurfaceMesh m = make_shape(s);
    r.area.push_back(std::abs(surface_area(m) - A) / A);
    r.volume.push_back(std::abs(enclosed_volume(m) - 4 * M_PI / 3) / (4 * M_PI / 3));
  }
  return r;
}

double min_of(const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
}

}  // namespace

TEST_CASE("sphere area and volume converge at fourth order (octahedron K=1..5, icosahedron K=1..4)") {
  for (auto [base, kmax, name] : {std::tuple{SphereBase::Octahedron, 5, std::string("octa")},
                                  std::tuple{SphereBase::Icosahedron, 4, std::string("icosa")}}) {
    const Errors e = sweep(base, kmax, 1.0);
    const auto pa = orders(e.area), pv = orders(e.volume);
    MESSAGE(name << " sphere: area rel. errors" << show(e.area) << "; orders" << show(pa));
    MESSAGE(name << " sphere: volume rel. errors" << show(e.volume) << "; orders" << show(pv));
    // Asymptotic orders (the last two refinements).
    for (std::size_t i = pa.size() - 2; i < pa.size(); ++i) {
      CHECK(pa[i] > 3.8);
      CHECK(pa[i] < 4.2);
      CHECK(pv[i] > 3.8);
      CHECK(pv[i] < 4.2);
    }
  }
}

TEST_CASE("spheroid b/a = 0.5 area and volume converge at fourth order") {
  const Errors e = sweep(SphereBase::Icosahedron, 4, 0.5);
  const auto pa = orders(e.area), pv = orders(e.volume);
  MESSAGE("icosa spheroid 0.5: area rel. errors" << show(e.area) << "; orders" << show(pa));
  MESSAGE("icosa spheroid 0.5: volume rel. errors" << show(e.volume) << "; orders" << show(pv));
  CHECK(min_of({pa.end() - 2, pa.end()}) > 3.8);
  CHECK(min_of({pv.end() - 2, pv.end()}) > 3.8);
}

TEST_CASE("volume is exact for the quadratic surface: degree-4 rule equals a degree-10 rule") {
  ShapeSpec s;
  s.shape = Shape::Biconcave;
  s.refine = 2;
  s.theta0 = 0.3;
  SurfaceMesh m = make_shape(s);
  m.x.col(0).array() += 0.7;  // volume does not depend on the origin
  double V10 = 0;
  // (1/3) int x . (a1 x a2) with the collapsed 6x6 Gauss rule (degree 10)
  const P2Basis b;
  for (int e = 0; e < m.num_elements(); ++e) {
    const auto X = m.element_nodes(e);
    for (const auto& q : collapsed_gauss_rule(6).points) {
      const P2Values v = b.eval(q.xi1, q.xi2);
      Eigen::Vector3d x = Eigen::Vector3d::Zero(), a1 = x, a2 = x;
      for (int I = 0; I < 6; ++I) {
        x += v.N[I] * X.row(I).transpose();
        a1 += v.dN[0][I] * X.row(I).transpose();
        a2 += v.dN[1][I] * X.row(I).transpose();
      }
      V10 += q.w * x.dot(a1.cross(a2)) / 3;
    }
  }
  CHECK(enclosed_volume(m) == doctest::Approx(V10).epsilon(1e-13));
  CHECK(enclosed_volume(m) == doctest::Approx(4 * M_PI / 3).epsilon(2e-3));  // volume-normalised shape
}

TEST_CASE("sphere inertia is (2/5) M R^2 I with M = V, centroid at the centre") {
  SurfaceMesh m = make_sphere(SphereBase::Icosahedron, 4);
  const Eigen::Vector3d shift(0.3, -1.2, 2.5);
  m.x.rowwise() += shift.transpose();
  const MassProperties p = mass_properties(m);
  CHECK((p.centroid - shift).norm() < 1e-12);
  const double V = 4 * M_PI / 3;
  const Eigen::Matrix3d J = p.inertia;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      CHECK(J(i, j) == doctest::Approx(i == j ? 0.4 * V : 0.0).epsilon(1e-5).scale(0.4 * V));
  CHECK((inertia_tensor(m) - J).norm() < 1e-12);
  // Same tensor from the discrete volume: relative differences at the level of the mesh error.
  CHECK(J.trace() / 3 == doctest::Approx(0.4 * p.volume).epsilon(2e-5));
}

TEST_CASE("equal-inertia ellipsoid of a rotated spheroid recovers its semi-axes and axes") {
  ShapeSpec s;
  s.shape = Shape::Spheroid;
  s.ratio = 0.5;
  s.refine = 4;
  s.theta0 = M_PI / 6;
  const SurfaceMesh m = make_shape(s);
  const InertiaEllipsoid E = equal_inertia_ellipsoid(m);
  const double R = spheroid_radius(0.5);
  CHECK(E.semi_axes(0) == doctest::Approx(R).epsilon(1e-5));
  CHECK(E.semi_axes(1) == doctest::Approx(R).epsilon(1e-5));
  CHECK(E.semi_axes(2) == doctest::Approx(0.5 * R).epsilon(1e-5));
  // The short axis is the rotated z axis, (-sin, 0, cos).
  const Eigen::Vector3d c(-std::sin(s.theta0), 0, std::cos(s.theta0));
  CHECK(std::abs(E.axes.col(2).dot(c)) == doctest::Approx(1.0).epsilon(1e-9));
  // A prescribed tensor: S = (4 pi / 15) abc diag(a^2, b^2, c^2).
  const double a = 2, b = 1.5, cc = 0.5, k = 4 * M_PI / 15 * a * b * cc;
  const InertiaEllipsoid F = equal_inertia_ellipsoid(
      Eigen::Vector3d(k * b * b, k * cc * cc, k * a * a).asDiagonal().toDenseMatrix());
  CHECK(F.semi_axes(0) == doctest::Approx(a));
  CHECK(F.semi_axes(1) == doctest::Approx(b));
  CHECK(F.semi_axes(2) == doctest::Approx(cc));
  CHECK(std::abs(F.axes(2, 0)) == doctest::Approx(1.0));
}

TEST_CASE("oblate spheroid exact area formula") {
  CHECK(oblate_spheroid_area(1, 1) == doctest::Approx(4 * M_PI));
  CHECK(oblate_spheroid_area(1, 1 - 1e-9) == doctest::Approx(4 * M_PI).epsilon(1e-8));
  // The flat limit: two discs of area pi.
  CHECK(oblate_spheroid_area(1, 1e-9) == doctest::Approx(2 * M_PI).epsilon(1e-6));
  // Continuity across the series branch and against a quadrature of the surface of revolution.
  const double A = 1.3, c = 0.4;
  double S = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {  // S = 2 pi int_0^pi A sin t sqrt(A^2 cos^2 t + c^2 sin^2 t) dt (midpoint)
    const double t = (i + 0.5) * M_PI / n;
    S += 2 * M_PI * A * std::sin(t) * std::hypot(A * std::cos(t), c * std::sin(t)) * M_PI / n;
  }
  CHECK(oblate_spheroid_area(A, c) == doctest::Approx(S).epsilon(1e-8));
}

TEST_CASE(
    "mass properties: bitwise the same on 1 and 2 threads, and the single-rule pass agrees with the separate "
    "integrals") {
#ifdef _OPENMP
  SurfaceMesh m = make_sphere(SphereBase::Icosahedron, 5);  // 5120 elements: the parallel path
  for (int i = 0; i < m.num_nodes(); ++i) m.x(i, 0) *= 1.0 + 0.3 * std::sin(double(i));  // not symmetric
  MassProperties p[2];
  const int saved = omp_get_max_threads();
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    p[t] = mass_properties(m);
  }
  omp_set_num_threads(saved);
  CHECK(p[0].area == p[1].area);
  CHECK(p[0].volume == p[1].volume);
  CHECK(p[0].centroid == p[1].centroid);
  CHECK(p[0].second_moment == p[1].second_moment);
  // one degree-8 rule for the polynomial integrands = their own lower-degree rules, to round-off
  CHECK(p[0].volume == doctest::Approx(enclosed_volume(m)).epsilon(1e-13));
  CHECK((p[0].centroid - volume_centroid(m)).norm() < 1e-13);
  CHECK((p[0].second_moment - second_moment(m)).norm() < 1e-13 * p[0].second_moment.norm());
#endif
}
