#pragma once
// Mesh checks: topology (closed, manifold edges and vertices, consistent orientation, outward
// normals), elements (degenerate or inverted quadratic map: Jacobian at quadrature points), nodes
// (duplicates, unused, mid-edge consistency), and quality of the vertex triangles.
#include <string>
#include <vector>

#include "meshes/surface_mesh.hpp"

namespace capsflow::meshes {

struct MeshReport {
  std::string source;
  int nodes = 0, elements = 0, vertex_nodes = 0, edges = 0;
  // topology
  int boundary_edges = 0;        // edges with one element (holes)
  int nonmanifold_edges = 0;     // edges with more than two elements
  int nonmanifold_vertices = 0;  // vertices whose elements form more than one fan
  int inconsistent_edges = 0;    // interior edges run the same way in both elements
  int euler_characteristic = 0;  // V - E + F of the vertex graph (2 for a sphere)
  bool closed = false, manifold = false, consistently_oriented = false;
  bool outward = false;            // signed enclosed volume > 0 (closed, oriented meshes)
  bool orientation_fixed = false;  // check_mesh() flipped every element (was inside out)
  double signed_volume = 0;
  // nodes
  int unused_nodes = 0, duplicate_nodes = 0, bad_mid_nodes = 0;
  // elements (Jacobian of the quadratic map relative to the flat triangle's, at quadrature points)
  int degenerate_elements = 0, inverted_elements = 0;
  double min_jacobian_ratio = 0;
  // quality of the vertex triangles
  double min_angle_deg = 0, max_angle_deg = 0, max_aspect_ratio = 0;  // aspect 1 = equilateral
  double min_edge = 0, max_edge = 0, edge_length_ratio = 0;           // max / min edge
  std::vector<std::string> faults;  // one line per fault, naming elements/nodes (0-based)

  bool ok() const { return faults.empty(); }
};

// Inspects without changing anything.
MeshReport inspect_mesh(const SurfaceMesh& m);
// The element checks of inspect_mesh only (degenerate and inverted elements, Jacobian ratio,
// angles, aspect ratio, edges): for a deformed copy of a mesh whose topology was checked (a run's
// capsule at every output); no topology, node or orientation checks (faults: the elements' only).
MeshReport element_quality(const SurfaceMesh& m);
// Inspects, flips every element if the mesh is consistently oriented but inside out (reported in
// orientation_fixed), and throws capsflow::Error "<source>: <faults>" if any fault remains.
MeshReport check_mesh(SurfaceMesh& m);

// Reverses the orientation of element e in place (0,1,2,3,4,5) -> (0,2,1,5,4,3).
void flip_element(Tri6& e);

}  // namespace capsflow::meshes
