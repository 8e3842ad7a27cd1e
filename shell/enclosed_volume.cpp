#include "shell/enclosed_volume.hpp"
#include "shell/parallel.hpp"

#include <numeric>

#include <unsupported/Eigen/AutoDiff>

namespace capsflow::shell {

namespace {

template <class T>
using Nodes = Eigen::Matrix<T, 6, 3>;

// Element volume contribution and its gradient G (6 x 3):
// d[x . (a1 x a2)] = dx . v + da1 . (a2 x x) + da2 . (x x a1).
template <class T>
T element_volume(const Nodes<T>& X, const std::vector<meshes::P2Values>& basis, const meshes::TriangleRule& rule,
                 Nodes<T>* G) {
  using V3 = Eigen::Matrix<T, 3, 1>;
  T vol(0);
  if (G) G->setZero();
  for (std::size_t k = 0; k < rule.points.size(); ++k) {
    const auto& B = basis[k];
    V3 x = V3::Zero(), a1 = V3::Zero(), a2 = V3::Zero();
    for (int I = 0; I < 6; ++I) {
      const V3 XI = X.row(I).transpose();
      x += B.N[I] * XI;
      a1 += B.dN[0][I] * XI;
      a2 += B.dN[1][I] * XI;
    }
    const double w = rule.points[k].w / 3.0;
    const V3 v = a1.cross(a2);
    vol += w * x.dot(v);
    if (G) {
      const V3 g1 = a2.cross(x), g2 = x.cross(a1);
      for (int I = 0; I < 6; ++I) G->row(I) += (w * (B.N[I] * v + B.dN[0][I] * g1 + B.dN[1][I] * g2)).transpose();
    }
  }
  return vol;
}

// Element area int |a1 x a2| and optionally its gradient G (6 x 3): with n = v / |v|,
// d|v| = n . (da1 x a2 + a1 x da2) = da1 . (a2 x n) + da2 . (n x a1).
double element_area(const Nodes<double>& X, const std::vector<meshes::P2Values>& basis, const meshes::TriangleRule& rule,
                    Nodes<double>* G) {
  using V3 = Eigen::Vector3d;
  double area = 0;
  if (G) G->setZero();
  for (std::size_t k = 0; k < rule.points.size(); ++k) {
    const auto& B = basis[k];
    V3 a1 = V3::Zero(), a2 = V3::Zero();
    for (int I = 0; I < 6; ++I) {
      a1 += B.dN[0][I] * X.row(I).transpose();
      a2 += B.dN[1][I] * X.row(I).transpose();
    }
    const V3 v = a1.cross(a2);
    const double j = v.norm(), w = rule.points[k].w;
    area += w * j;
    if (G && j > 0) {
      const V3 n = v / j, g1 = a2.cross(n), g2 = n.cross(a1);
      for (int I = 0; I < 6; ++I) G->row(I) += (w * (B.dN[0][I] * g1 + B.dN[1][I] * g2)).transpose();
    }
  }
  return area;
}

}  // namespace

EnclosedVolume::EnclosedVolume(const meshes::SurfaceMesh& mesh)
    : elems_(mesh.elems), rule_(meshes::triangle_rule(4)), gather_(mesh), pattern_(mesh) {
  const meshes::P2Basis b;
  for (const auto& q : rule_.points) basis_.push_back(b.eval(q.xi1, q.xi2));
  ge_.resize(elems_.size());
  ve_.resize(elems_.size());
  ae_.resize(elems_.size());
}

double EnclosedVolume::area(const Points& x, Points* g) const {
  const int ne = static_cast<int>(elems_.size());
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
  for (int e = 0; e < ne; ++e) {
    Nodes<double> X;
    for (int a = 0; a < 6; ++a) X.row(a) = x.row(elems_[e][a]);
    ae_[e] = element_area(X, basis_, rule_, g ? &ge_[e] : nullptr);
  }
  if (g) gather_.gather(ge_, *g);
  return std::accumulate(ae_.begin(), ae_.end(), 0.0);
}

double EnclosedVolume::volume(const Points& x) const {
  const int ne = static_cast<int>(elems_.size());
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
  for (int e = 0; e < ne; ++e) {
    Nodes<double> X;
    for (int a = 0; a < 6; ++a) X.row(a) = x.row(elems_[e][a]);
    ve_[e] = element_volume<double>(X, basis_, rule_, nullptr);
  }
  return std::accumulate(ve_.begin(), ve_.end(), 0.0);
}

double EnclosedVolume::gradient(const Points& x, Points& g) const {
  const int ne = static_cast<int>(elems_.size());
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
  for (int e = 0; e < ne; ++e) {
    Nodes<double> X;
    for (int a = 0; a < 6; ++a) X.row(a) = x.row(elems_[e][a]);
    ve_[e] = element_volume<double>(X, basis_, rule_, &ge_[e]);
  }
  gather_.gather(ge_, g);
  return std::accumulate(ve_.begin(), ve_.end(), 0.0);
}

const SparseMatrix& EnclosedVolume::hessian(const Points& x) const {
  using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 18, 1>>;
  const int ne = static_cast<int>(elems_.size());
  He_.resize(ne);
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
  for (int e = 0; e < ne; ++e) {
    Nodes<Dual> X, G;
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 3; ++c) X(a, c) = Dual(x(elems_[e][a], c), 18, 3 * a + c);
    element_volume<Dual>(X, basis_, rule_, &G);
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 3; ++c) He_[e].row(3 * a + c) = G(a, c).derivatives().transpose();
  }
  pattern_.assemble(He_, H_);
  return H_;
}

}  // namespace capsflow::shell
