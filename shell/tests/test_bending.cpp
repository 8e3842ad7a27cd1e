// The direct bending term (B1) on the subdivision shell: closed-form energies of a uniformly
// scaled sphere and of a plate rolled onto a cylinder (with their convergence under refinement),
// rigid motions, force = gradient of the energy and tangent = derivative of the force by
// differences, the modulus acting linearly, and the 6-node element refusing it; the spontaneous
// curvature (B4): the sphere's energy in closed form for any c0, none for the sphere of radius
// 1/c0, force and tangent by differences.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "common/error.hpp"
#include "meshes/control_mesh.hpp"
#include "meshes/sphere.hpp"
#include "shell/shell_model.hpp"
#include "shell/subdivision_shell.hpp"
#include "shell/tests/derivative_checks.hpp"
#include "shell/tests/test_support.hpp"

using namespace capsflow;
using namespace capsflow::shell;
using meshes::Points;

namespace {

meshes::ControlMesh sphere_control(int refine) {
  const meshes::SurfaceMesh m = meshes::make_sphere(meshes::SphereBase::Icosahedron, refine);
  meshes::ControlMesh c = meshes::control_mesh_from(m, true);
  c.x = meshes::interpolating_control_points(c, m.x);
  return c;
}

// A membrane without thickness bending (one point through the thickness) plus the direct term;
// membrane modulus E (0: the bending term alone).
ShellOptions direct(double k_b, double nu_b = 0, double E = 0) {
  ShellOptions o;
  o.material = MooneyRivlin::neo_hookean(E);
  o.thickness_points = 1;
  o.thickness = 0.02;
  o.bending_modulus = k_b;
  o.bending_poisson = nu_b;
  return o;
}


// Relative error of the energy of the sphere scaled by s against 4 pi k_b (s - 1)^2 (1 + nu_b):
// b = s bbar, |bbar|^2 = 2 / R^2, (tr bbar)^2 = 4 / R^2, area 4 pi R^2.
double sphere_error(int refine, double nu_b) {
  const double k_b = 0.7, s = 1.2;
  const meshes::ControlMesh c = sphere_control(refine);
  const SubdivisionShell model(c, direct(k_b, nu_b));
  const double exact = 4 * M_PI * k_b * (s - 1) * (s - 1) * (1 + nu_b);
  return std::abs(model.energy(s * c.x) - exact) / exact;
}

// Relative error of the energy of the unit square plate whose control net is rolled onto a
// cylinder of radius R against k_b / (2 R^2) (b_11 = 1/R, the rest 0, flat reference).
double cylinder_error(int cells, double nu_b) {
  const double k_b = 0.3, R = 0.8;
  const meshes::ControlGrid g = meshes::make_control_grid(cells, cells, 1.0, 1.0);
  const SubdivisionShell model(g.mesh, direct(k_b, nu_b), g.physical);
  Points x = g.mesh.x;
  for (int i = 0; i < x.rows(); ++i) {
    const double X = g.mesh.x(i, 0);
    x(i, 0) = R * std::sin(X / R);
    x(i, 2) = R * (1 - std::cos(X / R));
  }
  const double exact = k_b / (2 * R * R);
  return std::abs(model.energy(x) - exact) / exact;
}

// The sphere of radius R as its own reference with the spontaneous curvature c0 (b0 = -c0 abar):
// b = -abar / R, db = (c0 - 1/R) abar, |db|^2 = 2 (c0 - 1/R)^2, (tr db)^2 = 4 (c0 - 1/R)^2, so
// E = 4 pi R^2 k_b (1 + nu_b) (c0 - 1/R)^2.
double spontaneous_sphere_energy(int refine, double R, double k_b, double nu_b, double c0, Points* f = nullptr) {
  meshes::ControlMesh c = sphere_control(refine);
  c.x *= R;
  ShellOptions o = direct(k_b, nu_b);
  o.spontaneous_curvature = c0;
  const SubdivisionShell model(c, o);
  Points g;
  const double E = model.internal_force(c.x, g);
  if (f) *f = g;
  return E;
}

}  // namespace

TEST_CASE("direct bending: energy of a scaled sphere in closed form, converging with refinement") {
  for (double nu_b : {0.0, 0.5}) {
    const double e1 = sphere_error(1, nu_b), e2 = sphere_error(2, nu_b), e3 = sphere_error(3, nu_b);
    MESSAGE("sphere nu_b = " << nu_b << ": relative errors 162/642/2562 nodes " << e1 << " " << e2 << " " << e3);
    // h halves per level: measured ratios 3.1 then 2.4 (the curvature of the limit surface near
    // the 12 extraordinary vertices converges more slowly than elsewhere): at least first order
    CHECK(e3 < 0.01);
    CHECK(e2 < e1 / 2);
    CHECK(e3 < e2 / 2);
  }
}

TEST_CASE("direct bending: energy of a plate rolled onto a cylinder in closed form, converging") {
  for (double nu_b : {0.0, 1.0}) {
    const double e1 = cylinder_error(4, nu_b), e2 = cylinder_error(8, nu_b), e3 = cylinder_error(16, nu_b);
    MESSAGE("cylinder nu_b = " << nu_b << ": relative errors 4/8/16 cells " << e1 << " " << e2 << " " << e3);
    CHECK(e3 < 0.01);  // regular patches only: second order (measured ratios 4.0 and 4.0)
    CHECK(e2 < e1 / 3);
    CHECK(e3 < e2 / 3);
  }
}

TEST_CASE("direct bending: no energy or force at the reference and under rigid motions") {
  const meshes::ControlMesh c = sphere_control(1);
  const SubdivisionShell model(c, direct(0.5, 0.3, 3.0));
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  Points y = c.x * R.transpose();
  y.rowwise() += Eigen::RowVector3d(1, 0.2, -3);
  Points f0, fy;
  const double E0 = model.internal_force(c.x, f0), Ey = model.internal_force(y, fy);
  const Points x = testing::random_deformation(c.x, 0.1, 3);
  Points fx;
  const double Ex = model.internal_force(x, fx);
  CHECK(Ex > 0);
  CHECK(std::abs(E0) < 1e-12 * Ex);
  CHECK(std::abs(Ey) < 1e-12 * Ex);
  CHECK(f0.cwiseAbs().maxCoeff() < 1e-10 * fx.cwiseAbs().maxCoeff());
  CHECK(fy.cwiseAbs().maxCoeff() < 1e-10 * fx.cwiseAbs().maxCoeff());
  // a rigid motion of a deformed state: the same energy, zero net force and torque
  Points z = x * R.transpose();
  z.rowwise() += Eigen::RowVector3d(1, 0.2, -3);
  CHECK(model.energy(z) == doctest::Approx(Ex).epsilon(1e-12));
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
  for (int i = 0; i < x.rows(); ++i) {
    F += fx.row(i).transpose();
    M += x.row(i).transpose().cross(fx.row(i).transpose());
  }
  CHECK(F.norm() < 1e-12 * fx.cwiseAbs().maxCoeff() * x.rows());
  CHECK(M.norm() < 1e-12 * fx.cwiseAbs().maxCoeff() * x.rows());
}

TEST_CASE("direct bending: force = gradient of the energy, tangent = derivative of the force") {
  const meshes::ControlMesh c = sphere_control(0);
  for (double E : {0.0, 3.0})
    for (double nu_b : {0.0, 0.4}) {
      const SubdivisionShell model(c, direct(0.25, nu_b, E));
      testing::check_derivatives(model, testing::random_deformation(c.x, 0.12, 6), 7);
    }
}

TEST_CASE("direct bending: the modulus acts, linearly, and the 6-node element refuses it") {
  const meshes::ControlMesh c = sphere_control(1);
  const Points x = testing::random_deformation(c.x, 0.1, 11);
  const double E0 = SubdivisionShell(c, direct(0, 0, 3.0)).energy(x);
  const double E1 = SubdivisionShell(c, direct(0.1, 0, 3.0)).energy(x);
  const double E2 = SubdivisionShell(c, direct(0.2, 0, 3.0)).energy(x);
  CHECK(E1 - E0 > 1e-3 * E0);
  CHECK(E2 - E0 == doctest::Approx(2 * (E1 - E0)).epsilon(1e-12));
  Points f0, f1;
  SubdivisionShell(c, direct(0, 0, 3.0)).internal_force(x, f0);
  SubdivisionShell(c, direct(0.1, 0, 3.0)).internal_force(x, f1);
  CHECK((f1 - f0).cwiseAbs().maxCoeff() > 1e-3 * f0.cwiseAbs().maxCoeff());
  CHECK_THROWS_WITH_AS(ShellModel(meshes::make_sphere(meshes::SphereBase::Icosahedron, 1), direct(0.1)),
                       doctest::Contains("C1"), Error);
  CHECK_THROWS_AS(SubdivisionShell(c, direct(-1)), Error);
}

TEST_CASE("direct bending with nu_b = 1/2 and K_b = E h^3 / 9 is the thick shell's bending at the flat state") {
  // linearised at the flat reference the membrane does not see out-of-plane motion: u^T K u / 2 is
  // the bending energy of the field w, by the 3D law through the thickness (3 Simpson points) or
  // by the direct term (B1) on a pure membrane
  const double E = 30, h = 0.02;
  const meshes::ControlGrid g = meshes::make_control_grid(8, 8, 1.0, 1.0);
  ShellOptions thick;
  thick.material = MooneyRivlin::neo_hookean(E);
  thick.thickness = h;
  thick.thickness_points = 3;
  const SubdivisionShell shell(g.mesh, thick, g.physical);
  const SubdivisionShell half(g.mesh, direct(E * h * h * h / 9, 0.5, E), g.physical);
  const SubdivisionShell zero(g.mesh, direct(E * h * h * h / 9, 0.0, E), g.physical);
  const Eigen::MatrixXd K0(shell.tangent(g.mesh.x)), K1(half.tangent(g.mesh.x)), K2(zero.tangent(g.mesh.x));
  for (int mode = 0; mode < 3; ++mode) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(shell.num_dofs());
    for (int i = 0; i < g.mesh.num_vertices(); ++i) {
      const double X = g.mesh.x(i, 0), Y = g.mesh.x(i, 1);
      u(3 * i + 2) = mode == 0 ? X * X : mode == 1 ? X * Y : std::sin(2 * X) * std::cos(3 * Y);
    }
    const double e0 = u.dot(K0 * u), e1 = u.dot(K1 * u), e2 = u.dot(K2 * u);
    CHECK(e1 == doctest::Approx(e0).epsilon(1e-9));
    if (mode != 0) CHECK(std::abs(e2 - e0) > 0.05 * e0);  // (tr db)^2 != |db|^2 off the cylinder
  }
}

TEST_CASE("spontaneous curvature: the energy of a sphere against its own curvature in closed form") {
  const double R = 1.7, k_b = 0.6;
  for (double nu_b : {0.0, 0.5, 1.0})
    for (double c0 : {0.0, 0.5 / R, -1.0 / R, 2.0}) {
      CAPTURE(nu_b);
      CAPTURE(c0);
      const double exact = 4 * M_PI * R * R * k_b * (1 + nu_b) * (c0 - 1 / R) * (c0 - 1 / R);
      // ignoring c0 (b0 = the reference curvature) would give 0; the sign of c0 matters (-1/R: 4x 0's)
      // (measured relative errors 4e-4 to 1.6e-2 on 2562 control points, largest at c0 = 1/(2R))
      CHECK(spontaneous_sphere_energy(3, R, k_b, nu_b, c0) == doctest::Approx(exact).epsilon(0.02));
    }
}

TEST_CASE("spontaneous curvature: a sphere of radius 1/c0 carries no bending energy or force") {
  // E(s) of the sphere scaled by s is 4 pi k_b (1 + nu_b) (s - c0 R)^2 (b = s bbar): with c0 = 1/R
  // no energy and no force along the radial mode, sum f.x = dE/ds = 0; with c0 = 0, 2 E(1).
  const double R = 1.7, k_b = 0.6, nu_b = 0.5;
  Points f0, f2, f3;
  const double E0 = spontaneous_sphere_energy(3, R, k_b, nu_b, 0.0, &f0);
  const double E2 = spontaneous_sphere_energy(2, R, k_b, nu_b, 1 / R, &f2);
  const double E3 = spontaneous_sphere_energy(3, R, k_b, nu_b, 1 / R, &f3);
  meshes::ControlMesh c2 = sphere_control(2), c3 = sphere_control(3);
  const double w0 = (f0.cwiseProduct(R * c3.x)).sum(), w2 = (f2.cwiseProduct(R * c2.x)).sum();
  const double w3 = (f3.cwiseProduct(R * c3.x)).sum();
  MESSAGE("c0 = 1/R: energy / (c0 = 0's) " << E2 / E0 << " " << E3 / E0 << "; radial work / (c0 = 0's) " << w2 / w0 << " "
                                           << w3 / w0 << "; largest nodal force / (c0 = 0's) "
                                           << f2.cwiseAbs().maxCoeff() / f0.cwiseAbs().maxCoeff() << " "
                                           << f3.cwiseAbs().maxCoeff() / f0.cwiseAbs().maxCoeff());
  CHECK(w0 == doctest::Approx(2 * E0).epsilon(0.02));
  // what is left is the limit surface's departure from the sphere (largest at the 12
  // extraordinary vertices), and it converges: measured energy 6.2e-3 and 2.6e-3 of c0 = 0's,
  // radial work 6.0e-3 and 2.6e-3 (642, 2562 control points); the largest nodal force, 2.1 and 1.5
  // times c0 = 0's there, falls with the nodal area
  CHECK(E3 < 0.005 * E0);
  CHECK(E3 < E2 / 2);
  CHECK(std::abs(w3) < 0.01 * w0);
  CHECK(std::abs(w3) < std::abs(w2) / 2);
  // the default (unset c0: b0 = the reference curvature) has exactly none
  meshes::ControlMesh c = sphere_control(3);
  c.x *= R;
  CHECK(SubdivisionShell(c, direct(k_b, nu_b)).energy(c.x) == 0.0);
}

TEST_CASE("spontaneous curvature: force = gradient of the energy, tangent = derivative of the force") {
  const meshes::ControlMesh c = sphere_control(0);
  for (double E : {0.0, 3.0})
    for (double c0 : {0.8, -1.3}) {
      ShellOptions o = direct(0.25, 0.4, E);
      o.spontaneous_curvature = c0;
      const SubdivisionShell model(c, o);
      testing::check_derivatives(model, testing::random_deformation(c.x, 0.12, 6), 7);
      CHECK(model.energy(c.x) > 0);  // the reference is not stress-free
    }
}
