#include "meshes/checks.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include <Eigen/Geometry>

#include "common/error.hpp"
#include "meshes/geometry.hpp"
#include "meshes/p2_basis.hpp"
#include "meshes/triangle_quadrature.hpp"
#include "meshes/parallel.hpp"

namespace capsflow::meshes {
namespace {

using V3 = Eigen::Vector3d;

// "17, 42, 99 and 3 more"
std::string list(const std::vector<int>& ids, std::size_t shown = 5) {
  std::ostringstream s;
  for (std::size_t i = 0; i < std::min(shown, ids.size()); ++i) s << (i ? ", " : "") << ids[i];
  if (ids.size() > shown) s << " and " << ids.size() - shown << " more";
  return s.str();
}

int find_root(std::vector<int>& p, int i) {
  while (p[i] != i) i = p[i] = p[p[i]];
  return i;
}

// Direction (+1 a->b, -1 b->a) of edge {a, b} in element el.
int edge_direction(const Tri6& el, int a, int b) {
  for (int k = 0; k < 3; ++k) {
    if (el[k] == a && el[(k + 1) % 3] == b) return +1;
    if (el[k] == b && el[(k + 1) % 3] == a) return -1;
  }
  return 0;
}

int mid_of(const Tri6& el, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if ((el[k] == a && el[(k + 1) % 3] == b) || (el[k] == b && el[(k + 1) % 3] == a))
      return el[mid_node_of_edge(k)];
  return -1;
}

void check_topology(const SurfaceMesh& m, const Topology& t, MeshReport& r) {
  std::vector<int> holes, nonmanifold, bad_mid, inconsistent_count(m.num_elements(), 0);
  for (std::size_t i = 0; i < t.edges.size(); ++i) {
    const Edge& ed = t.edges[i];
    if (ed.elems.size() == 1) holes.push_back(ed.elems[0]);
    if (ed.elems.size() > 2) nonmanifold.push_back(ed.elems[0]);
    for (int e : ed.elems)
      if (mid_of(m.elems[e], ed.v0, ed.v1) != ed.mid) bad_mid.push_back(e);
    if (ed.elems.size() == 2) {
      const int e0 = ed.elems[0], e1 = ed.elems[1];
      if (edge_direction(m.elems[e0], ed.v0, ed.v1) == edge_direction(m.elems[e1], ed.v0, ed.v1)) {
        ++r.inconsistent_edges;
        ++inconsistent_count[e0];
        ++inconsistent_count[e1];
      }
    }
  }
  r.boundary_edges = static_cast<int>(holes.size());
  r.nonmanifold_edges = static_cast<int>(nonmanifold.size());
  r.bad_mid_nodes = static_cast<int>(bad_mid.size());
  if (!holes.empty())
    r.faults.push_back("not closed: " + std::to_string(holes.size()) +
                       " boundary edge(s) (a hole), at element(s) " + list(holes));
  if (!nonmanifold.empty())
    r.faults.push_back("non-manifold: " + std::to_string(nonmanifold.size()) +
                       " edge(s) shared by more than two elements, e.g. at element(s) " + list(nonmanifold));
  if (!bad_mid.empty())
    r.faults.push_back("elements sharing an edge have different mid-edge nodes (a crack): element(s) " +
                       list(bad_mid));
  if (r.inconsistent_edges > 0) {
    // The culprits are the elements with the most edges against their neighbours.
    const int worst = *std::max_element(inconsistent_count.begin(), inconsistent_count.end());
    std::vector<int> culprits;
    for (int e = 0; e < m.num_elements(); ++e)
      if (inconsistent_count[e] == worst) culprits.push_back(e);
    r.faults.push_back("inconsistent orientation: element(s) " + list(culprits) +
                       " run against their neighbours on " + std::to_string(worst) + " edge(s) (" +
                       std::to_string(r.inconsistent_edges) + " inconsistent edges in all)");
  }

  // Vertex manifoldness: the elements around a vertex, joined across edges through it, form one fan.
  std::vector<int> bad_vertices;
  for (int v = 0; v < m.num_nodes(); ++v) {
    if (!t.is_vertex[v]) continue;
    const int b = t.node_elem_offset[v], n = t.node_elem_offset[v + 1] - b;
    if (n == 0) continue;
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const Tri6& a = m.elems[t.node_elems[b + i]];
        const Tri6& c = m.elems[t.node_elems[b + j]];
        int shared = 0;  // vertex nodes other than v that a and c share
        for (int p = 0; p < 3; ++p)
          for (int q = 0; q < 3; ++q) shared += (a[p] == c[q] && a[p] != v);
        if (shared > 0) parent[find_root(parent, i)] = find_root(parent, j);
      }
    int fans = 0;
    for (int i = 0; i < n; ++i) fans += (find_root(parent, i) == i);
    if (fans > 1) bad_vertices.push_back(v);
  }
  r.nonmanifold_vertices = static_cast<int>(bad_vertices.size());
  if (!bad_vertices.empty())
    r.faults.push_back("non-manifold vertex node(s) " + list(bad_vertices) +
                       " (elements around them form several fans)");
  r.closed = r.boundary_edges == 0;
  r.manifold = r.nonmanifold_edges == 0 && r.nonmanifold_vertices == 0;
  r.consistently_oriented = r.inconsistent_edges == 0;
}

void check_nodes(const SurfaceMesh& m, const Topology& t, MeshReport& r) {
  std::vector<int> unused, mixed;
  std::vector<char> is_mid(m.num_nodes(), 0);
  for (const auto& el : m.elems)
    for (int a = 3; a < 6; ++a) is_mid[el[a]] = 1;
  for (int i = 0; i < m.num_nodes(); ++i) {
    if (t.node_elem_offset[i + 1] == t.node_elem_offset[i]) unused.push_back(i);
    if (is_mid[i] && t.is_vertex[i]) mixed.push_back(i);
  }
  r.unused_nodes = static_cast<int>(unused.size());
  if (!unused.empty()) r.faults.push_back(std::to_string(unused.size()) + " unused node(s): " + list(unused));
  if (!mixed.empty()) r.faults.push_back("node(s) used both as vertex and as mid-edge node: " + list(mixed));

  // Duplicates: sort by x, compare within a window of the tolerance.
  if (m.num_nodes() == 0) return;
  const double diag = (m.x.colwise().maxCoeff() - m.x.colwise().minCoeff()).norm();
  const double tol = 1e-10 * std::max(diag, 1e-300);
  std::vector<int> order(m.num_nodes());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return m.x(a, 0) < m.x(b, 0); });
  std::vector<int> dup;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && m.x(order[j], 0) - m.x(order[i], 0) <= tol; ++j)
      if ((m.x.row(order[j]) - m.x.row(order[i])).norm() <= tol) {
        dup.push_back(std::max(order[i], order[j]));
        break;
      }
  std::sort(dup.begin(), dup.end());
  r.duplicate_nodes = static_cast<int>(dup.size());
  if (!dup.empty())
    r.faults.push_back(std::to_string(dup.size()) +
                       " duplicate node(s) (same position as another): " + list(dup));
}

// Per element in parallel (large meshes), then reduced in element order: the same report on any
// number of threads (the reductions are min / max and ordered lists).
void check_elements(const SurfaceMesh& m, MeshReport& r) {
  const P2Basis basis;
  std::vector<P2Values> pts;
  for (const auto& q : triangle_rule(4).points) pts.push_back(basis.eval(q.xi1, q.xi2));
  for (int I = 0; I < 3; ++I) pts.push_back(basis.eval(basis.node(I).x(), basis.node(I).y()));  // corners too
  struct Element {
    int state = 0;  // 0 sound, 1 degenerate, 2 inverted
    double jac = 1e300, min_angle = 180, max_angle = 0, aspect = 0, lmin = 0, lmax = 0;
  };
  const int ne = m.num_elements();
  std::vector<Element> el(static_cast<std::size_t>(ne));
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
  for (int e = 0; e < ne; ++e) {
    Element& E = el[static_cast<std::size_t>(e)];
    const Eigen::Matrix<double, 6, 3> X = m.element_nodes(e);
    const V3 p0 = X.row(0), p1 = X.row(1), p2 = X.row(2);
    const V3 nflat = (p1 - p0).cross(p2 - p0);  // twice the flat area, along the flat normal
    const double l[3] = {(p1 - p0).norm(), (p2 - p1).norm(), (p0 - p2).norm()};
    E.lmax = std::max({l[0], l[1], l[2]});
    E.lmin = std::min({l[0], l[1], l[2]});
    const double area2 = nflat.norm();
    if (!(area2 > 1e-10 * E.lmax * E.lmax)) {
      E.state = 1;
      continue;
    }
    const V3 nhat = nflat / area2;
    for (const P2Values& v : pts) {
      V3 a1 = V3::Zero(), a2 = V3::Zero();
      for (int I = 0; I < 6; ++I) {
        a1 += v.dN[0][I] * X.row(I).transpose();
        a2 += v.dN[1][I] * X.row(I).transpose();
      }
      E.jac = std::min(E.jac, a1.cross(a2).dot(nhat) / area2);
      if (a1.cross(a2).dot(nhat) <= 0) {
        E.state = 2;
        break;
      }
    }
    // Quality of the vertex triangle.
    const V3 d[3] = {p1 - p0, p2 - p1, p0 - p2};
    for (int k = 0; k < 3; ++k) {
      const V3 u = -d[(k + 2) % 3], w = d[k];  // edges leaving vertex k
      const double ang = std::atan2(u.cross(w).norm(), u.dot(w)) * 180.0 / M_PI;
      E.min_angle = std::min(E.min_angle, ang);
      E.max_angle = std::max(E.max_angle, ang);
    }
    // L_max / (2 sqrt(3) r_in) with r_in = 2A / perimeter: 1 for the equilateral triangle.
    E.aspect = E.lmax * (l[0] + l[1] + l[2]) / (2.0 * std::sqrt(3.0) * area2);
  }
  std::vector<int> degenerate, inverted;
  r.min_jacobian_ratio = ne ? 1e300 : 0;
  double min_angle = 180, max_angle = 0, max_aspect = 0, min_edge = 1e300, max_edge = 0;
  for (int e = 0; e < ne; ++e) {
    const Element& E = el[static_cast<std::size_t>(e)];
    min_edge = std::min(min_edge, E.lmin);
    max_edge = std::max(max_edge, E.lmax);
    if (E.state == 1) {
      degenerate.push_back(e);
      continue;
    }
    r.min_jacobian_ratio = std::min(r.min_jacobian_ratio, E.jac);
    if (E.state == 2) inverted.push_back(e);
    min_angle = std::min(min_angle, E.min_angle);
    max_angle = std::max(max_angle, E.max_angle);
    max_aspect = std::max(max_aspect, E.aspect);
  }
  r.degenerate_elements = static_cast<int>(degenerate.size());
  r.inverted_elements = static_cast<int>(inverted.size());
  if (!degenerate.empty()) r.faults.push_back("degenerate (zero-area) element(s) " + list(degenerate));
  if (!inverted.empty())
    r.faults.push_back("inverted element(s) " + list(inverted) +
                       " (the quadratic map folds: Jacobian not positive at a quadrature point)");
  r.min_angle_deg = min_angle;
  r.max_angle_deg = max_angle;
  r.max_aspect_ratio = max_aspect;
  r.min_edge = min_edge;
  r.max_edge = max_edge;
  r.edge_length_ratio = min_edge > 0 ? max_edge / min_edge : INFINITY;
}

}  // namespace

void flip_element(Tri6& e) {
  std::swap(e[1], e[2]);
  std::swap(e[3], e[5]);
}

MeshReport inspect_mesh(const SurfaceMesh& m) {
  MeshReport r;
  r.source = m.source;
  r.nodes = m.num_nodes();
  r.elements = m.num_elements();
  if (m.num_elements() == 0) {
    r.faults.push_back("no elements");
    return r;
  }
  for (int e = 0; e < m.num_elements(); ++e)
    for (int a : m.elems[e])
      if (a < 0 || a >= m.num_nodes())
        throw Error(m.source + ": element " + std::to_string(e) + " refers to node " + std::to_string(a) +
                    " which does not exist (" + std::to_string(m.num_nodes()) + " nodes)");
  const Topology t = build_topology(m);
  r.vertex_nodes = t.num_vertex_nodes;
  r.edges = static_cast<int>(t.edges.size());
  r.euler_characteristic = r.vertex_nodes - r.edges + r.elements;
  check_topology(m, t, r);
  check_nodes(m, t, r);
  check_elements(m, r);
  r.signed_volume = enclosed_volume(m);
  r.outward = r.closed && r.consistently_oriented && r.signed_volume > 0;
  if (r.closed && r.manifold && r.consistently_oriented && !r.outward)
    r.faults.push_back("normals point inwards (every element is inside out; signed volume " +
                       std::to_string(r.signed_volume) + ")");
  return r;
}

MeshReport element_quality(const SurfaceMesh& m) {
  MeshReport r;
  r.source = m.source;
  r.nodes = m.num_nodes();
  r.elements = m.num_elements();
  check_elements(m, r);
  return r;
}

MeshReport check_mesh(SurfaceMesh& m) {
  MeshReport r = inspect_mesh(m);
  if (r.closed && r.manifold && r.consistently_oriented && r.signed_volume < 0) {
    for (auto& el : m.elems) flip_element(el);
    r = inspect_mesh(m);
    r.orientation_fixed = true;
  }
  if (!r.ok()) {
    std::string msg = "bad mesh:";
    for (const auto& f : r.faults) msg += "\n  " + f;
    throw Error(m.source.empty() ? "mesh" : m.source, 0, msg);
  }
  return r;
}

}  // namespace capsflow::meshes
