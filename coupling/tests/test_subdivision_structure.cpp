// The subdivision shell in capsule runs: scene keys (shell.element, shell.markers,
// shell.bending_modulus, shell.bending), the structure's forces (F . dX = -dE for both marker choices), surface
// positions, and the 6-node path of a Body unchanged.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "common/error.hpp"
#include "coupling/bodies/body.hpp"
#include "coupling/scene.hpp"
#include "coupling/bodies/subdivision_structure.hpp"
#include "meshes/shapes.hpp"

using namespace capsflow;
using namespace capsflow::coupling;

TEST_CASE("scene keys of the subdivision element and the bending modulus") {
  const Scene d = parse_scene("", "empty.toml");
  CHECK(d.body().shell.element == "p2");
  CHECK(d.body().shell.markers == "limit");
  CHECK(body_thickness(d.body().shell) == d.body().shell.thickness);
  const Scene s = parse_scene(
      "[shell]\nelement = \"subdivision\"\nmarkers = \"control\"\nbending_modulus = 0.01\nbending = \"thickness\"\n", "a.toml");
  CHECK(s.body().shell.element == "subdivision");
  CHECK(s.body().shell.markers == "control");
  CHECK(body_thickness(s.body().shell) == doctest::Approx(0.3));  // K_b = h^2 / 9 in units of E h a^2
  const Scene r = parse_scene(scene_to_toml(s), "round.toml");
  CHECK(r.body().shell.element == s.body().shell.element);
  CHECK(r.body().shell.markers == s.body().shell.markers);
  CHECK(r.body().shell.bending_modulus == s.body().shell.bending_modulus);
  CHECK(r.body().shell.bending == "thickness");
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nelement = \"p3\"\n", "bad.toml"), doctest::Contains("shell.element"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nmarkers = \"nodes\"\n", "bad.toml"), doctest::Contains("shell.markers"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nbending_modulus = 0.05\n", "bad.toml"),
                       doctest::Contains("shell.bending_modulus"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nelement = \"subdivision\"\n[time]\nvolume_correction = true\n", "bad.toml"),
                       doctest::Contains("time.volume_correction"), Error);
}

TEST_CASE("shell.bending: direct bending on the subdivision element, a thickness otherwise") {
  // auto: direct on the subdivision element with a modulus, no thickness limit; K_b in E h a^2 = a^2 / G
  const Scene s = parse_scene("[shell]\nelement = \"subdivision\"\nG = 0.05\nbending_modulus = 0.0375\n", "a.toml");
  CHECK(direct_bending(s.body().shell));
  CHECK(body_thickness(s.body().shell) == s.body().shell.thickness);
  const shell::ShellOptions o = body_shell_options(s.body().shell);
  CHECK(o.thickness_points == 1);
  CHECK(o.bending_modulus == doctest::Approx(0.0375 / 0.05).epsilon(1e-15));
  CHECK(o.bending_poisson == 0.5);
  const Scene r = parse_scene(scene_to_toml(s), "round.toml");
  CHECK(body_shell_options(r.body().shell).bending_modulus == o.bending_modulus);
  // without a modulus, or on the 6-node element, the bending is by thickness, as before
  const Scene n = parse_scene("[shell]\nelement = \"subdivision\"\n", "a.toml");
  CHECK(!direct_bending(n.body().shell));
  CHECK(body_shell_options(n.body().shell).thickness_points == 3);
  CHECK(body_shell_options(n.body().shell).bending_modulus == 0);
  const Scene p = parse_scene("[shell]\nbending_modulus = 0.01\n", "a.toml");
  CHECK(!direct_bending(p.body().shell));
  CHECK(body_thickness(p.body().shell) == doctest::Approx(0.3));
  // direct with bending_modulus = 0: a pure membrane
  const Scene m = parse_scene("[shell]\nelement = \"subdivision\"\nbending = \"direct\"\n", "a.toml");
  CHECK(body_shell_options(m.body().shell).thickness_points == 1);
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nbending = \"direct\"\nbending_modulus = 0.01\n", "bad.toml"),
                       doctest::Contains("C1"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nelement = \"subdivision\"\nbending = \"thickness\"\nbending_modulus = 0.05\n",
                                   "bad.toml"),
                       doctest::Contains("shell.bending_modulus"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nelement = \"subdivision\"\nbending = \"bent\"\n", "bad.toml"),
                       doctest::Contains("shell.bending"), Error);
}

TEST_CASE("shell.spontaneous_curvature: unset by default, else c0 in 1/a to the direct bending") {
  const std::string direct = "[shell]\nelement = \"subdivision\"\nbending_modulus = 0.0375\n";
  const Scene s = parse_scene(direct, "a.toml");
  CHECK(!s.body().shell.spontaneous_curvature);
  CHECK(!body_shell_options(s.body().shell).spontaneous_curvature);  // b0 = the reference curvature
  CHECK(!parse_scene(scene_to_toml(s), "round.toml").body().shell.spontaneous_curvature);
  const Scene c = parse_scene(direct + "spontaneous_curvature = -0.5\n", "a.toml");
  REQUIRE(body_shell_options(c.body().shell).spontaneous_curvature);
  CHECK(*body_shell_options(c.body().shell).spontaneous_curvature == -0.5);
  const Scene r = parse_scene(scene_to_toml(c), "round.toml");
  REQUIRE(r.body().shell.spontaneous_curvature);
  CHECK(*r.body().shell.spontaneous_curvature == -0.5);
  // by thickness it has no effect and does not reach the shell
  const Scene t = parse_scene("[shell]\nspontaneous_curvature = 1.0\n", "a.toml");
  CHECK(!body_shell_options(t.body().shell).spontaneous_curvature);
}

TEST_CASE("subdivision structure: forces are -dE/dX at the markers, for both marker choices") {
  meshes::ShapeSpec spec;
  spec.refine = 1;
  const meshes::SurfaceMesh mesh = meshes::make_shape(spec);
  Scene scene = parse_scene("[shell]\nelement = \"subdivision\"\nG = 0.1\n", "s.toml");
  for (const std::string markers : {"limit", "control"}) {
    scene.body().shell.markers = markers;
    Body b(scene, 0, mesh);
    auto& sub = dynamic_cast<SubdivisionStructure&>(b.structure());
    CHECK(b.markers0().rows() == mesh.num_nodes());
    CHECK(b.surface().num_elements() == 4 * mesh.num_elements());
    // the limit surface passes through the mesh's nodes
    Points P;
    sub.surface_positions(b.markers0(), P);
    CHECK((P.topRows(mesh.num_nodes()) - mesh.x).cwiseAbs().maxCoeff() < 1e-12);
    if (markers == "limit") CHECK((b.markers0() - mesh.x).cwiseAbs().maxCoeff() < 1e-12);
    std::mt19937 gen(4);
    std::uniform_real_distribution<double> U(-1, 1);
    Points X = b.markers0(), dX(X.rows(), 3);
    for (int i = 0; i < X.size(); ++i) X.data()[i] *= 1.0 + 0.05 * U(gen);
    for (int i = 0; i < dX.size(); ++i) dX.data()[i] = U(gen);
    Points F;
    sub.force(X, F);
    const double h = 1e-6;
    auto E = [&](const Points& Y) { return sub.model().energy(sub.control_points(Y)); };
    const double dE = (E(X + h * dX) - E(X - h * dX)) / (2 * h);
    const double power = (F.array() * dX.array()).sum();
    CHECK(-power == doctest::Approx(dE).epsilon(1e-6));
  }
}

TEST_CASE("a body with the 6-node element keeps the mesh as markers and surface") {
  meshes::ShapeSpec spec;
  spec.refine = 1;
  const meshes::SurfaceMesh mesh = meshes::make_shape(spec);
  const Scene scene = parse_scene("", "p2.toml");
  Body b(scene, 0, mesh);
  CHECK(b.markers0() == mesh.x);
  CHECK(b.surface().x == mesh.x);
  CHECK(b.structure().num_markers() == mesh.num_nodes());
}

// Global area and volume constraints (shell.area_constraint, shell.volume_constraint): the forces
// are -dE/dX of the shell's energy plus k_A (A - A0)^2 / (2 A0) + k_V (V - V0)^2 / (2 V0), on both
// element families and both marker choices; with the moduli at 0 the forces are the shell's alone.
TEST_CASE("global area and volume constraints: forces are -dE/dX of the energy with the penalties") {
  meshes::ShapeSpec spec;
  spec.refine = 1;
  const meshes::SurfaceMesh mesh = meshes::make_shape(spec);
  for (const std::string family : {"p2", "subdivision limit", "subdivision control"}) {
    Scene scene = parse_scene("[shell]\nG = 0.1\n", "s.toml");
    if (family != "p2") {
      scene.body().shell.element = "subdivision";
      scene.body().shell.markers = family.substr(12);
    }
    Body plain(scene, 0, mesh);
    scene.body().shell.area_constraint = 50;
    scene.body().shell.volume_constraint = 20;
    Body b(scene, 0, mesh);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> U(-1, 1);
    Points X = b.markers0(), dX(X.rows(), 3);
    for (int i = 0; i < X.size(); ++i) X.data()[i] *= 1.1 + 0.05 * U(gen);  // inflated: A > A0, V > V0
    for (int i = 0; i < dX.size(); ++i) dX.data()[i] = U(gen);
    auto E = [&](const Points& Y) {
      Points F;
      b.structure().force(Y, F);
      return b.structure().last_energy();
    };
    Points F, F0;
    b.structure().force(X, F);
    plain.structure().force(X, F0);
    const double h = 1e-6;
    const double dE = (E(X + h * dX) - E(X - h * dX)) / (2 * h);
    CHECK(-(F.array() * dX.array()).sum() == doctest::Approx(dE).epsilon(1e-6));
    // the penalties pull an inflated capsule inwards: the radial force is more negative than the shell's
    double radial = 0, radial0 = 0;
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      radial += F.row(i).dot(X.row(i).normalized());
      radial0 += F0.row(i).dot(X.row(i).normalized());
    }
    MESSAGE(family << ": radial force " << radial << " against the shell's " << radial0);
    CHECK(radial < radial0 - 0.1 * std::abs(radial0));
    // no net force: exact for the area (the basis derivatives sum to zero at every point); the
    // volume's gradient sums to the quadrature error of int a_1 x a_2 over the closed surface,
    // zero on the 6-node element (degree-4 rule, exact), not on irregular subdivision patches
    Points Fa;
    scene.body().shell.volume_constraint = 0;
    Body a(scene, 0, mesh);
    a.structure().force(X, Fa);
    CHECK(Fa.colwise().sum().norm() < 1e-12 * Fa.norm() * std::sqrt(double(X.rows())));
    MESSAGE(family << ": net force / |F| with the volume constraint " << F.colwise().sum().norm() / F.norm());
    CHECK(F.colwise().sum().norm() < (family == "p2" ? 1e-12 : 1e-8) * F.norm() * std::sqrt(double(X.rows())));
  }
  const Scene d = parse_scene("", "empty.toml");
  CHECK(d.body().shell.area_constraint == 0);
  CHECK(d.body().shell.volume_constraint == 0);
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\narea_constraint = -1\n", "bad.toml"), doctest::Contains("shell.area_constraint"),
                       Error);
}
