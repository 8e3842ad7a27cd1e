// VTK output: base64 against RFC 4648 vectors, file structure and sizes, field-size errors,
// .pvd append/reload. (check_vtu.py reads the files back with meshio and VTK.)
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "meshes/sphere.hpp"
#include "meshes/vtk.hpp"

using namespace capsflow::meshes;

namespace {
std::string tmp(const std::string& name) {
  return CAPSFLOW_BINARY_DIR "/meshes/test_vtk_" + name;
}
std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}
std::size_t count(const std::string& s, const std::string& w) {
  std::size_t n = 0;
  for (auto p = s.find(w); p != std::string::npos; p = s.find(w, p + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("base64 matches RFC 4648 test vectors") {
  auto b64 = [](const std::string& s) {
    return base64_encode(reinterpret_cast<const unsigned char*>(s.data()), s.size());
  };
  CHECK(b64("") == "");
  CHECK(b64("f") == "Zg==");
  CHECK(b64("fo") == "Zm8=");
  CHECK(b64("foo") == "Zm9v");
  CHECK(b64("foob") == "Zm9vYg==");
  CHECK(b64("fooba") == "Zm9vYmE=");
  CHECK(b64("foobar") == "Zm9vYmFy");
}

TEST_CASE("vtu files: quadratic triangle cells, ascii values round-trip") {
  const SurfaceMesh m = make_sphere(SphereBase::Icosahedron, 1);
  VtkData d;
  d.add_point("r", m.x.rowwise().norm());
  d.add_cell("v", Eigen::MatrixXd::Ones(m.num_elements(), 3));
  write_vtu(tmp("a.vtu"), m, d, VtkEncoding::Ascii);
  write_vtu(tmp("b.vtu"), m, d, VtkEncoding::Binary);
  const std::string a = slurp(tmp("a.vtu")), b = slurp(tmp("b.vtu"));
  for (const std::string& s : {a, b}) {
    CHECK(s.find("NumberOfPoints=\"" + std::to_string(m.num_nodes()) + "\"") != std::string::npos);
    CHECK(s.find("NumberOfCells=\"" + std::to_string(m.num_elements()) + "\"") != std::string::npos);
    CHECK(count(s, "<DataArray") == 6);
    CHECK(s.find("Name=\"v\" NumberOfComponents=\"3\"") != std::string::npos);
  }
  CHECK(count(a, " 22") >= static_cast<std::size_t>(m.num_elements()));  // the type array
  CHECK(count(b, "format=\"binary\"") == 6);
  // the ascii points parse back to the exact doubles
  const auto p = a.find("Name=\"Points\"");
  std::istringstream in(a.substr(a.find('>', p) + 1));
  for (int i = 0; i < m.num_nodes(); ++i)
    for (int c = 0; c < 3; ++c) {
      double v = 0;
      in >> v;
      CHECK(v == m.x(i, c));
    }
}

TEST_CASE("vtu field errors name the field and the file") {
  const SurfaceMesh m = make_sphere(SphereBase::Octahedron, 0);
  VtkData d;
  d.add_point("short", Eigen::MatrixXd::Zero(m.num_nodes() - 1, 1));
  CHECK_THROWS_WITH_AS(write_vtu(tmp("bad.vtu"), m, d), doctest::Contains("point field 'short' is"),
                       capsflow::Error);
  VtkData e;
  e.add_cell("two", Eigen::MatrixXd::Zero(m.num_elements(), 2));
  CHECK_THROWS_WITH_AS(write_vtu(tmp("bad.vtu"), m, e), doctest::Contains("cell field 'two'"),
                       capsflow::Error);
  write_vtu(tmp("file.vtu"), m);
  CHECK_THROWS_AS(write_vtu(tmp("file.vtu") + "/x.vtu", m), capsflow::Error);  // parent is a file
}

TEST_CASE("pvd collections append, reload, and drop entries a restart overwrites") {
  const std::string path = tmp("series.pvd");
  {
    PvdCollection p(path, false);
    p.add(0.0, "s0.vtu");
    p.add(0.25, "s1.vtu");
    p.add(0.5, "s2.vtu");
  }
  PvdCollection q(path);
  REQUIRE(q.entries().size() == 3);
  CHECK(q.entries()[1].time == 0.25);
  CHECK(q.entries()[2].file == "s2.vtu");
  q.add(0.25, "s1b.vtu");  // resumed from t = 0.25
  PvdCollection r(path);
  REQUIRE(r.entries().size() == 2);
  CHECK(r.entries()[1].file == "s1b.vtu");
  CHECK(count(slurp(path), "<DataSet") == 2);
}
