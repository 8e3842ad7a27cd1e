#include "coupling/bodies/element_family.hpp"

#include "common/error.hpp"
#include "coupling/bodies/shell_structure.hpp"
#include "coupling/bodies/subdivision_structure.hpp"
#include "meshes/control_mesh.hpp"

namespace capsflow::coupling {

namespace {

BodyStructure p2(const BodySpec& spec, const meshes::SurfaceMesh& mesh, const shell::ShellOptions& opt) {
  const auto method = spec.shell.force == "paper" ? shell::IBForceMethod::Paper : shell::IBForceMethod::Nodal;
  auto s = std::make_unique<ShellStructure>(mesh, opt, method);
  s->set_global_constraints(spec.shell.area_constraint, spec.shell.volume_constraint);
  return {std::move(s), mesh.x, mesh};
}

BodyStructure subdivision(const BodySpec& spec, const meshes::SurfaceMesh& mesh, const shell::ShellOptions& opt) {
  meshes::ControlMesh c = meshes::control_mesh_from(mesh, true);
  c.x = meshes::interpolating_control_points(c, mesh.x);
  auto sub = std::make_unique<SubdivisionStructure>(c, opt, parse_marker_choice(spec.shell.markers));
  sub->set_global_constraints(spec.shell.area_constraint, spec.shell.volume_constraint);
  BodyStructure b;
  b.markers0 = sub->reference_markers();
  b.surface = sub->surface();
  b.structure = std::move(sub);
  return b;
}

std::vector<ElementFamily>& all() {
  static std::vector<ElementFamily> f = {
      {"p2", "6-node quadratic triangles (the paper's)", p2},
      {"subdivision", "C1 Loop subdivision patches", subdivision},
  };
  return f;
}

}  // namespace

const std::vector<ElementFamily>& element_families() { return all(); }

void add_element_family(ElementFamily family) {
  for (const ElementFamily& f : all())
    if (f.name == family.name) throw Error("element family '" + family.name + "' exists already");
  all().push_back(std::move(family));
}

const ElementFamily& element_family(const std::string& name) {
  std::string known;
  for (const ElementFamily& f : all()) {
    if (f.name == name) return f;
    known += (known.empty() ? "" : ", ") + f.name;
  }
  throw Error("shell.element: expected " + known + ", got '" + name + "'");
}

}  // namespace capsflow::coupling
