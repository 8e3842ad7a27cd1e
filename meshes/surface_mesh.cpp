#include "meshes/surface_mesh.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace capsflow::meshes {

Eigen::Matrix<double, 6, 3> SurfaceMesh::element_nodes(int e) const {
  Eigen::Matrix<double, 6, 3> X;
  for (int a = 0; a < 6; ++a) X.row(a) = x.row(elems[e][a]);
  return X;
}

int Topology::num_boundary_edges() const {
  return static_cast<int>(std::count_if(edges.begin(), edges.end(), [](const Edge& e) { return e.elems.size() == 1; }));
}

int Topology::num_nonmanifold_edges() const {
  return static_cast<int>(std::count_if(edges.begin(), edges.end(), [](const Edge& e) { return e.elems.size() > 2; }));
}

Topology build_topology(const SurfaceMesh& mesh) {
  Topology t;
  const int n = mesh.num_nodes();
  t.node_elem_offset.assign(n + 1, 0);
  for (const auto& el : mesh.elems)
    for (int a : el) ++t.node_elem_offset[a + 1];
  for (int i = 0; i < n; ++i) t.node_elem_offset[i + 1] += t.node_elem_offset[i];
  t.node_elems.resize(t.node_elem_offset[n]);
  std::vector<int> fill(t.node_elem_offset.begin(), t.node_elem_offset.end() - 1);
  for (int e = 0; e < mesh.num_elements(); ++e)
    for (int a : mesh.elems[e]) t.node_elems[fill[a]++] = e;

  t.is_vertex.assign(n, 0);
  for (const auto& el : mesh.elems)
    for (int a = 0; a < 3; ++a) t.is_vertex[el[a]] = 1;
  t.num_vertex_nodes = static_cast<int>(std::count(t.is_vertex.begin(), t.is_vertex.end(), 1));

  std::map<std::pair<int, int>, int> index;
  for (int e = 0; e < mesh.num_elements(); ++e) {
    const auto& el = mesh.elems[e];
    for (int k = 0; k < 3; ++k) {
      const int a = el[k], b = el[(k + 1) % 3];
      const auto key = std::minmax(a, b);
      auto [it, inserted] = index.try_emplace({key.first, key.second}, static_cast<int>(t.edges.size()));
      if (inserted) {
        Edge ed;
        ed.v0 = key.first;
        ed.v1 = key.second;
        ed.mid = el[mid_node_of_edge(k)];
        t.edges.push_back(ed);
      }
      t.edges[it->second].elems.push_back(e);
    }
  }
  return t;
}

}  // namespace capsflow::meshes
