// The Loop subdivision shell element: the generic kernel against the 6-node kernel, force against
// differences of the energy, tangent against differences of the force, rigid motions, exactly 6
// zero-energy modes of a closed surface, the enclosed volume and its derivatives, membrane and
// bending patch tests on a flat grid.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "meshes/control_mesh.hpp"
#include "meshes/sphere.hpp"
#include "shell/element_tangent.hpp"
#include "shell/enclosed_volume.hpp"
#include "shell/shell_model.hpp"
#include "shell/subdivision_shell.hpp"
#include "shell/tests/derivative_checks.hpp"
#include "shell/tests/test_support.hpp"

using namespace capsflow;
using namespace capsflow::shell;
using meshes::Points;

namespace {

meshes::ControlMesh sphere_control(meshes::SphereBase base, int refine) {
  const meshes::SurfaceMesh m = meshes::make_sphere(base, refine);
  meshes::ControlMesh c = meshes::control_mesh_from(m, true);
  c.x = meshes::interpolating_control_points(c, m.x);  // limit surface through the sphere's nodes
  return c;
}

ShellOptions options(const Material& m, int layers = 3, double h = 0.02) {
  ShellOptions o;
  o.material = m;
  o.thickness_points = layers;
  o.thickness = h;
  return o;
}

using testing::flat;

}  // namespace

TEST_CASE("generic patch kernel on the 6-node basis equals the 6-node kernel") {
  const meshes::SurfaceMesh mesh = meshes::make_sphere(meshes::SphereBase::Icosahedron, 1);
  const Points x = testing::random_deformation(mesh.x, 0.1, 5);
  const meshes::TriangleRule rule = meshes::triangle_rule(2);
  const std::vector<ThicknessPoint> thick = simpson_rule(0.02, 3);
  std::vector<meshes::P2Values> basis;
  for (const auto& q : rule.points) basis.push_back(meshes::P2Basis().eval(q.xi1, q.xi2));
  std::vector<PatchTable> tables;
  for (const auto& B : basis) {
    PatchTable t(6, 6);
    for (int I = 0; I < 6; ++I) {
      t(0, I) = B.N[I];
      t(1, I) = B.dN[0][I];
      t(2, I) = B.dN[1][I];
      for (int c = 0; c < 3; ++c) t(3 + c, I) = B.d2N[c][I];
    }
    tables.push_back(t);
  }
  for (const Material& mat : {Material(MooneyRivlin{20, 10}), Material(Skalak{3, 2})}) {
    std::visit(
        [&](const auto& law) {
          for (int e = 0; e < 5; ++e) {
            const ElementNodes<double> Xbar = mesh.element_nodes(e);
            ElementNodes<double> X;
            for (int a = 0; a < 6; ++a) X.row(a) = x.row(mesh.elems[e][a]);
            const ElementRef ref6 = make_element_ref(Xbar, basis, rule, thick);
            const PatchRef refp = make_patch_ref(PatchNodes(Xbar), tables, rule, thick);
            ElementNodes<double> F6;
            const double E6 = element_force<double>(X, ref6, law, F6);
            PatchNodes Fp;
            const double Ep = patch_force(PatchNodes(X), refp, law, Fp);
            CHECK(Ep == doctest::Approx(E6).epsilon(1e-13));
            CHECK((Fp - F6).cwiseAbs().maxCoeff() < 1e-12 * F6.cwiseAbs().maxCoeff());
            CHECK(patch_energy(PatchNodes(X), refp, law) == doctest::Approx(E6).epsilon(1e-13));
            ElementMatrix K6;
            element_tangent_q(X, ref6, law, K6);
            Eigen::MatrixXd Kp;
            patch_tangent(PatchNodes(X), refp, law, Kp);
            CHECK((Kp - K6).cwiseAbs().maxCoeff() < 1e-11 * K6.cwiseAbs().maxCoeff());
          }
        },
        mat);
  }
}

TEST_CASE("subdivision shell: force = gradient of the energy, tangent = derivative of the force") {
  const meshes::ControlMesh c = sphere_control(meshes::SphereBase::Icosahedron, 0);
  for (const Material& mat : {Material(MooneyRivlin{20, 10}), Material(MooneyRivlin::neo_hookean(3)),
                              Material(Skalak{3, 2})}) {
    const SubdivisionShell model(c, options(mat, 3, 0.1));
    testing::check_derivatives(model, testing::random_deformation(c.x, 0.1, 2), 1);
  }
}

TEST_CASE("subdivision shell: rigid motions, zero total force and torque, exactly 6 zero-energy modes") {
  const meshes::ControlMesh c = sphere_control(meshes::SphereBase::Icosahedron, 0);
  const SubdivisionShell model(c, options(MooneyRivlin::neo_hookean(3), 3, 0.05));
  const Points x = testing::random_deformation(c.x, 0.1, 4);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Points y = x * R.transpose();
  y.rowwise() += Eigen::RowVector3d(0.3, -1, 2);
  const double E = model.energy(x);
  CHECK(model.energy(y) == doctest::Approx(E).epsilon(1e-12));
  Points f;
  model.internal_force(x, f);
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
  for (int i = 0; i < x.rows(); ++i) {
    F += f.row(i).transpose();
    M += x.row(i).transpose().cross(f.row(i).transpose());
  }
  CHECK(F.norm() < 1e-12 * f.cwiseAbs().maxCoeff() * x.rows());
  CHECK(M.norm() < 1e-12 * f.cwiseAbs().maxCoeff() * x.rows());
  CHECK(std::abs(model.energy(c.x)) < 1e-12 * E);  // round-off of W at the identity
  // zero-energy modes of the undeformed closed surface: the 6 rigid motions and nothing else
  const Eigen::MatrixXd K(model.tangent(c.x));
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues();
  const double tol = 1e-8 * ev.cwiseAbs().maxCoeff();
  CHECK((ev.array().abs() < tol).count() == 6);
  CHECK(ev.minCoeff() > -tol);
}

TEST_CASE("subdivision volume: sphere, gradient and Hessian against differences") {
  const meshes::ControlMesh c = sphere_control(meshes::SphereBase::Octahedron, 2);
  const SubdivisionShell model(c, options(MooneyRivlin::neo_hookean(3)));
  const auto vol = model.make_volume();
  // the limit surface through the nodes of the 512-triangle sphere: geometric error 6e-4 (O(h^3))
  CHECK(vol->volume(c.x) == doctest::Approx(4 * M_PI / 3).epsilon(1e-3));
  const Points x = testing::random_deformation(c.x, 0.1, 9);
  Points g;
  const double V = vol->gradient(x, g);
  CHECK(V == doctest::Approx(vol->volume(x)).epsilon(1e-14));
  std::mt19937 gen(2);
  std::uniform_real_distribution<double> U(-1, 1);
  Points d(x.rows(), 3);
  for (int i = 0; i < d.size(); ++i) d.data()[i] = U(gen);
  const double h = 1e-6;
  CHECK((vol->volume(x + h * d) - vol->volume(x - h * d)) / (2 * h) ==
        doctest::Approx(flat(g).dot(flat(d))).epsilon(1e-8));
  Points gp, gm;
  vol->gradient(x + h * d, gp);
  vol->gradient(x - h * d, gm);
  const Eigen::VectorXd Hd = vol->hessian(x) * flat(d);
  CHECK(((flat(gp) - flat(gm)) / (2 * h) - Hd).norm() < 1e-7 * Hd.norm());
  // same pattern as the tangent (the static solver combines them value by value)
  CHECK(vol->hessian(x).nonZeros() == model.tangent(x).nonZeros());
}

TEST_CASE("subdivision shell: membrane and bending patch tests on a flat grid") {
  const meshes::ControlGrid g = meshes::make_control_grid(6, 6, 1.0, 1.0);
  const SubdivisionShell model(g.mesh, options(MooneyRivlin{20, 10}, 3, 0.01), g.physical);
  // control points whose basis function is supported inside the physical triangles
  std::vector<int> inner;
  for (int j = 2; j <= 4; ++j)
    for (int i = 2; i <= 4; ++i) inner.push_back(g.index(i, j));
  // membrane: a finite affine deformation; the limit surface is affine, the stress uniform, the
  // forces on inner control points vanish and the energy is W(F) times the area
  Eigen::Matrix3d A;
  A << 1.3, 0.2, 0, -0.1, 0.9, 0, 0.25, -0.15, 1;
  const Points x = g.mesh.x * A.transpose();
  Points f;
  const double E = model.internal_force(x, f);
  double fin = 0;
  for (int I : inner) fin = std::max(fin, f.row(I).norm());
  CHECK(fin < 1e-12 * f.cwiseAbs().maxCoeff());
  // exact energy: in-plane metric C = A2^T A2 of the mapped plane, thickness h, area 1
  const Eigen::Matrix<double, 3, 2> A2 = A.leftCols<2>();
  const Eigen::Matrix2d C = A2.transpose() * A2;
  const auto e = MooneyRivlin{20, 10}.reduced(C.trace(), C.determinant());
  CHECK(E == doctest::Approx(e.W * 0.01).epsilon(1e-12));
  // bending (linearised at the flat state): constant curvature fields w = x^2, x y, y^2 give no
  // force on inner control points
  const SparseMatrix& K = model.tangent(g.mesh.x);
  for (int mode = 0; mode < 3; ++mode) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(model.num_dofs());
    for (int i = 0; i < g.mesh.num_vertices(); ++i) {
      const double X = g.mesh.x(i, 0), Y = g.mesh.x(i, 1);
      u(3 * i + 2) = mode == 0 ? X * X : mode == 1 ? X * Y : Y * Y;
    }
    const Eigen::VectorXd r = K * u;
    double rin = 0;
    for (int I : inner) rin = std::max(rin, r.segment<3>(3 * I).norm());
    CHECK(rin < 1e-10 * r.cwiseAbs().maxCoeff());
    CHECK(r.cwiseAbs().maxCoeff() > 0);
  }
}

// The area functionals of both element families (the global area constraint): a sphere's area,
// the gradient against central differences, rigid-motion invariance (zero total gradient and
// moment), and dA/dx . x = 2A (A is homogeneous of degree 2 in x).
namespace {
template <class F>
void check_area_functional(const F& area, const Points& x, double A_ref, double tol_ref) {
  CHECK(area(x, nullptr) == doctest::Approx(A_ref).epsilon(tol_ref));
  const Points y = testing::random_deformation(x, 0.1, 5);
  Points g;
  const double A = area(y, &g);
  CHECK(A == doctest::Approx(area(y, nullptr)).epsilon(1e-14));
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> U(-1, 1);
  Points d(y.rows(), 3);
  for (int i = 0; i < d.size(); ++i) d.data()[i] = U(gen);
  const double h = 1e-6;
  CHECK((area(y + h * d, nullptr) - area(y - h * d, nullptr)) / (2 * h) == doctest::Approx(flat(g).dot(flat(d))).epsilon(1e-8));
  CHECK(g.colwise().sum().norm() < 1e-12 * g.norm());  // translation
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < y.rows(); ++i) moment += Eigen::Vector3d(y.row(i)).cross(Eigen::Vector3d(g.row(i)));
  CHECK(moment.norm() < 1e-12 * g.norm() * y.norm());  // rotation
  CHECK(flat(g).dot(flat(y)) == doctest::Approx(2 * A).epsilon(1e-12));  // Euler: degree 2
}
}  // namespace

TEST_CASE("area functionals: sphere, gradient against differences, rigid motions, homogeneity") {
  {
    const meshes::ControlMesh c = sphere_control(meshes::SphereBase::Octahedron, 2);
    const SubdivisionShell model(c, options(MooneyRivlin::neo_hookean(3)));
    const SubdivisionVolume m(model);
    check_area_functional([&](const Points& x, Points* g) { return m.area(x, g); }, c.x, 4 * M_PI, 2e-3);
  }
  {
    const meshes::SurfaceMesh s = meshes::make_sphere(meshes::SphereBase::Icosahedron, 2);
    const EnclosedVolume m(s);
    check_area_functional([&](const Points& x, Points* g) { return m.area(x, g); }, s.x, 4 * M_PI, 2e-3);
  }
}
