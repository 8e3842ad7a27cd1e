#pragma once
// Where bodies may start. check_placement: every body inside the box (between the walls, and no
// longer than the periodic lengths, which would make it touch its own image) and no two bodies
// overlapping (a node of one inside the other, with the periodic images in x and y): an Error
// naming the bodies. random_packing: the centres of a random suspension at a volume fraction —
// random sequential addition of the bodies' bounding spheres, non-overlapping with a gap, clear of
// the walls, periodic in x and y, reproducible from the seed.
#include <cstdint>
#include <string>
#include <vector>

#include "coupling/scene.hpp"
#include "meshes/surface_mesh.hpp"

namespace capsflow::coupling {

struct Box {
  double lx = 10, ly = 10, lz = 10;
  bool bounded = true;  // false: unbounded (boundary integrals): no walls, no images
};

// Throws Error("SOURCE: ...") naming the bodies (capsule[i]) that leave the box or overlap.
void check_placement(const std::vector<meshes::SurfaceMesh>& surfaces, const Box& box, const std::string& source);

// Is point p inside the closed surface m (its generalized winding number > 1/2; corner triangles)?
bool inside_surface(const meshes::SurfaceMesh& m, const Eigen::Vector3d& p);

struct PackingRequest {
  double volume_fraction = 0.1;
  double body_volume = 4.18879020478639;  // of one body (the unit sphere's)
  double bounding_radius = 1;             // a sphere around one body about its centre
  double gap = 0.2;                       // between bounding spheres
  double wall_gap = 0.2;                  // from a bounding sphere to the walls
  std::uint64_t seed = 1;
  int max_attempts = 200000;
};
// The centres (z from -lz/2 to lz/2, x in [0, lx), y in [0, ly)); throws Error when the fraction
// cannot be packed so (it says the densest it reached).
std::vector<Vec3> random_packing(const Box& box, const PackingRequest& r);

}  // namespace capsflow::coupling
