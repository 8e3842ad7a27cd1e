#include "meshes/control_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/SparseLU>

#include "common/error.hpp"

namespace capsflow::meshes {

ControlTopology::ControlTopology(const std::vector<Tri3>& tris, int num_vertices, bool strict)
    : tris_(&tris), out_(num_vertices), ring_(num_vertices), interior_(num_vertices, 0) {
  for (int t = 0; t < static_cast<int>(tris.size()); ++t)
    for (int k = 0; k < 3; ++k) {
      const int p = tris[t][k], q = tris[t][(k + 1) % 3];
      if (p < 0 || p >= num_vertices || q < 0 || q >= num_vertices || p == q)
        throw Error("control mesh: triangle " + std::to_string(t) + " has an invalid vertex");
      for (const auto& e : out_[p])
        if (e.first == q)
          throw Error("control mesh: edge " + std::to_string(p) + " -> " + std::to_string(q) +
                      " is used twice in the same direction (inconsistent orientation or non-manifold edge)");
      out_[p].emplace_back(q, t);
    }
  for (int v = 0; v < num_vertices; ++v) {
    if (out_[v].empty()) continue;
    int start = out_[v].front().first;  // interior: any; boundary: the neighbour q with no edge q -> v
    for (const auto& e : out_[v])
      if (triangle_of(e.first, v) < 0) start = e.first;
    std::vector<int>& r = ring_[v];
    int q = start;
    for (;;) {
      r.push_back(q);
      q = opposite(v, q);
      if (q < 0) break;
      if (q == start) {
        interior_[v] = 1;
        break;
      }
      if (r.size() > out_[v].size()) break;
    }
    const std::size_t fan = interior_[v] ? r.size() : r.size() - 1;  // triangles visited
    if (fan != out_[v].size() && !strict) {
      interior_[v] = 0;
    } else if (fan != out_[v].size()) {
      throw Error("control mesh: vertex " + std::to_string(v) + " is non-manifold (more than one fan of triangles)");
    }
  }
}

int ControlTopology::triangle_of(int p, int q) const {
  for (const auto& e : out_[p])
    if (e.first == q) return e.second;
  return -1;
}

int ControlTopology::opposite(int p, int q) const {
  const int t = triangle_of(p, q);
  if (t < 0) return -1;
  const Tri3& T = (*tris_)[t];
  for (int k = 0; k < 3; ++k)
    if (T[k] != p && T[k] != q) return T[k];
  return -1;
}

double loop_beta(int n) {
  const double c = 0.375 + 0.25 * std::cos(2.0 * M_PI / n);
  return (0.625 - c * c) / n;
}

double loop_limit_weight(int n) { return 1.0 / (n + 3.0 / (8.0 * loop_beta(n))); }

ControlMesh loop_subdivide(const ControlMesh& m, Eigen::SparseMatrix<double>* S) {
  const int nv = m.num_vertices();
  const ControlTopology topo(m.tris, nv);
  for (int v = 0; v < nv; ++v)
    if (!topo.interior(v)) throw Error(m.source, 0, "loop_subdivide: the control mesh must be closed");
  std::vector<Eigen::Triplet<double>> w;
  for (int v = 0; v < nv; ++v) {
    const auto& r = topo.ring(v);
    const double b = loop_beta(static_cast<int>(r.size()));
    w.emplace_back(v, v, 1.0 - b * r.size());
    for (int q : r) w.emplace_back(v, q, b);
  }
  std::map<std::pair<int, int>, int> edge;
  auto edge_point = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto [it, inserted] = edge.try_emplace({key.first, key.second}, nv + static_cast<int>(edge.size()));
    if (inserted) {
      const int id = it->second;
      w.emplace_back(id, a, 0.375);
      w.emplace_back(id, b, 0.375);
      w.emplace_back(id, topo.opposite(a, b), 0.125);
      w.emplace_back(id, topo.opposite(b, a), 0.125);
    }
    return it->second;
  };
  ControlMesh f;
  f.source = m.source + " (Loop-subdivided)";
  f.tris.reserve(4 * m.tris.size());
  for (const Tri3& t : m.tris) {
    const int ab = edge_point(t[0], t[1]), bc = edge_point(t[1], t[2]), ca = edge_point(t[2], t[0]);
    f.tris.push_back({t[0], ab, ca});
    f.tris.push_back({ab, t[1], bc});
    f.tris.push_back({ca, bc, t[2]});
    f.tris.push_back({ab, bc, ca});
  }
  Eigen::SparseMatrix<double> A(nv + static_cast<int>(edge.size()), nv);
  A.setFromTriplets(w.begin(), w.end());
  f.x = A * m.x;
  if (S) *S = A;
  return f;
}

Eigen::SparseMatrix<double> limit_point_matrix(const ControlMesh& m) {
  const int nv = m.num_vertices();
  const ControlTopology topo(m.tris, nv);
  std::vector<Eigen::Triplet<double>> w;
  for (int v = 0; v < nv; ++v) {
    if (!topo.interior(v)) {  // no limit point of its own (a boundary or ghost vertex): identity row
      w.emplace_back(v, v, 1.0);
      continue;
    }
    const auto& r = topo.ring(v);
    const double g = loop_limit_weight(static_cast<int>(r.size()));
    w.emplace_back(v, v, 1.0 - g * r.size());
    for (int q : r) w.emplace_back(v, q, g);
  }
  Eigen::SparseMatrix<double> L(nv, nv);
  L.setFromTriplets(w.begin(), w.end());
  return L;
}

ControlMesh control_mesh_from(const SurfaceMesh& mesh, bool split) {
  ControlMesh c;
  c.source = mesh.source;
  if (split) {
    c.x = mesh.x;
    c.tris.reserve(4 * mesh.elems.size());
    for (const Tri6& e : mesh.elems) {
      c.tris.push_back({e[0], e[3], e[5]});
      c.tris.push_back({e[3], e[1], e[4]});
      c.tris.push_back({e[5], e[4], e[2]});
      c.tris.push_back({e[3], e[4], e[5]});
    }
    return c;
  }
  std::vector<int> id(mesh.num_nodes(), -1);
  int n = 0;
  for (const Tri6& e : mesh.elems)
    for (int a = 0; a < 3; ++a)
      if (id[e[a]] < 0) id[e[a]] = n++;
  c.x.resize(n, 3);
  for (int i = 0; i < mesh.num_nodes(); ++i)
    if (id[i] >= 0) c.x.row(id[i]) = mesh.x.row(i);
  for (const Tri6& e : mesh.elems) c.tris.push_back({id[e[0]], id[e[1]], id[e[2]]});
  return c;
}

Points interpolating_control_points(const ControlMesh& m, const Points& targets) {
  if (targets.rows() != m.num_vertices()) throw Error("interpolating_control_points: one target per vertex needed");
  const Eigen::SparseMatrix<double> L = limit_point_matrix(m);
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(L);
  if (lu.info() != Eigen::Success) throw Error(m.source, 0, "limit-point matrix is singular");
  const Eigen::MatrixXd rhs = targets;
  const Eigen::MatrixXd c = lu.solve(rhs);
  return c;
}

ControlGrid make_control_grid(int nx, int ny, double lx, double ly, bool mirror) {
  if (nx < 1 || ny < 1) throw Error("control grid: need at least one cell in each direction");
  ControlGrid g;
  g.nx = nx;
  g.ny = ny;
  g.mesh.source = "control grid " + std::to_string(nx) + " x " + std::to_string(ny);
  g.mesh.x.resize((nx + 3) * (ny + 3), 3);
  for (int j = -1; j <= ny + 1; ++j)
    for (int i = -1; i <= nx + 1; ++i) g.mesh.x.row(g.index(i, j)) << lx * i / nx, ly * j / ny, 0.0;
  for (int j = -1; j <= ny; ++j)
    for (int i = -1; i <= nx; ++i) {
      const bool gx = i < 0 || i >= nx, gy = j < 0 || j >= ny;
      const int a = g.index(i, j), b = g.index(i + 1, j), c = g.index(i + 1, j + 1), d = g.index(i, j + 1);
      if (!gx && !gy) {
        g.physical.push_back(g.mesh.num_triangles());
        g.physical.push_back(g.mesh.num_triangles() + 1);
      }
      if (mirror && (gx != gy)) {  // the mirror image of the neighbouring physical cell
        g.mesh.tris.push_back({a, b, d});
        g.mesh.tris.push_back({b, c, d});
      } else {
        g.mesh.tris.push_back({a, b, c});
        g.mesh.tris.push_back({a, c, d});
      }
    }
  return g;
}

}  // namespace capsflow::meshes
