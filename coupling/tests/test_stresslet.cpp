// The stresslet of a body: symmetric, independent of the origin for a force-free load, covariant
// under rotations, a force dipole and a pure strain in closed form, rigid rotation gives none.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "coupling/bodies/stresslet.hpp"

using namespace capsflow;
using namespace capsflow::coupling;

namespace {
// Random points and a force-free load on them.
void random_load(Points& X, Points& F, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  X.resize(n, 3);
  F.resize(n, 3);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) X(i, d) = u(rng), F(i, d) = u(rng);
  F.rowwise() -= F.colwise().mean();
}
// The unit sphere as a quadrature: points, and outward normals times their areas (midpoint in
// cos(theta) and phi).
void sphere(int n, Points& X, Points& nA) {
  X.resize(2 * n * n, 3);
  nA.resize(2 * n * n, 3);
  const double pi = std::acos(-1.0);
  int q = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 2 * n; ++j, ++q) {
      const double c = -1 + (i + 0.5) * 2.0 / n, s = std::sqrt(1 - c * c), p = (j + 0.5) * pi / n;
      X.row(q) << s * std::cos(p), s * std::sin(p), c;
      nA.row(q) = X.row(q) * (2.0 / n) * (pi / n);
    }
}
}  // namespace

TEST_CASE("stresslet: symmetric, independent of the origin for a force-free load, covariant under rotation") {
  Points X, F;
  random_load(X, F, 50, 3);
  const Eigen::Vector3d c(0.1, -0.2, 0.3), d(1.5, -2.0, 0.7);
  const Eigen::Matrix3d S = force_stresslet(X, F, c);
  CHECK((S - S.transpose()).norm() == 0.0);
  const Points Xd = X.rowwise() + d.transpose();
  CHECK((force_stresslet(Xd, F, c + d) - S).norm() < 1e-13);
  CHECK((force_stresslet(X, F, Eigen::Vector3d::Zero()) - S).norm() < 1e-13);  // force-free: any origin
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Points XR = X * R.transpose(), FR = F * R.transpose();
  CHECK((force_stresslet(XR, FR, R * c) - R * S * R.transpose()).norm() < 1e-13);
}

TEST_CASE("stresslet: a force dipole and an isotropic pressure in closed form") {
  Points X(2, 3), F(2, 3);  // +f at x1, -f at x2 on the fluid: S = -sym(f (x1 - x2)^T)
  X << 1, 0, 0, -1, 0, 0;
  F << 0, 0, 1, 0, 0, -1;
  const Eigen::Matrix3d S = force_stresslet(X, F, Eigen::Vector3d::Zero());
  CHECK(S(0, 2) == doctest::Approx(-1.0));
  CHECK(S(2, 0) == doctest::Approx(-1.0));
  CHECK(S.cwiseAbs().sum() == doctest::Approx(2.0));
  Points Xs, nA;  // a membrane pulling inwards with pressure p on the fluid: S = p V I
  sphere(100, Xs, nA);
  const Eigen::Matrix3d Sp = force_stresslet(Xs, -0.5 * nA, Eigen::Vector3d::Zero());
  const double V = 4.0 / 3.0 * std::acos(-1.0);
  CHECK((Sp - 0.5 * V * Eigen::Matrix3d::Identity()).norm() < 1e-3);
}

TEST_CASE("stresslet: the viscosity-contrast part of a pure strain is -2 mu (1 - lambda) E V, of a rotation zero") {
  Points X, nA;
  sphere(100, X, nA);
  Eigen::Matrix3d E;  // symmetric, traceless
  E << 0.2, 0.1, 0.5, 0.1, -0.4, 0.0, 0.5, 0.0, 0.2;
  Eigen::Matrix3d W;  // antisymmetric
  W << 0, 0.3, -0.5, -0.3, 0, 0.1, 0.5, -0.1, 0;
  const double V = 4.0 / 3.0 * std::acos(-1.0), mu = 1.3, lambda = 5.0;
  const Points Ue = X * E.transpose(), Uw = X * W.transpose();
  const double scale = 2 * mu * std::abs(1 - lambda) * V * E.norm();  // (the quadrature's error: 1e-4 of it)
  CHECK((contrast_stresslet(Ue, nA, mu, lambda) + 2 * mu * (1 - lambda) * E * V).norm() < 1e-4 * scale);
  CHECK(contrast_stresslet(Uw, nA, mu, lambda).norm() < 1e-4 * scale);
  CHECK(contrast_stresslet(Ue, nA, mu, 1.0).norm() == 0.0);
}
