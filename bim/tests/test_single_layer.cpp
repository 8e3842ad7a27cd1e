// The single-layer operator against the exact rigid-body solutions of a sphere (radius a, mu):
// uniform traction f gives translation 2 a f / (3 mu); f = 3 mu Omega x n gives rotation Omega x x;
// a uniform normal traction (pressure) gives no velocity. The errors fall with refinement.
#include <doctest/doctest.h>

#include <cmath>

#include "bim/single_layer.hpp"
#include "bim/surface_density.hpp"
#include "coupling/bodies/body.hpp"
#include "coupling/bodies/shell_structure.hpp"
#include "meshes/sphere.hpp"

using namespace capsflow;

namespace {

struct Errors {
  double translate = 0, rotate = 0, pressure = 0;
};

Errors sphere_errors(int refine, const bim::SingleLayerOptions& opt = {}) {
  const double a = 1.3, mu = 0.7;
  const meshes::SurfaceMesh m = meshes::make_sphere(meshes::SphereBase::Icosahedron, refine, a);
  const bim::SingleLayer S(m, opt);
  const int n = m.num_nodes();
  const Eigen::Vector3d f0(0.3, -0.2, 0.5), Om(0.2, 0.7, -0.4);
  meshes::Points ft(n, 3), fr(n, 3), fp(n, 3), u;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d nrm = m.x.row(i).transpose() / a;
    ft.row(i) = f0.transpose();
    fr.row(i) = (3 * mu * Om.cross(nrm)).transpose();
    fp.row(i) = nrm.transpose();
  }
  Errors err;
  S.velocity(m.x, ft, mu, u);
  for (int i = 0; i < n; ++i)
    err.translate = std::max(err.translate, (u.row(i).transpose() - 2 * a * f0 / (3 * mu)).norm());
  err.translate /= (2 * a * f0 / (3 * mu)).norm();
  S.velocity(m.x, fr, mu, u);
  for (int i = 0; i < n; ++i)
    err.rotate = std::max(err.rotate, (u.row(i).transpose() - Om.cross(m.x.row(i).transpose())).norm());
  err.rotate /= Om.norm() * a;
  S.velocity(m.x, fp, mu, u);
  for (int i = 0; i < n; ++i) err.pressure = std::max(err.pressure, u.row(i).norm());
  err.pressure /= a / mu;  // velocity scale of a unit traction
  return err;
}

}  // namespace

TEST_CASE("single layer: rigid translation, rotation and pressure of a sphere, converging") {
  const Errors e2 = sphere_errors(2), e3 = sphere_errors(3);
  MESSAGE("642 nodes: translate " << e2.translate << " rotate " << e2.rotate << " pressure " << e2.pressure);
  MESSAGE("2562 nodes: translate " << e3.translate << " rotate " << e3.rotate << " pressure " << e3.pressure);
  CHECK(e2.translate < 2e-4);
  CHECK(e2.rotate < 2e-4);
  CHECK(e2.pressure < 2e-4);
  CHECK(e3.translate < e2.translate / 4);  // at least second order in the node spacing
  CHECK(e3.rotate < e2.rotate / 4);
  CHECK(e3.pressure < e2.pressure / 4);
}

TEST_CASE("single layer: the default rules against a much finer quadrature") {
  // On a fixed mesh the exact single layer of the P2 density is approached as the rules are refined;
  // the default options must be close to the fine ones and far closer than a crude choice.
  const meshes::SurfaceMesh m = meshes::make_sphere(meshes::SphereBase::Icosahedron, 2, 1.0);
  const int n = m.num_nodes();
  meshes::Points f(n, 3), u_def, u_crude, u_fine;
  for (int i = 0; i < n; ++i) {  // a smooth, non-rigid density
    const Eigen::Vector3d x = m.x.row(i).transpose();
    f.row(i) << x.y() * x.z() + 0.3, std::sin(2 * x.x()), x.x() * x.x() - x.z();
  }
  bim::SingleLayerOptions crude, fine;
  crude.duffy_points = 3;
  crude.near_factor = 0.5;  // the target's own elements still get the (crude) Duffy rule
  fine.duffy_points = 24;
  fine.near_factor = 8;
  fine.far_degree = 10;
  bim::SingleLayer(m).velocity(m.x, f, 1.0, u_def);
  bim::SingleLayer(m, crude).velocity(m.x, f, 1.0, u_crude);
  bim::SingleLayer(m, fine).velocity(m.x, f, 1.0, u_fine);
  const double scale = u_fine.cwiseAbs().maxCoeff();
  const double e_def = (u_def - u_fine).cwiseAbs().maxCoeff() / scale;
  const double e_crude = (u_crude - u_fine).cwiseAbs().maxCoeff() / scale;
  MESSAGE("relative difference to the fine rules: default " << e_def << ", crude " << e_crude);
  CHECK(e_def < 1e-5);
  CHECK(e_crude > 10 * e_def);
}

#ifdef _OPENMP
#include <omp.h>
TEST_CASE("single layer: the same velocities on 1 and 2 threads, bit for bit") {
  const meshes::SurfaceMesh m = meshes::make_sphere(meshes::SphereBase::Icosahedron, 2, 1.0);
  meshes::Points f = m.x, u1, u2;
  f.col(0) = m.x.col(1).array() * m.x.col(2).array();
  const bim::SingleLayer S(m);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  S.velocity(m.x, f, 1.0, u1);
  omp_set_num_threads(2);
  S.velocity(m.x, f, 1.0, u2);
  omp_set_num_threads(saved);
  CHECK((u1 - u2).cwiseAbs().maxCoeff() == 0.0);
}
#endif

TEST_CASE("single layer: the membrane's load dissipates (sign of the force)") {
  // An ellipsoidally stretched shell relaxes: the power of its load on the fluid, sum F_I . u_I with
  // u the single layer of the load's density, is positive (the single layer is positive definite;
  // with the force's sign flipped it would be negative).
  const meshes::SurfaceMesh m = meshes::make_sphere(meshes::SphereBase::Icosahedron, 2, 1.0);
  coupling::Scene sc;
  sc.body().refine = 2;
  coupling::ShellStructure shell(m, coupling::body_shell_options(sc.body().shell));
  meshes::Points X = m.x, F, f, u;
  X.col(0) *= 1.2;
  X.col(2) /= 1.2;
  shell.force(X, F);
  bim::SurfaceDensity d(m);
  d.density(X, F, f);
  bim::SingleLayer(m).velocity(X, f, 1.0, u);
  const double power = (F.array() * u.array()).sum();
  MESSAGE("power " << power << ", |F| " << F.norm() << ", |u| " << u.norm());
  CHECK(power > 0.1 * F.norm() * u.norm() / std::sqrt(double(m.num_nodes())));
  // the capsule contracts along x and extends along z: u_x x < 0 on average
  CHECK((u.col(0).array() * X.col(0).array()).sum() < 0);
}

namespace {

// The exact single layer of a sphere (radius a, centre 0, viscosity mu) at an exterior point x:
// uniform density f0: the flow past a sphere translating with U = 2 a f0 / (3 mu),
//   u = (3a/4)(U/r + (U.x) x/r^3) + (a^3/4)(U/r^3 - 3 (U.x) x/r^5);
// density 3 mu Omega x n: the rotlet u = (a/r)^3 Omega x x.
Eigen::Vector3d translating(const Eigen::Vector3d& x, const Eigen::Vector3d& U, double a) {
  const double r = x.norm(), ux = U.dot(x);
  return 0.75 * a * (U / r + ux * x / std::pow(r, 3)) + 0.25 * std::pow(a, 3) * (U / std::pow(r, 3) - 3 * ux * x / std::pow(r, 5));
}

struct OffSurface {
  double translate = 0, rotate = 0;  // largest error over the targets, relative to |U| and |Omega| a
};

// Targets at distance d from the sphere (radius 1, 642 nodes) in 24 directions (none through a node).
OffSurface off_surface_errors(double d, const bim::SingleLayerOptions& opt, int refine = 2) {
  const double a = 1.0, mu = 1.0;
  const meshes::SurfaceMesh m = meshes::make_sphere(meshes::SphereBase::Icosahedron, refine, a);
  const int n = m.num_nodes();
  const Eigen::Vector3d f0(0.3, -0.2, 0.5), Om(0.2, 0.7, -0.4), U = 2 * a * f0 / (3 * mu);
  meshes::Points ft(n, 3), fr(n, 3), targets(24, 3), u;
  for (int i = 0; i < n; ++i) {
    ft.row(i) = f0.transpose();
    fr.row(i) = (3 * mu * Om.cross(m.x.row(i).transpose() / a)).transpose();
  }
  for (int k = 0; k < 24; ++k) {  // a spiral of directions
    const double z = -1 + (2 * k + 1) / 24.0, phi = 2.39996 * k + 0.1;
    targets.row(k) = (a + d) * Eigen::RowVector3d(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
  }
  OffSurface e;
  const bim::SingleLayer S(m, opt);
  S.velocity_at(m.x, ft, mu, targets, u);
  for (int k = 0; k < 24; ++k)
    e.translate = std::max(e.translate, (u.row(k).transpose() - translating(targets.row(k).transpose(), U, a)).norm() / U.norm());
  S.velocity_at(m.x, fr, mu, targets, u);
  for (int k = 0; k < 24; ++k) {
    const Eigen::Vector3d x = targets.row(k).transpose();
    e.rotate = std::max(e.rotate, (u.row(k).transpose() - std::pow(a / x.norm(), 3) * Om.cross(x)).norm() / (Om.norm() * a));
  }
  return e;
}

}  // namespace

TEST_CASE("single layer off the surface: converges as the near split is refined, down to d = 0.05a") {
  // Targets at distance d from a sphere (642 nodes) with a smooth density. Against much finer rules
  // on the same mesh (near factor 16, 16 levels, far degree 10) the quadrature error falls by an
  // order of magnitude per doubling of the near factor, whatever d (the parts shrink with d); without
  // the split (near factor 0.01: the far rule everywhere) it grows as d falls. Against the exact
  // layers of a translating and a rotating sphere the error is the mesh's (fourth order).
  const meshes::SurfaceMesh m = meshes::make_sphere(meshes::SphereBase::Icosahedron, 2, 1.0);
  const int n = m.num_nodes();
  meshes::Points f(n, 3), targets(24, 3);
  for (int i = 0; i < n; ++i) {  // a smooth, non-rigid density
    const Eigen::Vector3d x = m.x.row(i).transpose();
    f.row(i) << x.y() * x.z() + 0.3, std::sin(2 * x.x()), x.x() * x.x() - x.z();
  }
  for (double d : {0.3, 0.1, 0.05, 0.02}) {
    CAPTURE(d);
    for (int k = 0; k < 24; ++k) {
      const double z = -1 + (2 * k + 1) / 24.0, phi = 2.39996 * k + 0.1;
      targets.row(k) = (1 + d) * Eigen::RowVector3d(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
    }
    bim::SingleLayerOptions ref;
    ref.near_factor = 16;
    ref.max_level = 16;
    ref.far_degree = 10;
    meshes::Points u_ref, u;
    bim::SingleLayer(m, ref).velocity_at(m.x, f, 1.0, targets, u_ref);
    const double scale = u_ref.cwiseAbs().maxCoeff();
    auto error = [&](double nf) {
      bim::SingleLayerOptions o;
      o.near_factor = nf;
      bim::SingleLayer(m, o).velocity_at(m.x, f, 1.0, targets, u);
      return (u - u_ref).cwiseAbs().maxCoeff() / scale;
    };
    const double none = error(0.01), e15 = error(1.5), e3 = error(3), e6 = error(6);
    const OffSurface x2 = off_surface_errors(d, {}), x3 = off_surface_errors(d, {}, 3);
    MESSAGE("d = " << d << ": quadrature error, near factor 1.5 / 3 / 6: " << e15 << " / " << e3 << " / " << e6
                   << ", without the split " << none << "; against the exact layers, 642 nodes: " << x2.translate
                   << " (translation), " << x2.rotate << " (rotation); 2562: " << x3.translate << ", " << x3.rotate);
    CHECK(e3 < 1e-7);  // the default (measured <= 4.7e-8)
    CHECK(e3 < e15 / 5);
    CHECK(e6 < e3 / 4);
    if (d <= 0.1) CHECK(none > 1000 * e3);
    CHECK(std::max(x2.translate, x2.rotate) < 3e-4);
    CHECK(x3.translate < x2.translate / 10);  // (fourth order: 16)
    CHECK(x3.rotate < x2.rotate / 10);
  }
}
