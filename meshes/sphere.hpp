#pragma once
// Sphere meshes by recursive subdivision of a platonic solid; mid-edge nodes on the sphere.
// Octahedron: 8 * 4^K elements (K = 2..5 gives the paper's 128, 512, 2048, 8192);
// icosahedron: 20 * 4^K (K = 4, 5 give 5120 / 10242 nodes and 20480 / 40962 nodes).
#include <string>

#include "meshes/surface_mesh.hpp"

namespace capsflow::meshes {

enum class SphereBase { Octahedron, Icosahedron };

SphereBase parse_sphere_base(const std::string& name);  // "octa" | "icosa"
SurfaceMesh make_sphere(SphereBase base, int refine, double radius = 1.0);
// The octahedral or icosahedral sphere whose element count is `elements` (throws if none).
SurfaceMesh make_sphere_with_elements(int elements, double radius = 1.0);

}  // namespace capsflow::meshes
