#include "meshes/geometry.hpp"

#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "common/error.hpp"
#include "meshes/p2_basis.hpp"
#include "meshes/parallel.hpp"
#include "meshes/triangle_quadrature.hpp"

namespace capsflow::meshes {
namespace {

// Basis values at the points of a rule, evaluated once.
struct TabulatedRule {
  std::vector<P2Values> v;
  std::vector<double> w;
  explicit TabulatedRule(int degree) {
    const P2Basis basis;
    for (const auto& q : triangle_rule(degree).points) {
      v.push_back(basis.eval(q.xi1, q.xi2));
      w.push_back(q.w);
    }
  }
};

// Position x and n = a_1 x a_2 (not normalised) at a tabulated point of an element with nodes X.
void point_at(const Eigen::Matrix<double, 6, 3>& X, const P2Values& v, Eigen::Vector3d& x, Eigen::Vector3d& n) {
  Eigen::Vector3d a1 = Eigen::Vector3d::Zero(), a2 = a1;
  x.setZero();
  for (int I = 0; I < 6; ++I) {
    const Eigen::Vector3d xi = X.row(I).transpose();
    x += v.N[I] * xi;
    a1 += v.dN[0][I] * xi;
    a2 += v.dN[1][I] * xi;
  }
  n = a1.cross(a2);
}

// Calls f(x, n, w) at every quadrature point of every element.
template <class F>
void for_each_point(const SurfaceMesh& m, int degree, F&& f) {
  const TabulatedRule rule(degree);
  Eigen::Vector3d x, n;
  for (int e = 0; e < m.num_elements(); ++e) {
    const Eigen::Matrix<double, 6, 3> X = m.element_nodes(e);
    for (std::size_t q = 0; q < rule.w.size(); ++q) {
      point_at(X, rule.v[q], x, n);
      f(x, n, rule.w[q]);
    }
  }
}

}  // namespace

double surface_area(const SurfaceMesh& m, int rule_degree) {
  double A = 0;
  for_each_point(m, rule_degree,
                 [&](const Eigen::Vector3d&, const Eigen::Vector3d& n, double w) { A += w * n.norm(); });
  return A;
}

double enclosed_volume(const SurfaceMesh& m) {
  double V = 0;
  for_each_point(m, 4,
                 [&](const Eigen::Vector3d& x, const Eigen::Vector3d& n, double w) { V += w * x.dot(n); });
  return V / 3.0;
}

Eigen::Vector3d volume_centroid(const SurfaceMesh& m) {
  // Shift by the node mean first: the moments are then small and well conditioned.
  const Eigen::Vector3d o = m.x.colwise().mean().transpose();
  double V = 0;
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for_each_point(m, 6, [&](const Eigen::Vector3d& x, const Eigen::Vector3d& n, double w) {
    const Eigen::Vector3d y = x - o;
    const double yn = y.dot(n);
    V += w * yn / 3.0;
    s += w * y * yn / 4.0;
  });
  if (V == 0) throw Error(m.source + ": zero enclosed volume, no centroid");
  return o + s / V;
}

Eigen::Matrix3d second_moment(const SurfaceMesh& m, const Eigen::Vector3d& c) {
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for_each_point(m, 8, [&](const Eigen::Vector3d& x, const Eigen::Vector3d& n, double w) {
    const Eigen::Vector3d y = x - c;
    S += (w * y.dot(n) / 5.0) * (y * y.transpose());
  });
  return S;
}

Eigen::Matrix3d second_moment(const SurfaceMesh& m) {
  return second_moment(m, volume_centroid(m));
}

Eigen::Matrix3d inertia_tensor(const SurfaceMesh& m) {
  const Eigen::Matrix3d S = second_moment(m);
  return S.trace() * Eigen::Matrix3d::Identity() - S;
}

InertiaEllipsoid equal_inertia_ellipsoid(const Eigen::Matrix3d& S) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (S + S.transpose()));
  const Eigen::Vector3d s = es.eigenvalues();  // increasing
  if (!(s(0) > 0)) throw Error("equal_inertia_ellipsoid: second-moment tensor is not positive definite");
  // s_i = k P a_i^2 with k = 4 pi / 15, P = a1 a2 a3  =>  s1 s2 s3 = k^3 P^5.
  const double k = 4.0 * M_PI / 15.0;
  const double P = std::pow(s.prod() / (k * k * k), 0.2);
  InertiaEllipsoid E;
  for (int i = 0; i < 3; ++i) {
    E.semi_axes(i) = std::sqrt(s(2 - i) / (k * P));
    E.axes.col(i) = es.eigenvectors().col(2 - i);
  }
  return E;
}

InertiaEllipsoid equal_inertia_ellipsoid(const SurfaceMesh& m) {
  return equal_inertia_ellipsoid(second_moment(m));
}

// One parallel pass over the elements: per element the area (its own rule, as surface_area) and,
// at the degree-8 points, the volume, first and second moments about the node mean o (their
// integrands y.n, y (y.n), y y^T (y.n) have degrees 4, 6, 8 on a P2 surface: the degree-8 rule is
// exact for them); then the elements' sums in element order (bitwise the same on any number of
// threads) and the shift to the centroid, S_c = S_o - V d d^T with d = c - o.
MassProperties mass_properties(const SurfaceMesh& m) {
  const TabulatedRule ra(6), rv(8);
  const int ne = m.num_elements();
  const Eigen::Vector3d o = m.x.colwise().mean().transpose();
  constexpr int K = 11;  // A, V, s (3), S (xx, yy, zz, xy, xz, yz)
  std::vector<double> part(std::size_t(ne) * K);
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
  for (int e = 0; e < ne; ++e) {
    const Eigen::Matrix<double, 6, 3> X = m.element_nodes(e);
    Eigen::Vector3d x, n;
    double* q = part.data() + std::size_t(e) * K;
    double A = 0;
    for (std::size_t i = 0; i < ra.w.size(); ++i) {
      point_at(X, ra.v[i], x, n);
      A += ra.w[i] * n.norm();
    }
    double V = 0;
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < rv.w.size(); ++i) {
      point_at(X, rv.v[i], x, n);
      const Eigen::Vector3d y = x - o;
      const double yn = rv.w[i] * y.dot(n);
      V += yn / 3.0;
      s += (yn / 4.0) * y;
      S += (yn / 5.0) * (y * y.transpose());
    }
    q[0] = A, q[1] = V, q[2] = s(0), q[3] = s(1), q[4] = s(2);
    q[5] = S(0, 0), q[6] = S(1, 1), q[7] = S(2, 2), q[8] = S(0, 1), q[9] = S(0, 2), q[10] = S(1, 2);
  }
  double sum[K] = {};
  for (int e = 0; e < ne; ++e)
    for (int k = 0; k < K; ++k) sum[k] += part[std::size_t(e) * K + k];
  MassProperties p;
  p.area = sum[0];
  p.volume = sum[1];
  if (p.volume == 0) throw Error(m.source + ": zero enclosed volume, no centroid");
  const Eigen::Vector3d d = Eigen::Vector3d(sum[2], sum[3], sum[4]) / p.volume;
  p.centroid = o + d;
  Eigen::Matrix3d So;
  So << sum[5], sum[8], sum[9], sum[8], sum[6], sum[10], sum[9], sum[10], sum[7];
  p.second_moment = So - p.volume * d * d.transpose();
  p.inertia = p.second_moment.trace() * Eigen::Matrix3d::Identity() - p.second_moment;
  return p;
}

}  // namespace capsflow::meshes
