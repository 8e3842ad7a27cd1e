#include "coupling/capsule_body.hpp"

#include <cmath>

#include "coupling/shell_structure.hpp"
#include "coupling/subdivision_structure.hpp"
#include "meshes/control_mesh.hpp"

namespace capsflow::coupling {

double scene_thickness(const Scene& s) { return s.bending_modulus > 0 ? 3.0 * std::sqrt(s.bending_modulus) : s.thickness; }

CapsuleBody make_capsule_body(const Scene& s, const meshes::SurfaceMesh& mesh, const shell::ShellOptions& opt) {
  CapsuleBody b;
  if (s.element == "subdivision") {
    meshes::ControlMesh c = meshes::control_mesh_from(mesh, true);
    c.x = meshes::interpolating_control_points(c, mesh.x);
    auto sub = std::make_unique<SubdivisionStructure>(c, opt, parse_marker_choice(s.markers));
    b.markers0 = sub->reference_markers();
    b.surface = sub->surface();
    b.structure = std::move(sub);
    return b;
  }
  b.structure = std::make_unique<ShellStructure>(mesh, opt,
                                                 s.force == "paper" ? shell::IBForceMethod::Paper : shell::IBForceMethod::Nodal);
  b.markers0 = mesh.x;
  b.surface = mesh;
  return b;
}

}  // namespace capsflow::coupling
