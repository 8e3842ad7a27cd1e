#include "meshes/loop_patch.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/error.hpp"

namespace capsflow::meshes {

namespace {

// Regular basis functions (times 12) as sums of coef * u^a v^b w^c, u = 1 - v - w.
struct Term {
  int c, a, b, w;
};
const std::vector<Term> kRegular[12] = {
    {{1, 4, 0, 0}, {2, 3, 1, 0}},
    {{1, 4, 0, 0}, {2, 3, 0, 1}},
    {{1, 4, 0, 0}, {2, 3, 0, 1}, {6, 3, 1, 0}, {6, 2, 1, 1}, {12, 2, 2, 0}, {6, 1, 2, 1}, {6, 1, 3, 0}, {2, 0, 3, 1},
     {1, 0, 4, 0}},
    {{6, 4, 0, 0}, {24, 3, 0, 1}, {24, 2, 0, 2}, {8, 1, 0, 3}, {1, 0, 0, 4}, {24, 3, 1, 0}, {60, 2, 1, 1},
     {36, 1, 1, 2}, {6, 0, 1, 3}, {24, 2, 2, 0}, {36, 1, 2, 1}, {12, 0, 2, 2}, {8, 1, 3, 0}, {6, 0, 3, 1}, {1, 0, 4, 0}},
    {{1, 4, 0, 0}, {6, 3, 0, 1}, {12, 2, 0, 2}, {6, 1, 0, 3}, {1, 0, 0, 4}, {2, 3, 1, 0}, {6, 2, 1, 1}, {6, 1, 1, 2},
     {2, 0, 1, 3}},
    {{2, 1, 3, 0}, {1, 0, 4, 0}},
    {{1, 4, 0, 0}, {6, 3, 0, 1}, {12, 2, 0, 2}, {6, 1, 0, 3}, {1, 0, 0, 4}, {8, 3, 1, 0}, {36, 2, 1, 1}, {36, 1, 1, 2},
     {8, 0, 1, 3}, {24, 2, 2, 0}, {60, 1, 2, 1}, {24, 0, 2, 2}, {24, 1, 3, 0}, {24, 0, 3, 1}, {6, 0, 4, 0}},
    {{1, 4, 0, 0}, {8, 3, 0, 1}, {24, 2, 0, 2}, {24, 1, 0, 3}, {6, 0, 0, 4}, {6, 3, 1, 0}, {36, 2, 1, 1}, {60, 1, 1, 2},
     {24, 0, 1, 3}, {12, 2, 2, 0}, {36, 1, 2, 1}, {24, 0, 2, 2}, {6, 1, 3, 0}, {8, 0, 3, 1}, {1, 0, 4, 0}},
    {{2, 1, 0, 3}, {1, 0, 0, 4}},
    {{2, 0, 3, 1}, {1, 0, 4, 0}},
    {{2, 1, 0, 3}, {1, 0, 0, 4}, {6, 1, 1, 2}, {6, 0, 1, 3}, {6, 1, 2, 1}, {12, 0, 2, 2}, {2, 1, 3, 0}, {6, 0, 3, 1},
     {1, 0, 4, 0}},
    {{1, 0, 0, 4}, {2, 0, 1, 3}},
};

// d^(i+j+k) / du^i dv^j dw^k of u^a v^b w^c, treating u, v, w as independent.
double dmono(int a, int b, int c, int i, int j, int k, double u, double v, double w) {
  auto part = [](int e, int d, double x) {
    if (d > e) return 0.0;
    double f = 1;
    for (int m = 0; m < d; ++m) f *= e - m;
    double p = 1;
    for (int m = 0; m < e - d; ++m) p *= x;
    return f * p;
  };
  return part(a, i, u) * part(b, j, v) * part(c, k, w);
}

// A small mesh around one patch; vertex positions are combinations (weights) of the patch's K
// control points. Points whose subdivision stencil left the piece are marked invalid.
struct Local {
  std::vector<Tri3> tris;
  std::vector<Eigen::VectorXd> w;
  std::vector<char> valid;
  int size() const { return static_cast<int>(w.size()); }
};

int opp(const ControlTopology& t, int p, int q) {
  const int r = t.opposite(p, q);
  if (r < 0) throw Error("Loop patch: incomplete neighbourhood (a corner's fan is open)");
  return r;
}

// Control points of the regular patch over (A, B, C) in the numbering of loop_patch.hpp.
std::array<int, 12> regular_ids(const ControlTopology& t, int A, int B, int C) {
  const int n2 = opp(t, B, A), n4 = opp(t, A, C), n10 = opp(t, C, B);
  return {opp(t, n2, A), opp(t, A, n4), n2, A, n4, opp(t, B, n2), B, C, opp(t, n4, C),
          opp(t, B, opp(t, B, n2)), n10, opp(t, C, n10)};
}

bool regular_corner(const ControlTopology& t, int v) { return t.interior(v) && t.valence(v) == 6; }

Local subdivide(const Local& M, std::map<std::pair<int, int>, int>& edge) {
  const ControlTopology topo(M.tris, M.size(), false);
  const int n = M.size();
  const Eigen::Index K = M.w.front().size();
  Local F;
  F.w.assign(n, Eigen::VectorXd::Zero(K));
  F.valid.assign(n, 0);
  for (int v = 0; v < n; ++v) {
    if (!M.valid[v] || !topo.interior(v)) continue;
    const auto& r = topo.ring(v);
    bool ok = true;
    for (int q : r) ok = ok && M.valid[q];
    if (!ok) continue;
    const double b = loop_beta(static_cast<int>(r.size()));
    F.w[v] = (1.0 - b * r.size()) * M.w[v];
    for (int q : r) F.w[v] += b * M.w[q];
    F.valid[v] = 1;
  }
  auto point = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto [it, inserted] = edge.try_emplace({key.first, key.second}, F.size());
    if (inserted) {
      const int c = topo.opposite(a, b), d = topo.opposite(b, a);
      const bool ok = c >= 0 && d >= 0 && M.valid[a] && M.valid[b] && M.valid[c] && M.valid[d];
      F.w.push_back(ok ? Eigen::VectorXd(0.375 * (M.w[a] + M.w[b]) + 0.125 * (M.w[c] + M.w[d]))
                       : Eigen::VectorXd::Zero(K));
      F.valid.push_back(ok);
    }
    return it->second;
  };
  for (const Tri3& t : M.tris) {
    const int ab = point(t[0], t[1]), bc = point(t[1], t[2]), ca = point(t[2], t[0]);
    F.tris.push_back({t[0], ab, ca});
    F.tris.push_back({ab, t[1], bc});
    F.tris.push_back({ca, bc, t[2]});
    F.tris.push_back({ab, bc, ca});
  }
  return F;
}

// Evaluates the piece's triangle (A, B, C) at (v, w); s = d(piece parameter)/d(patch parameter).
void evaluate(const Local& M, int A, int B, int C, double v, double w, double s, int depth, PatchTable& out) {
  const ControlTopology topo(M.tris, M.size(), false);
  if (regular_corner(topo, A) && regular_corner(topo, B) && regular_corner(topo, C)) {
    const std::array<int, 12> ids = regular_ids(topo, A, B, C);
    const Eigen::Matrix<double, 6, 12> R = regular_patch_basis(v, w);
    out.setZero(6, M.w.front().size());
    for (int i = 0; i < 12; ++i) {
      if (!M.valid[ids[i]]) throw Error("Loop patch: a sub-patch needs a point outside the patch (internal error)");
      for (int r = 0; r < 6; ++r) {
        const double scale = r == 0 ? 1.0 : r < 3 ? s : s * s;
        out.row(r) += (scale * R(r, i)) * M.w[ids[i]].transpose();
      }
    }
    return;
  }
  if (depth > 60 || !(v + w > 0)) throw Error("Loop patch: cannot evaluate at the extraordinary vertex itself");
  std::map<std::pair<int, int>, int> edge;
  const Local F = subdivide(M, edge);
  auto e = [&](int a, int b) { return edge.at(std::minmax(a, b)); };
  const int ab = e(A, B), bc = e(B, C), ca = e(C, A);
  if (v + w <= 0.5) {  // the corner child keeps the extraordinary vertex: recurse on its neighbourhood
    Local R;
    R.w = F.w;
    R.valid = F.valid;
    for (const Tri3& t : F.tris)
      for (int c : t)
        if (c == A || c == ab || c == ca) {
          R.tris.push_back(t);
          break;
        }
    evaluate(R, A, ab, ca, 2 * v, 2 * w, 2 * s, depth + 1, out);
  } else if (v >= 0.5) {
    evaluate(F, ab, B, bc, 2 * v - 1, 2 * w, 2 * s, depth + 1, out);
  } else if (w >= 0.5) {
    evaluate(F, ca, bc, C, 2 * v, 2 * w - 1, 2 * s, depth + 1, out);
  } else {
    evaluate(F, bc, ca, ab, 1 - 2 * v, 1 - 2 * w, -2 * s, depth + 1, out);
  }
}

}  // namespace

Eigen::Matrix<double, 6, 12> regular_patch_basis(double v, double w) {
  const double u = 1.0 - v - w;
  Eigen::Matrix<double, 6, 12> B;
  for (int i = 0; i < 12; ++i) {
    double f[6] = {0, 0, 0, 0, 0, 0};
    for (const Term& t : kRegular[i]) {
      auto d = [&](int du, int dv, int dw) { return dmono(t.a, t.b, t.w, du, dv, dw, u, v, w); };
      // d/dv = D_v - D_u, d/dw = D_w - D_u on polynomials in independent (u, v, w)
      f[0] += t.c * d(0, 0, 0);
      f[1] += t.c * (d(0, 1, 0) - d(1, 0, 0));
      f[2] += t.c * (d(0, 0, 1) - d(1, 0, 0));
      f[3] += t.c * (d(0, 2, 0) - 2 * d(1, 1, 0) + d(2, 0, 0));
      f[4] += t.c * (d(0, 1, 1) - d(1, 1, 0) - d(1, 0, 1) + d(2, 0, 0));
      f[5] += t.c * (d(0, 0, 2) - 2 * d(1, 0, 1) + d(2, 0, 0));
    }
    for (int r = 0; r < 6; ++r) B(r, i) = f[r] / 12.0;
  }
  return B;
}

LoopSurface::LoopSurface(const ControlMesh& m, std::vector<int> triangles) : mesh_(m), nv_(m.num_vertices()) {
  const ControlTopology topo(mesh_.tris, nv_);
  if (triangles.empty()) {
    triangles.resize(mesh_.tris.size());
    for (std::size_t t = 0; t < triangles.size(); ++t) triangles[t] = static_cast<int>(t);
  }
  vt_.resize(nv_);  // triangles around each vertex (for the neighbourhood of an irregular patch)
  for (int t = 0; t < m.num_triangles(); ++t)
    for (int c : mesh_.tris[t]) vt_[c].push_back(t);
  for (int t : triangles) {
    if (t < 0 || t >= m.num_triangles()) throw Error(m.source, 0, "Loop surface: triangle index out of range");
    const Tri3& T = mesh_.tris[t];
    LoopPatch p;
    p.triangle = t;
    int irregular = 0;
    for (int k = 0; k < 3; ++k) {
      if (!topo.interior(T[k]))
        throw Error(m.source, 0, "Loop surface: triangle " + std::to_string(t) + " has a corner on the boundary (" +
                                     "an open surface needs a ring of ghost triangles)");
      if (topo.valence(T[k]) != 6) {
        ++irregular;
        p.rotation = k;
      }
    }
    if (irregular > 1)
      throw Error(m.source, 0, "Loop surface: triangle " + std::to_string(t) +
                                   " has more than one extraordinary vertex (subdivide the control mesh once)");
    for (int k = 0; k < 3; ++k) p.corners[k] = T[(k + p.rotation) % 3];
    p.valence = topo.valence(p.corners[0]);
    if (irregular == 0) {
      const std::array<int, 12> ids = regular_ids(topo, p.corners[0], p.corners[1], p.corners[2]);
      p.nodes.assign(ids.begin(), ids.end());
    } else {
      for (int c : p.corners) {
        if (std::find(p.nodes.begin(), p.nodes.end(), c) == p.nodes.end()) p.nodes.push_back(c);
        for (int q : topo.ring(c))
          if (std::find(p.nodes.begin(), p.nodes.end(), q) == p.nodes.end()) p.nodes.push_back(q);
      }
    }
    patches_.push_back(std::move(p));
  }
}

PatchTable LoopSurface::eval(int k, double v, double w) const {
  const LoopPatch& p = patches_[k];
  if (p.valence == 6) {
    const Eigen::Matrix<double, 6, 12> R = regular_patch_basis(v, w);
    return R;
  }
  // the piece: all triangles at a corner, in the patch's local numbering
  Local M;
  const int K = static_cast<int>(p.nodes.size());
  std::map<int, int> local;
  for (int i = 0; i < K; ++i) local[p.nodes[i]] = i;
  std::vector<int> near;
  for (int c : p.corners) near.insert(near.end(), vt_[c].begin(), vt_[c].end());
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
  for (int t : near) {
    const Tri3& T = mesh_.tris[t];
    M.tris.push_back({local.at(T[0]), local.at(T[1]), local.at(T[2])});
  }
  M.w.assign(K, Eigen::VectorXd::Zero(K));
  for (int i = 0; i < K; ++i) M.w[i](i) = 1.0;
  M.valid.assign(K, 1);
  PatchTable out;
  evaluate(M, local.at(p.corners[0]), local.at(p.corners[1]), local.at(p.corners[2]), v, w, 1.0, 0, out);
  return out;
}

TriangleRule irregular_patch_rule(const TriangleRule& base, int levels) {
  TriangleRule r;
  r.degree = base.degree;
  // the base rule on the triangle (p0, p1, p2) of the reference triangle
  auto add = [&](const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2) {
    const double J = std::abs((p1 - p0).x() * (p2 - p0).y() - (p1 - p0).y() * (p2 - p0).x());  // 2 x area
    for (const QuadPoint& q : base.points) {
      const Eigen::Vector2d p = p0 + q.xi1 * (p1 - p0) + q.xi2 * (p2 - p0);
      r.points.push_back({p.x(), p.y(), q.w * J});
    }
  };
  double s = 1.0;
  for (int l = 0; l < levels; ++l, s *= 0.5) {
    const double h = 0.5 * s;
    add({h, 0}, {s, 0}, {h, h});  // the sub-patch at B
    add({0, h}, {h, h}, {0, s});  // at C
    add({h, 0}, {h, h}, {0, h});  // the middle one
  }
  add({0, 0}, {s, 0}, {0, s});  // the corner left at A
  return r;
}

Eigen::Vector2d LoopSurface::patch_params(int k, const Eigen::Vector3d& b) const {
  const int r = patches_[k].rotation;
  return {b((1 + r) % 3), b((2 + r) % 3)};
}

LimitSampling sample_limit_surface(const LoopSurface& s) {
  const ControlMesh& m = s.control();
  const int nv = m.num_vertices();
  std::vector<Eigen::Triplet<double>> w;
  const Eigen::SparseMatrix<double> L = limit_point_matrix(m);
  for (int c = 0; c < L.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, c); it; ++it) w.emplace_back(it.row(), it.col(), it.value());
  std::map<std::pair<int, int>, int> edge;
  LimitSampling out;
  out.mesh.source = m.source + " (limit surface)";
  for (int k = 0; k < s.num_patches(); ++k) {
    const Tri3& T = m.tris[s.patch(k).triangle];
    Tri6 e{T[0], T[1], T[2], -1, -1, -1};
    for (int j = 0; j < 3; ++j) {
      const auto key = std::minmax(T[j], T[(j + 1) % 3]);
      auto [it, inserted] = edge.try_emplace({key.first, key.second}, nv + static_cast<int>(edge.size()));
      if (inserted) {
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        b(j) = b((j + 1) % 3) = 0.5;
        const Eigen::Vector2d q = s.patch_params(k, b);
        const PatchTable B = s.eval(k, q(0), q(1));
        for (std::size_t i = 0; i < s.patch(k).nodes.size(); ++i)
          if (B(0, i) != 0) w.emplace_back(it->second, s.patch(k).nodes[i], B(0, i));
      }
      e[3 + j] = it->second;
    }
    out.mesh.elems.push_back(e);
  }
  out.P.resize(nv + static_cast<int>(edge.size()), nv);
  out.P.setFromTriplets(w.begin(), w.end());
  out.mesh.x = out.P * m.x;
  return out;
}

}  // namespace capsflow::meshes
