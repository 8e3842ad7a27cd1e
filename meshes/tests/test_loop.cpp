// Loop subdivision surfaces: control-mesh topology, the regular box-spline basis (partition of
// unity, derivatives, reproduction of linear and quadratic functions), exactness of the
// irregular-patch evaluation (the limit surface is unchanged by one step of subdivision of the
// control mesh), continuity across patches, limit points, interpolation.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "meshes/checks.hpp"
#include "meshes/control_mesh.hpp"
#include "meshes/loop_patch.hpp"
#include "meshes/sphere.hpp"

using namespace capsflow::meshes;

namespace {

ControlMesh sphere_control(SphereBase base, int refine, double noise, unsigned seed) {
  ControlMesh c = control_mesh_from(make_sphere(base, refine), true);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < c.x.rows(); ++i)
    for (int k = 0; k < 3; ++k) c.x(i, k) += noise * U(gen);
  return c;
}

Eigen::Vector3d position(const LoopSurface& s, const Points& x, int k, const Eigen::Vector2d& q, int row = 0) {
  const PatchTable B = s.eval(k, q(0), q(1));
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < s.patch(k).nodes.size(); ++i) p += B(row, i) * x.row(s.patch(k).nodes[i]).transpose();
  return p;
}

// Parametrisation-free quantities at a point: position, unit normal, area element j, mean and
// Gauss curvature (from the first and second fundamental forms).
struct Local {
  Eigen::Vector3d x, n;
  double j, H, K;
};
Local local(const LoopSurface& s, const Points& x, int k, const Eigen::Vector2d& q) {
  Eigen::Vector3d d[6];
  for (int r = 0; r < 6; ++r) d[r] = position(s, x, k, q, r);
  Local L;
  L.x = d[0];
  const Eigen::Vector3d v = d[1].cross(d[2]);
  L.j = v.norm();
  L.n = v / L.j;
  const double E = d[1].dot(d[1]), F = d[1].dot(d[2]), G = d[2].dot(d[2]);
  const double e = d[3].dot(L.n), f = d[4].dot(L.n), g = d[5].dot(L.n);
  L.K = (e * g - f * f) / (E * G - F * F);
  L.H = 0.5 * (e * G - 2 * f * F + g * E) / (E * G - F * F);
  return L;
}

// Child of a coarse triangle (loop_subdivide's order) holding barycentric point b, and the
// point's barycentric coordinates there.
int child_of(const Eigen::Vector3d& b, Eigen::Vector3d& bc) {
  if (b(0) >= 0.5) {
    bc << 1 - 2 * b(1) - 2 * b(2), 2 * b(1), 2 * b(2);
    return 0;
  }
  if (b(1) >= 0.5) {
    bc << 2 * b(0), 1 - 2 * b(0) - 2 * b(2), 2 * b(2);
    return 1;
  }
  if (b(2) >= 0.5) {
    bc << 2 * b(0), 2 * b(1), 1 - 2 * b(0) - 2 * b(1);
    return 2;
  }
  bc << 1 - 2 * b(2), 1 - 2 * b(0), 1 - 2 * b(1);
  return 3;
}

}  // namespace

TEST_CASE("control topology: rings, boundary, Loop subdivision counts") {
  const ControlMesh c = control_mesh_from(make_sphere(SphereBase::Octahedron, 1), true);
  const ControlTopology t(c.tris, c.num_vertices());
  int v4 = 0, v6 = 0;
  for (int v = 0; v < c.num_vertices(); ++v) {
    CHECK(t.interior(v));
    (t.valence(v) == 4 ? v4 : v6) += 1;
    // consecutive ring vertices share a triangle with v, counter-clockwise
    const auto& r = t.ring(v);
    for (std::size_t k = 0; k < r.size(); ++k) CHECK(t.opposite(v, r[k]) == r[(k + 1) % r.size()]);
  }
  CHECK(v4 == 6);
  CHECK(v6 == c.num_vertices() - 6);
  Eigen::SparseMatrix<double> S;
  const ControlMesh f = loop_subdivide(c, &S);
  CHECK(f.num_triangles() == 4 * c.num_triangles());
  CHECK(f.num_vertices() == c.num_vertices() + 3 * c.num_triangles() / 2);
  // rows of S sum to one (affine invariance)
  const Eigen::VectorXd one = S * Eigen::VectorXd::Ones(c.num_vertices());
  CHECK((one.array() - 1).abs().maxCoeff() < 1e-14);
  const ControlGrid g = make_control_grid(3, 2, 1.0, 1.0);
  const ControlTopology tg(g.mesh.tris, g.mesh.num_vertices());
  CHECK(!tg.interior(g.index(-1, 0)));
  CHECK(tg.interior(g.index(0, 0)));
  CHECK(tg.valence(g.index(0, 0)) == 6);
  const ControlGrid gm = make_control_grid(3, 2, 1.0, 1.0, true);
  const ControlTopology tm(gm.mesh.tris, gm.mesh.num_vertices());
  CHECK(tm.valence(gm.index(0, 0)) == 8);
  CHECK(tm.valence(gm.index(1, 0)) == 6);
  CHECK(tm.valence(gm.index(3, 2)) == 8);
  CHECK(gm.physical.size() == 12);
}

TEST_CASE("regular Loop basis: partition of unity and derivatives against differences") {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> U(0.05, 0.45);
  for (int trial = 0; trial < 10; ++trial) {
    const double v = U(gen), w = U(gen);
    const Eigen::Matrix<double, 6, 12> B = regular_patch_basis(v, w);
    CHECK(std::abs(B.row(0).sum() - 1) < 1e-14);
    for (int r = 1; r < 6; ++r) CHECK(std::abs(B.row(r).sum()) < 1e-13);
    CHECK(B.row(0).minCoeff() >= 0);
    const double h = 1e-6;
    const auto Bv = regular_patch_basis(v + h, w), Bv_ = regular_patch_basis(v - h, w);
    const auto Bw = regular_patch_basis(v, w + h), Bw_ = regular_patch_basis(v, w - h);
    for (int i = 0; i < 12; ++i) {
      CHECK(B(1, i) == doctest::Approx((Bv(0, i) - Bv_(0, i)) / (2 * h)).epsilon(1e-7));
      CHECK(B(2, i) == doctest::Approx((Bw(0, i) - Bw_(0, i)) / (2 * h)).epsilon(1e-7));
      CHECK(B(3, i) == doctest::Approx((Bv(1, i) - Bv_(1, i)) / (2 * h)).epsilon(1e-6));
      CHECK(B(4, i) == doctest::Approx((Bw(1, i) - Bw_(1, i)) / (2 * h)).epsilon(1e-6));
      CHECK(B(5, i) == doctest::Approx((Bw(2, i) - Bw_(2, i)) / (2 * h)).epsilon(1e-6));
    }
  }
}

TEST_CASE("regular patches reproduce linear functions, and quadratics up to a constant") {
  const ControlGrid g = make_control_grid(4, 4, 4.0, 4.0);
  Points x = g.mesh.x;
  // z = quadratic of (x, y): the limit surface's second derivatives are exact, z is shifted by a constant
  const double a = 0.3, b = -0.2, c = 0.5;
  for (int i = 0; i < x.rows(); ++i) x(i, 2) = a * x(i, 0) * x(i, 0) + b * x(i, 0) * x(i, 1) + c * x(i, 1) * x(i, 1);
  const LoopSurface s(g.mesh, g.physical);
  double shift = NAN;
  for (int k = 0; k < s.num_patches(); ++k) {
    for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.2, 0.3), Eigen::Vector2d(0.6, 0.1)}) {
      const Eigen::Vector3d p = position(s, x, k, q), a1 = position(s, x, k, q, 1), a2 = position(s, x, k, q, 2);
      const auto& T = g.mesh.tris[s.patch(k).triangle];
      const Eigen::Vector3d A = g.mesh.x.row(s.patch(k).corners[0]), B = g.mesh.x.row(s.patch(k).corners[1]),
                            C = g.mesh.x.row(s.patch(k).corners[2]);
      (void)T;
      const Eigen::Vector3d lin = A + q(0) * (B - A) + q(1) * (C - A);
      CHECK((p.head<2>() - lin.head<2>()).norm() < 1e-13);
      CHECK((a1.head<2>() - (B - A).head<2>()).norm() < 1e-13);
      CHECK((a2.head<2>() - (C - A).head<2>()).norm() < 1e-13);
      const double X = p(0), Y = p(1);
      const double z = a * X * X + b * X * Y + c * Y * Y;
      if (std::isnan(shift)) shift = p(2) - z;
      CHECK(p(2) - z == doctest::Approx(shift).epsilon(1e-12));
      // second derivative along (B - A): d^2 z / dv^2 = 2 a dx^2 + 2 b dx dy + 2 c dy^2
      const Eigen::Vector3d e = B - A, f = C - A;
      const Eigen::Vector3d d11 = position(s, x, k, q, 3), d12 = position(s, x, k, q, 4), d22 = position(s, x, k, q, 5);
      auto hess = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& t) {
        return 2 * a * u(0) * t(0) + b * (u(0) * t(1) + u(1) * t(0)) + 2 * c * u(1) * t(1);
      };
      CHECK(d11(2) == doctest::Approx(hess(e, e)).epsilon(1e-12));
      CHECK(d12(2) == doctest::Approx(hess(e, f)).epsilon(1e-12));
      CHECK(d22(2) == doctest::Approx(hess(f, f)).epsilon(1e-12));
    }
  }
  CHECK(std::abs(shift) > 0);  // the control net of a quadratic lies off it by a constant
}

TEST_CASE("Loop patches are exact: the limit surface does not change under subdivision of the control mesh") {
  for (SphereBase base : {SphereBase::Octahedron, SphereBase::Icosahedron}) {
    const ControlMesh c = sphere_control(base, 1, 0.03, 7);
    const ControlMesh f = loop_subdivide(c);
    const LoopSurface sc(c), sf(f);
    int irregular = 0;
    double err_x = 0, err_n = 0, err_j = 0, err_H = 0, err_K = 0;
    for (int k = 0; k < sc.num_patches(); ++k) {
      irregular += sc.patch(k).valence != 6;
      const int t = sc.patch(k).triangle;
      for (const Eigen::Vector3d& b : {Eigen::Vector3d(0.7, 0.2, 0.1), Eigen::Vector3d(0.1, 0.8, 0.1),
                                      Eigen::Vector3d(0.3, 0.3, 0.4), Eigen::Vector3d(0.05, 0.15, 0.8),
                                      Eigen::Vector3d(0.9, 0.06, 0.04)}) {
        Eigen::Vector3d bc;
        const int child = 4 * t + child_of(b, bc);
        const Local A = local(sc, c.x, k, sc.patch_params(k, b));
        const Local B = local(sf, f.x, child, sf.patch_params(child, bc));
        err_x = std::max(err_x, (A.x - B.x).norm());
        err_n = std::max(err_n, (A.n - B.n).norm());
        err_j = std::max(err_j, std::abs(A.j - 4 * B.j) / A.j);
        err_H = std::max(err_H, std::abs(A.H - B.H) / std::abs(A.H));
        err_K = std::max(err_K, std::abs(A.K - B.K) / std::abs(A.K));
      }
    }
    CHECK(irregular > 0);
    CHECK(err_x < 1e-13);
    CHECK(err_n < 1e-12);
    CHECK(err_j < 1e-12);
    CHECK(err_H < 1e-10);
    CHECK(err_K < 1e-10);
  }
}

TEST_CASE("Loop surface: C1 across patch edges, limit points at the corners, interpolation") {
  const ControlMesh c = sphere_control(SphereBase::Icosahedron, 1, 0.03, 11);
  const LoopSurface s(c);
  const ControlTopology topo(c.tris, c.num_vertices());
  const Eigen::SparseMatrix<double> L = limit_point_matrix(c);
  const Points lim = L * c.x;
  double err_edge = 0, err_normal = 0, err_corner = 0;
  for (int k = 0; k < s.num_patches(); ++k) {
    const Tri3& T = c.tris[s.patch(k).triangle];
    for (int e = 0; e < 3; ++e) {
      // the neighbour across edge (T[e], T[e+1]) and the same edge point from both sides
      const int p = T[e], q = T[(e + 1) % 3];
      const int tn = topo.triangle_of(q, p);
      int kn = -1;
      for (int m = 0; m < s.num_patches(); ++m)
        if (s.patch(m).triangle == tn) kn = m;
      REQUIRE(kn >= 0);
      const Tri3& N = c.tris[tn];
      for (double t : {0.3, 0.5, 0.8}) {
        Eigen::Vector3d b = Eigen::Vector3d::Zero(), bn = Eigen::Vector3d::Zero();
        b(e) = 1 - t;
        b((e + 1) % 3) = t;
        for (int j = 0; j < 3; ++j) bn(j) = N[j] == p ? 1 - t : N[j] == q ? t : 0.0;
        const Local A = local(s, c.x, k, s.patch_params(k, b)), B = local(s, c.x, kn, s.patch_params(kn, bn));
        err_edge = std::max(err_edge, (A.x - B.x).norm());
        err_normal = std::max(err_normal, (A.n - B.n).norm());
      }
    }
    // limit points: corners B and C (never at the extraordinary A)
    for (int j = 1; j < 3; ++j) {
      const Eigen::Vector2d q = j == 1 ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
      err_corner = std::max(err_corner, (position(s, c.x, k, q) - lim.row(s.patch(k).corners[j]).transpose()).norm());
    }
  }
  CHECK(err_edge < 1e-13);
  CHECK(err_normal < 1e-12);
  CHECK(err_corner < 1e-13);
  // interpolation: control points whose limit points are given targets
  const Points targets = make_sphere(SphereBase::Icosahedron, 1).x;
  const Points cp = interpolating_control_points(c, targets);
  CHECK((L * cp - targets).cwiseAbs().maxCoeff() < 1e-12);
  // the sampled limit surface is a valid closed 6-node mesh through the limit points
  LimitSampling ls = sample_limit_surface(s);
  CHECK(ls.mesh.num_elements() == c.num_triangles());
  CHECK((ls.mesh.x.topRows(c.num_vertices()) - lim).cwiseAbs().maxCoeff() < 1e-14);
  const MeshReport rep = check_mesh(ls.mesh);
  CHECK(!rep.orientation_fixed);
}

TEST_CASE("composite rule at an extraordinary vertex: weights and polynomial exactness") {
  const TriangleRule base = triangle_rule(2);
  for (int levels : {0, 1, 4}) {
    const TriangleRule r = irregular_patch_rule(base, levels);
    CHECK(r.points.size() == base.points.size() * (3 * levels + 1));
    double w = 0, m11 = 0, m20 = 0;
    for (const auto& q : r.points) {
      w += q.w;
      m11 += q.w * q.xi1 * q.xi2;
      m20 += q.w * q.xi1 * q.xi1;
    }
    CHECK(w == doctest::Approx(0.5).epsilon(1e-14));
    CHECK(m11 == doctest::Approx(1.0 / 24).epsilon(1e-13));  // int x y over the triangle
    CHECK(m20 == doctest::Approx(1.0 / 12).epsilon(1e-13));  // int x^2
  }
}
