#include "bim/single_layer.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace capsflow::bim {
namespace {

using V2 = Eigen::Vector2d;

// A part of an element's parameter triangle (its corners) and its four halves.
using Part = std::array<V2, 3>;
std::array<Part, 4> halves(const Part& t) {
  const V2 m01 = 0.5 * (t[0] + t[1]), m12 = 0.5 * (t[1] + t[2]), m20 = 0.5 * (t[2] + t[0]);
  return {Part{t[0], m01, m20}, Part{m01, t[1], m12}, Part{m20, m12, t[2]}, Part{m12, m20, m01}};
}

// The rule `base` mapped onto every one of the 4^level sub-triangles of the reference triangle.
std::vector<meshes::QuadPoint> subdivided(const meshes::TriangleRule& base, int level) {
  std::vector<Part> tris{{V2(0, 0), V2(1, 0), V2(0, 1)}};
  for (int l = 0; l < level; ++l) {
    std::vector<Part> next;
    for (const Part& t : tris)
      for (const Part& h : halves(t)) next.push_back(h);
    tris.swap(next);
  }
  std::vector<meshes::QuadPoint> out;
  for (const auto& t : tris) {
    const double det =
        std::abs((t[1] - t[0]).x() * (t[2] - t[0]).y() - (t[1] - t[0]).y() * (t[2] - t[0]).x());
    for (const auto& q : base.points) {
      const V2 xi = t[0] + q.xi1 * (t[1] - t[0]) + q.xi2 * (t[2] - t[0]);
      out.push_back({xi.x(), xi.y(), q.w * det});
    }
  }
  return out;
}

// Duffy rule for a 1/r singularity at the parametric point P: the reference triangle split into the
// triangles (P, A, B) over its edges AB that do not contain P; on each, xi = P + u (A - P) + u v (B - A).
std::vector<meshes::QuadPoint> duffy(const V2& P, int n) {
  std::vector<double> g, w;
  meshes::gauss_legendre_01(n, g, w);
  const std::array<V2, 3> V{V2(0, 0), V2(1, 0), V2(0, 1)};
  std::vector<meshes::QuadPoint> out;
  for (int k = 0; k < 3; ++k) {
    const V2 A = V[k], B = V[(k + 1) % 3];
    const V2 PA = A - P, AB = B - A;
    const double det = std::abs(PA.x() * AB.y() - PA.y() * AB.x());
    if (det < 1e-14) continue;  // P on this edge
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const V2 xi = P + g[i] * PA + g[i] * g[j] * AB;
        out.push_back({xi.x(), xi.y(), w[i] * w[j] * g[i] * det});
      }
  }
  return out;
}

// Position y, area element |a_1 x a_2| and density f(y) of element `el` at a point with basis values N.
inline void point_on(const Points& x, const Points& f, const meshes::Tri6& el, const meshes::P2Values& N,
                     Eigen::Vector3d& y, double& J, Eigen::Vector3d& fq) {
  Eigen::Vector3d a1 = Eigen::Vector3d::Zero(), a2 = a1;
  y.setZero();
  fq.setZero();
  for (int I = 0; I < 6; ++I) {
    const Eigen::Vector3d X = x.row(el[I]).transpose();
    y += N.N[I] * X;
    a1 += N.dN[0][I] * X;  // a_alpha = x_{,alpha}, eq. (7)
    a2 += N.dN[1][I] * X;
    fq += N.N[I] * f.row(el[I]).transpose();
  }
  J = a1.cross(a2).norm();
}

// int over a part of element `el` of G(x0 - y) f(y) dS (no 1/(8 pi mu)) for a target x0 off the
// surface: the part is split into its halves while its centre is closer to x0 than near_factor x its
// diameter (measured on the curved element), at most max_level times; otherwise the base rule.
struct Split {
  const Points &x, &f;
  const meshes::Tri6& el;
  const meshes::P2Basis& basis;
  const meshes::TriangleRule& base;
  double near_factor;
  int max_level;
  Eigen::Vector3d x0;

  Eigen::Vector3d position(const V2& xi) const {
    const meshes::P2Values N = basis.eval(xi.x(), xi.y());
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    for (int I = 0; I < 6; ++I) y += N.N[I] * x.row(el[I]).transpose();
    return y;
  }
  void integrate(const Part& t, int level, Eigen::Vector3d& u) const {
    if (level < max_level) {
      const Eigen::Vector3d p0 = position(t[0]), p1 = position(t[1]), p2 = position(t[2]);
      const double diam = std::max({(p1 - p0).norm(), (p2 - p1).norm(), (p0 - p2).norm()});
      if ((x0 - position((t[0] + t[1] + t[2]) / 3.0)).norm() < near_factor * diam) {
        for (const Part& h : halves(t)) integrate(h, level + 1, u);
        return;
      }
    }
    const V2 e1 = t[1] - t[0], e2 = t[2] - t[0];
    const double det = std::abs(e1.x() * e2.y() - e1.y() * e2.x());
    for (const meshes::QuadPoint& q : base.points) {
      const V2 xi = t[0] + q.xi1 * e1 + q.xi2 * e2;
      Eigen::Vector3d y, fq;
      double J;
      point_on(x, f, el, basis.eval(xi.x(), xi.y()), y, J, fq);
      const Eigen::Vector3d d = x0 - y;
      const double ir = 1.0 / d.norm();
      u += (q.w * det * J * ir) * (fq + d * (d.dot(fq) * ir * ir));  // G . f
    }
  }
};

}  // namespace

SingleLayer::SingleLayer(const meshes::SurfaceMesh& mesh, const SingleLayerOptions& opt)
    : elems_(mesh.elems), topo_(meshes::build_topology(mesh)), opt_(opt), base_(meshes::triangle_rule(opt.far_degree)) {
  if (opt.duffy_points < 2) throw Error("single layer: duffy_points must be >= 2");
  if (!(opt.near_factor > 0)) throw Error("single layer: near_factor must be positive");
  if (opt.max_level < 1) throw Error("single layer: max_level must be >= 1");
  far_ = make_rule(base_.points);
  near2_ = make_rule(subdivided(base_, 2));
  near3_ = make_rule(subdivided(base_, 3));
  for (int k = 0; k < 6; ++k) duffy_[k] = make_rule(duffy(basis_.node(k), opt.duffy_points));
}

SingleLayer::Rule SingleLayer::make_rule(const std::vector<meshes::QuadPoint>& pts) const {
  const meshes::P2Basis basis;
  Rule r;
  r.points = pts;
  for (const auto& q : pts) r.basis.push_back(basis.eval(q.xi1, q.xi2));
  return r;
}

void SingleLayer::integrate(const Points& x, const Points& f, int e, const Rule& r, const Eigen::Vector3d& x0,
                            Eigen::Vector3d& u) const {
  const meshes::Tri6& el = elems_[e];
  for (std::size_t q = 0; q < r.points.size(); ++q) {
    Eigen::Vector3d y, fq;
    double J;
    point_on(x, f, el, r.basis[q], y, J, fq);
    const Eigen::Vector3d d = x0 - y;
    const double ir = 1.0 / d.norm();
    u += (r.points[q].w * J * ir) * (fq + d * (d.dot(fq) * ir * ir));  // G . f
  }
}

namespace {

// Adds sum_s G(x0 - y_s) g_s over sources [s0, s1) to u. The hot loop of the solver: compiled for
// AVX-512 and AVX2 as well, the CPU picks at load time (the build itself targets plain x86-64).
__attribute__((target_clones("avx512f", "avx2", "default"))) void stokeslet_sum(const SingleLayer::Sources& S,
                                                                                std::size_t s0,
                                                                                std::size_t s1,
                                                                                const Eigen::Vector3d& x0,
                                                                                Eigen::Vector3d& u) {
  const double *yx = S.y[0].data(), *yy = S.y[1].data(), *yz = S.y[2].data();
  const double *gx = S.g[0].data(), *gy = S.g[1].data(), *gz = S.g[2].data();
  const double p0 = x0(0), p1 = x0(1), p2 = x0(2);
  double ux = 0, uy = 0, uz = 0;
#pragma omp simd reduction(+ : ux, uy, uz)
  for (std::size_t s = s0; s < s1; ++s) {
    const double dx = p0 - yx[s], dy = p1 - yy[s], dz = p2 - yz[s];
    const double ir = 1.0 / std::sqrt(dx * dx + dy * dy + dz * dz);
    const double t = (dx * gx[s] + dy * gy[s] + dz * gz[s]) * ir * ir * ir;
    ux += gx[s] * ir + dx * t;  // G . g = g / r + d (d . g) / r^3
    uy += gy[s] * ir + dy * t;
    uz += gz[s] * ir + dz * t;
  }
  u += Eigen::Vector3d(ux, uy, uz);
}

}  // namespace

void SingleLayer::prepare(const Points& x, const Points& f, bool near) const {
  const int ne = static_cast<int>(elems_.size());
  std::vector<std::pair<Sources*, const Rule*>> rules{{&far_src_, &far_}};
  if (near) rules.insert(rules.end(), {{&near2_src_, &near2_}, {&near3_src_, &near3_}});
  for (auto [S, r] : rules) {
    S->per_element = static_cast<int>(r->points.size());
    for (int c = 0; c < 3; ++c)
      S->y[c].resize(static_cast<std::size_t>(ne) * S->per_element), S->g[c].resize(S->y[c].size());
  }
  centre_.resize(ne);
  diam_.resize(ne);
#pragma omp parallel for schedule(static)
  for (int e = 0; e < ne; ++e) {
    const meshes::Tri6& el = elems_[e];
    for (auto [S, r] : rules) {
      for (int q = 0; q < S->per_element; ++q) {
        Eigen::Vector3d y, fq;
        double J;
        point_on(x, f, el, r->basis[q], y, J, fq);
        const Eigen::Vector3d g = r->points[q].w * J * fq;
        const std::size_t s = static_cast<std::size_t>(e) * S->per_element + q;
        for (int c = 0; c < 3; ++c) S->y[c][s] = y(c), S->g[c][s] = g(c);
      }
    }
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int I = 0; I < 6; ++I) c += x.row(el[I]).transpose();
    centre_[e] = c / 6.0;
    double d = 0;
    for (int a = 0; a < 3; ++a) d = std::max(d, (x.row(el[a]) - x.row(el[(a + 1) % 3])).norm());
    diam_[e] = d;
  }
}

void SingleLayer::velocity(const Points& x, const Points& f, double mu, Points& u) const {
  const int n = static_cast<int>(x.rows()), ne = static_cast<int>(elems_.size());
  if (f.rows() != n) throw Error("single layer: density and positions differ in size");
  prepare(x, f, true);
  const Sources &far = far_src_, &near2 = near2_src_, &near3 = near3_src_;
  u.resize(n, 3);
  const double scale = 1.0 / (8.0 * M_PI * mu);
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d X0 = x.row(i).transpose();
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    stokeslet_sum(far, 0, far.y[0].size(), X0, v);
    // the far rule's share of element e replaced by an accurate one
    auto replace = [&](int e, const Sources* S, const Rule* duffy) {  // S: near sources, else duffy
      Eigen::Vector3d share = Eigen::Vector3d::Zero(), accurate = share;
      stokeslet_sum(far, std::size_t(e) * far.per_element, std::size_t(e + 1) * far.per_element, X0, share);
      if (S)
        stokeslet_sum(*S, std::size_t(e) * S->per_element, std::size_t(e + 1) * S->per_element, X0, accurate);
      else
        integrate(x, f, e, *duffy, X0, accurate);
      v += accurate - share;
    };
    const int* own0 = topo_.node_elems.data() + topo_.node_elem_offset[i];
    const int* own1 = topo_.node_elems.data() + topo_.node_elem_offset[i + 1];
    for (const int* p = own0; p != own1; ++p) {  // the elements of node i: always the Duffy rule
      int local = 0;
      while (elems_[*p][local] != i) ++local;
      replace(*p, nullptr, &duffy_[local]);
    }
    for (int e = 0; e < ne; ++e) {
      const double dist = (X0 - centre_[e]).norm();
      if (dist >= opt_.near_factor * diam_[e] || std::find(own0, own1, e) != own1) continue;
      replace(e, dist < diam_[e] ? &near3 : &near2, nullptr);
    }
    u.row(i) = scale * v.transpose();
  }
}

void SingleLayer::velocity_at(const Points& x, const Points& f, double mu, const Points& targets, Points& u) const {
  const int n = static_cast<int>(targets.rows()), ne = static_cast<int>(elems_.size());
  if (f.rows() != x.rows()) throw Error("single layer: density and positions differ in size");
  prepare(x, f, false);
  const Sources& far = far_src_;
  u.resize(n, 3);
  const double scale = 1.0 / (8.0 * M_PI * mu);
  const Part whole{V2(0, 0), V2(1, 0), V2(0, 1)};
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d X0 = targets.row(i).transpose();
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    stokeslet_sum(far, 0, far.y[0].size(), X0, v);
    for (int e = 0; e < ne; ++e) {  // near elements: the far rule's share replaced by the recursive split
      if ((X0 - centre_[e]).norm() >= opt_.near_factor * diam_[e]) continue;
      Eigen::Vector3d share = Eigen::Vector3d::Zero(), accurate = share;
      stokeslet_sum(far, std::size_t(e) * far.per_element, std::size_t(e + 1) * far.per_element, X0, share);
      const Split split{x, f, elems_[e], basis_, base_, opt_.near_factor, opt_.max_level, X0};
      for (const Part& p : halves(whole)) split.integrate(p, 1, accurate);
      v += accurate - share;
    }
    u.row(i) = scale * v.transpose();
  }
}

}  // namespace capsflow::bim
