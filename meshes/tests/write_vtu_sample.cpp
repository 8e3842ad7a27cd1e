// Writes sample .vtu files (ASCII and binary) and a .pvd for check_vtu.py, which reads them back
// with meshio / VTK:  write_vtu_sample OUTDIR
#include <filesystem>
#include <iostream>

#include "meshes/sphere.hpp"
#include "meshes/vtk.hpp"

using namespace capsflow::meshes;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_vtu_sample OUTDIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  std::filesystem::create_directories(dir);
  const SurfaceMesh m = make_sphere(SphereBase::Octahedron, 1, 2.0);
  VtkData d;
  d.add_point("radius", m.x.rowwise().norm());
  d.add_point("position", m.x);
  Eigen::MatrixXd id(m.num_elements(), 1), c(m.num_elements(), 3);
  for (int e = 0; e < m.num_elements(); ++e) {
    id(e, 0) = e;
    c.row(e) = m.element_nodes(e).topRows(3).colwise().mean();
  }
  d.add_cell("element", id);
  d.add_cell("centroid", c);
  write_vtu(dir + "/ascii.vtu", m, d, VtkEncoding::Ascii);
  write_vtu(dir + "/binary.vtu", m, d, VtkEncoding::Binary);
  PvdCollection pvd(dir + "/series.pvd", false);
  pvd.add(0.0, "ascii.vtu");
  pvd.add(0.5, "binary.vtu");
  return 0;
}
