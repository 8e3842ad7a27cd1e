#include "meshes/geometry.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "common/error.hpp"
#include "meshes/p2_basis.hpp"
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

// Calls f(x, n, w) at every quadrature point of every element, n = a_1 x a_2 (not normalised).
template <class F>
void for_each_point(const SurfaceMesh& m, int degree, F&& f) {
  const TabulatedRule rule(degree);
  for (int e = 0; e < m.num_elements(); ++e) {
    const Eigen::Matrix<double, 6, 3> X = m.element_nodes(e);
    for (std::size_t q = 0; q < rule.w.size(); ++q) {
      const P2Values& v = rule.v[q];
      Eigen::Vector3d x = Eigen::Vector3d::Zero(), a1 = x, a2 = x;
      for (int I = 0; I < 6; ++I) {
        const Eigen::Vector3d xi = X.row(I).transpose();
        x += v.N[I] * xi;
        a1 += v.dN[0][I] * xi;
        a2 += v.dN[1][I] * xi;
      }
      f(x, a1.cross(a2), rule.w[q]);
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

MassProperties mass_properties(const SurfaceMesh& m) {
  MassProperties p;
  p.area = surface_area(m);
  p.volume = enclosed_volume(m);
  p.centroid = volume_centroid(m);
  p.second_moment = second_moment(m, p.centroid);
  p.inertia = p.second_moment.trace() * Eigen::Matrix3d::Identity() - p.second_moment;
  return p;
}

}  // namespace capsflow::meshes
