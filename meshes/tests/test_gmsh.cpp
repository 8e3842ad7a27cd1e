// gmsh in-process: the shipped .geo scripts mesh to valid, volume-normalised second-order meshes;
// .msh files are read with gmsh's node order mapped to ours, nodes renumbered compactly; broken
// files (missing, truncated, garbage, first order) give capsflow::Error naming the file.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>
#include <tuple>

#include "common/error.hpp"
#include "meshes/checks.hpp"
#include "meshes/geometry.hpp"
#include "meshes/gmsh_io.hpp"
#include "meshes/sphere.hpp"

using namespace capsflow::meshes;

namespace {

const std::string kData = CAPSFLOW_SOURCE_DIR "/meshes/tests/data";
std::string tmp(const std::string& name) {
  return CAPSFLOW_BINARY_DIR "/meshes/test_gmsh_" + name;
}

void write_text(const std::string& path, const std::string& s) {
  std::ofstream(path) << s;
}

// MSH 2.2 of m with node tags 10 i + 7, one unused node, a point and a line element.
std::string msh22(const SurfaceMesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << m.num_nodes() + 1 << "\n";
  for (int i = 0; i < m.num_nodes(); ++i)
    s << 10 * i + 7 << " " << m.x(i, 0) << " " << m.x(i, 1) << " " << m.x(i, 2) << "\n";
  s << "99999 9 9 9\n$EndNodes\n$Elements\n" << m.num_elements() + 2 << "\n";
  s << "1 15 2 0 1 7\n2 1 2 0 1 7 17\n";
  for (int e = 0; e < m.num_elements(); ++e) {
    s << e + 3 << " 9 2 0 1";
    for (int a : m.elems[e]) s << " " << 10 * a + 7;
    s << "\n";
  }
  s << "$EndElements\n";
  return s.str();
}

}  // namespace

TEST_CASE("gmsh meshes the shipped sphere, spheroid and biconcave scripts: valid and volume-normalised") {
  for (Shape sh : {Shape::Sphere, Shape::Spheroid, Shape::Biconcave}) {
    SurfaceMesh m = gmsh_shape(sh, 0.15, 0.5);
    CAPTURE(shape_name(sh));
    const MeshReport r = check_mesh(m);
    CHECK(r.ok());
    CHECK(r.euler_characteristic == 2);
    CHECK(m.num_nodes() == 2 * m.num_elements() + 2);  // closed genus-0 P2 mesh, nothing unused
    const double V = enclosed_volume(m);
    MESSAGE(shape_name(sh) << " (gmsh h=0.15): " << m.num_elements() << " elements, volume rel. error "
                           << (V - 4 * M_PI / 3) / (4 * M_PI / 3) << ", min angle " << r.min_angle_deg
                           << (r.orientation_fixed ? std::string(" (orientation fixed)") : std::string()));
    CHECK(V == doctest::Approx(4 * M_PI / 3).epsilon(1e-4));  // measured ~1e-5 at h = 0.15
    // gmsh's mid nodes, mapped to our order, sit near the middle of their edges.
    for (const auto& e : m.elems)
      for (int k = 0; k < 3; ++k) {
        const Eigen::RowVector3d a = m.x.row(e[k]), b = m.x.row(e[(k + 1) % 3]), c = m.x.row(e[3 + k]);
        CHECK((c - 0.5 * (a + b)).norm() < 0.2 * (b - a).norm());
      }
  }
}

TEST_CASE("the size parameter reaches the script: half the size, about four times the elements") {
  const int n1 = gmsh_shape(Shape::Sphere, 0.4).num_elements();
  const int n2 = gmsh_shape(Shape::Sphere, 0.2).num_elements();
  MESSAGE("gmsh sphere: h=0.4 -> " << n1 << ", h=0.2 -> " << n2 << " elements");
  CHECK(n2 > 3 * n1);
  CHECK(n2 < 5 * n1);
}

TEST_CASE("a .msh written by gmsh reads back with the same mesh") {
  GmshOptions opt;
  opt.size = 0.3;
  write_msh_from_geo(standard_geo(Shape::Sphere), tmp("sphere.msh"), opt);
  SurfaceMesh a = read_msh(tmp("sphere.msh"));
  SurfaceMesh b = mesh_geo(standard_geo(Shape::Sphere), opt);
  CHECK(a.num_nodes() == b.num_nodes());
  CHECK(a.num_elements() == b.num_elements());
  CHECK(enclosed_volume(a) == doctest::Approx(enclosed_volume(b)).epsilon(1e-12));
  CHECK(check_mesh(a).ok());
}

TEST_CASE("a hand-written MSH 2.2 file: node order, compact renumbering, other elements ignored") {
  const SurfaceMesh ref = make_sphere(SphereBase::Octahedron, 1);
  write_text(tmp("octa.msh"), msh22(ref));
  const SurfaceMesh m = read_msh(tmp("octa.msh"));
  REQUIRE(m.num_nodes() == ref.num_nodes());  // the unused node 99999 is dropped
  REQUIRE(m.num_elements() == ref.num_elements());
  for (int e = 0; e < m.num_elements(); ++e)
    for (int k = 0; k < 6; ++k) CHECK((m.x.row(m.elems[e][k]) - ref.x.row(ref.elems[e][k])).norm() < 1e-15);
  CHECK(enclosed_volume(m) == doctest::Approx(enclosed_volume(ref)).epsilon(1e-14));
}

TEST_CASE("broken files give errors naming the file and the fault") {
  CHECK_THROWS_WITH_AS(read_msh(tmp("no_such_file.msh")),
                       doctest::Contains("no_such_file.msh: cannot open file"), capsflow::Error);
  CHECK_THROWS_WITH_AS(mesh_geo(tmp("no_such_file.geo")),
                       doctest::Contains("no_such_file.geo: cannot open file"), capsflow::Error);
  // first order: type-2 triangles only
  CHECK_THROWS_WITH_AS(read_msh(kData + "/first_order_tetrahedron.msh"),
                       doctest::Contains("first_order_tetrahedron.msh: no second-order triangles"),
                       capsflow::Error);
  CHECK_THROWS_WITH_AS(read_msh(kData + "/first_order_tetrahedron.msh"),
                       doctest::Contains("Triangle 3 (type 2)"), capsflow::Error);
  // truncated in the nodes and in the elements
  const std::string full = msh22(make_sphere(SphereBase::Octahedron, 1));
  for (double frac : {0.2, 0.8}) {
    const std::string path = tmp("truncated_" + std::to_string(frac) + ".msh");
    write_text(path, full.substr(0, static_cast<std::size_t>(frac * full.size())));
    CAPTURE(frac);
    CHECK_THROWS_WITH_AS(read_msh(path), doctest::Contains((path + ": ").c_str()), capsflow::Error);
  }
  write_text(tmp("garbage.msh"), "this is not a mesh\n");
  CHECK_THROWS_WITH_AS(read_msh(tmp("garbage.msh")), doctest::Contains("garbage.msh: gmsh could not read"),
                       capsflow::Error);
  write_text(tmp("bad.geo"), "Sphere(1) = {0, 0, 0, 1;\n");
  CHECK_THROWS_WITH_AS(mesh_geo(tmp("bad.geo")), doctest::Contains("bad.geo: gmsh could not"),
                       capsflow::Error);
  CHECK_THROWS_WITH_AS(gmsh_shape(Shape::Sphere, -1), doctest::Contains("--size"), capsflow::Error);
  // gmsh still works after all these failures
  CHECK(gmsh_shape(Shape::Sphere, 0.5).num_elements() > 0);
}

TEST_CASE("broken meshes in .msh files are refused by the checks, naming the file") {
  SurfaceMesh ref = make_sphere(SphereBase::Octahedron, 2);
  SurfaceMesh holey = ref;
  holey.elems.erase(holey.elems.begin() + 3);
  SurfaceMesh flipped = ref;
  std::swap(flipped.elems[11][1], flipped.elems[11][2]);
  std::swap(flipped.elems[11][3], flipped.elems[11][5]);
  for (auto [name, mesh, fault] :
       {std::tuple{std::string("hole"), holey, std::string("not closed")},
        std::tuple{std::string("flipped"), flipped, std::string("element(s) 11 ")}}) {
    const std::string path = tmp(name + ".msh");
    write_text(path, msh22(mesh));
    SurfaceMesh m = read_msh(path);
    CAPTURE(name);
    CHECK_THROWS_WITH_AS(check_mesh(m), doctest::Contains((path + ": bad mesh").c_str()), capsflow::Error);
    CHECK_THROWS_WITH_AS(check_mesh(m), doctest::Contains(fault.c_str()), capsflow::Error);
  }
  // an inside-out file is fixed
  SurfaceMesh inverted = ref;
  for (auto& e : inverted.elems) flip_element(e);
  write_text(tmp("inverted.msh"), msh22(inverted));
  SurfaceMesh m = read_msh(tmp("inverted.msh"));
  CHECK(check_mesh(m).orientation_fixed);
  CHECK(enclosed_volume(m) > 0);
}

TEST_CASE("gmsh calls from two threads are serialised") {
  int n[2] = {0, 0};
  std::thread t0([&] { n[0] = gmsh_shape(Shape::Sphere, 0.3).num_elements(); });
  std::thread t1([&] { n[1] = gmsh_shape(Shape::Sphere, 0.3).num_elements(); });
  t0.join();
  t1.join();
  CHECK(n[0] > 0);
  CHECK(n[0] == n[1]);
}
