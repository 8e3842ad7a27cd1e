#pragma once
// Control meshes of Loop subdivision surfaces: linear triangles (vertices counter-clockwise seen
// from outside, as for SurfaceMesh), their adjacency (directed edges, ordered vertex rings), one
// step of Loop subdivision, and control meshes made from the 6-node generators.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Sparse>

#include "meshes/surface_mesh.hpp"

namespace capsflow::meshes {

using Tri3 = std::array<int, 3>;

struct ControlMesh {
  Points x;                 // control points
  std::vector<Tri3> tris;   // control triangles
  std::string source;       // for messages

  int num_vertices() const { return static_cast<int>(x.rows()); }
  int num_triangles() const { return static_cast<int>(tris.size()); }
};

// Adjacency of a triangle mesh (consistently oriented, manifold edges; throws otherwise). A vertex
// with more than one fan of triangles is an error, or (strict = false, for pieces of a mesh) is
// just not interior.
class ControlTopology {
public:
  ControlTopology(const std::vector<Tri3>& tris, int num_vertices, bool strict = true);
  int num_vertices() const { return static_cast<int>(ring_.size()); }
  // Triangle containing the directed edge p -> q, and its third vertex (-1 if there is none).
  int triangle_of(int p, int q) const;
  int opposite(int p, int q) const;
  // Neighbours of v counter-clockwise (seen from outside). For a vertex on the boundary the ring
  // starts at the neighbour across the boundary edge leaving v and is open.
  const std::vector<int>& ring(int v) const { return ring_[v]; }
  bool interior(int v) const { return interior_[v] != 0; }  // closed fan of triangles
  int valence(int v) const { return static_cast<int>(ring_[v].size()); }

private:
  const std::vector<Tri3>* tris_;
  std::vector<std::vector<std::pair<int, int>>> out_;  // per vertex p: (q, triangle) for directed edges p -> q
  std::vector<std::vector<int>> ring_;
  std::vector<char> interior_;
};

// Loop's vertex weight beta(n) (Loop 1987): new vertex = (1 - n beta) v + beta sum(neighbours).
double loop_beta(int valence);
// Weight gamma(n) of each neighbour in the limit position (1 - n gamma) v + gamma sum(neighbours).
double loop_limit_weight(int valence);

// One step of Loop subdivision of a closed mesh: vertex points first (same indices), then one
// edge point per edge; each triangle (a, b, c) becomes (a, ab, ca), (ab, b, bc), (ca, bc, c),
// (ab, bc, ca). S (optional) is the subdivision matrix: x_fine = S x_coarse.
ControlMesh loop_subdivide(const ControlMesh& m, Eigen::SparseMatrix<double>* S = nullptr);

// Limit-position matrix L (n x n): the limit points of the control vertices are L x.
Eigen::SparseMatrix<double> limit_point_matrix(const ControlMesh& m);

// Control mesh of a 6-node mesh: each element split into its 4 vertex/mid-node triangles (the
// nodes become the control points; same node count), or (split = false) the vertex triangles
// only (mid nodes dropped, vertices renumbered).
ControlMesh control_mesh_from(const SurfaceMesh& mesh, bool split = true);

// Control points whose limit points are `targets` (one per vertex): solves L c = targets. Used to
// put the limit surface through the nodes of a generated shape.
Points interpolating_control_points(const ControlMesh& m, const Points& targets);

// Flat control grid on [0, lx] x [0, ly] (z = 0): nx x ny cells, each split along its diagonal
// (i, j)-(i+1, j+1), plus one ring of ghost cells outside so that every physical triangle has a
// complete patch. mirror = true flips the diagonals of the ghost cells, making the mesh mirror
// symmetric about the four boundary lines (the corners then have valence 8).
struct ControlGrid {
  ControlMesh mesh;
  std::vector<int> physical;  // triangles inside [0, lx] x [0, ly]
  int nx = 0, ny = 0;
  int index(int i, int j) const { return (j + 1) * (nx + 3) + (i + 1); }  // i in [-1, nx + 1]
};
ControlGrid make_control_grid(int nx, int ny, double lx, double ly, bool mirror = false);

}  // namespace capsflow::meshes
