#pragma once
// SurfaceMesh: a closed (or open) surface of 6-node quadratic triangles.
//
// Node numbering inside an element (reference triangle, coordinates (xi1, xi2)):
//
//        2 (0,1)
//        | .
//        5   4          vertex nodes 0, 1, 2;
//        |     .        mid-edge nodes 3 = edge (0,1), 4 = edge (1,2), 5 = edge (2,0)
//        0--3---1 (1,0)
//
// Counter-clockwise order 0 -> 1 -> 2 seen from outside: a_1 x a_2 points out of the body.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace capsflow::meshes {

using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;  // one node per row
using Tri6 = std::array<int, 6>;

struct SurfaceMesh {
  Points x;                   // node positions
  std::vector<Tri6> elems;    // connectivity, numbering above
  std::string source;         // where it came from (generator or file), for messages

  int num_nodes() const { return static_cast<int>(x.rows()); }
  int num_elements() const { return static_cast<int>(elems.size()); }
  // The 6 node positions of element e as a 6x3 matrix.
  Eigen::Matrix<double, 6, 3> element_nodes(int e) const;
};

// Local mid-edge node of local edge k (k = 0,1,2 joins vertices k and (k+1)%3).
constexpr int mid_node_of_edge(int k) { return 3 + k; }

// One edge of the vertex graph: the two vertex nodes (v0 < v1), its mid node and its elements.
struct Edge {
  int v0 = -1, v1 = -1, mid = -1;
  std::vector<int> elems;  // 1 = boundary edge, 2 = interior, > 2 = non-manifold
};

// Adjacency of a mesh (built once, read-only).
struct Topology {
  std::vector<int> node_elem_offset;  // CSR: elements of node i are node_elems[off[i] .. off[i+1])
  std::vector<int> node_elems;
  std::vector<Edge> edges;
  std::vector<char> is_vertex;        // 1 for vertex nodes, 0 for mid-edge nodes
  int num_vertex_nodes = 0;

  int num_boundary_edges() const;
  int num_nonmanifold_edges() const;
};

Topology build_topology(const SurfaceMesh& mesh);

}  // namespace capsflow::meshes
