// Sphere generators: the paper's node/element counts, nodes on the sphere, outward orientation,
// closed manifold topology.
#include <doctest/doctest.h>

#include "common/error.hpp"
#include "meshes/sphere.hpp"

using namespace capsflow::meshes;

namespace {
void check_closed_sphere(const SurfaceMesh& m, int elements, int nodes) {
  CHECK(m.num_elements() == elements);
  CHECK(m.num_nodes() == nodes);
  for (int i = 0; i < m.num_nodes(); ++i) CHECK(m.x.row(i).norm() == doctest::Approx(1.0).epsilon(1e-14));
  const Topology t = build_topology(m);
  CHECK(t.num_boundary_edges() == 0);
  CHECK(t.num_nonmanifold_edges() == 0);
  CHECK(static_cast<int>(t.edges.size()) == 3 * elements / 2);
  CHECK(t.num_vertex_nodes + static_cast<int>(t.edges.size()) == nodes);
  for (const auto& e : m.elems) {  // flat-triangle normal points outward
    const Eigen::Vector3d a = m.x.row(e[0]), b = m.x.row(e[1]), c = m.x.row(e[2]);
    CHECK((b - a).cross(c - a).dot(a + b + c) > 0);
  }
}
}  // namespace

TEST_CASE("octahedral spheres have the paper's counts") {
  check_closed_sphere(make_sphere(SphereBase::Octahedron, 2), 128, 258);
  check_closed_sphere(make_sphere(SphereBase::Octahedron, 3), 512, 1026);
  check_closed_sphere(make_sphere(SphereBase::Octahedron, 4), 2048, 4098);
  check_closed_sphere(make_sphere(SphereBase::Octahedron, 5), 8192, 16386);
}

TEST_CASE("icosahedral spheres have the paper's counts") {
  check_closed_sphere(make_sphere(SphereBase::Icosahedron, 4), 5120, 10242);
  check_closed_sphere(make_sphere(SphereBase::Icosahedron, 5), 20480, 40962);
}

TEST_CASE("sphere by element count and bad arguments") {
  CHECK(make_sphere_with_elements(2048).num_nodes() == 4098);
  CHECK(make_sphere_with_elements(5120).num_nodes() == 10242);
  CHECK_THROWS_WITH_AS(make_sphere_with_elements(1000), doctest::Contains("1000"), capsflow::Error);
  CHECK_THROWS_AS(make_sphere(SphereBase::Octahedron, -1), capsflow::Error);
  CHECK_THROWS_WITH_AS(parse_sphere_base("cube"), doctest::Contains("cube"), capsflow::Error);
}
