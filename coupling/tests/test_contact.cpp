// Contact between bodies: the pair law, its range, periodic images, no forces within a body, the
// walls' band, the gaps, and that the forces conserve momentum (pairs equal and opposite).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "coupling/bodies/contact.hpp"

using namespace capsflow;
using namespace capsflow::coupling;

namespace {
ContactSettings settings() {
  ContactSettings s;
  s.range = 0.3;
  s.strength = 2.0;
  s.lx = s.ly = 10;
  s.z_limit = 4.0;
  return s;
}
}  // namespace

TEST_CASE("contact: the pair law between bodies only, equal and opposite, within its range") {
  Points X(4, 3);  // body 0: markers 0, 1; body 1: markers 2, 3
  X << 5, 5, 0,   5.05, 5, 0,   5.2, 5, 0,   9, 9, 3;
  const Contact c(settings(), {0, 2, 4});
  Points F = Points::Zero(4, 3);
  CHECK(c.add_forces(X, F));
  // pairs of different bodies closer than 0.3: (0, 2) at 0.2, (1, 2) at 0.15; (0, 1) is one body
  const auto law = [](double d) { return 2.0 * std::pow(0.3 / d - 1, 2); };
  CHECK(F(0, 0) == doctest::Approx(-law(0.2)));
  CHECK(F(1, 0) == doctest::Approx(-law(0.15)));
  CHECK(F(2, 0) == doctest::Approx(law(0.2) + law(0.15)));
  CHECK(F.row(3).norm() == 0.0);
  CHECK(F.colwise().sum().norm() < 1e-12);  // momentum: the pair forces cancel
  const Contact::Gaps g = c.gaps(X, 0.5);
  CHECK(g.bodies[0] == doctest::Approx(0.15));
  CHECK(g.bodies[1] == doctest::Approx(0.15));
  CHECK(g.walls[1] == doctest::Approx(1.0));  // marker 3 at z = 3, the band ends at 4
}

TEST_CASE("contact: periodic images in x and y, the walls' band, nothing beyond the range") {
  Points X(2, 3);
  X << 0.05, 5, 0,   9.9, 5, 0;  // 0.15 apart across the seam x = 0 = 10
  const Contact c(settings(), {0, 1, 2});
  Points F = Points::Zero(2, 3);
  c.add_forces(X, F);
  CHECK(F(0, 0) > 0);  // pushed apart across the seam: marker 0 to +x, marker 1 to -x
  CHECK(F(1, 0) < 0);
  CHECK(c.gaps(X, 0.5).bodies[0] == doctest::Approx(0.15));
  Points W(1, 3);
  W << 5, 5, 3.8;  // 0.2 from the band's edge at z = 4: pushed down
  const Contact one(settings(), {0, 1});
  Points FW = Points::Zero(1, 3);
  CHECK(one.add_forces(W, FW));
  CHECK(FW(0, 2) == doctest::Approx(-2.0 * std::pow(0.3 / 0.2 - 1, 2)));
  W(0, 2) = -3.5;  // 0.5 from the lower edge: beyond the range
  FW.setZero();
  CHECK_FALSE(one.add_forces(W, FW));
  CHECK(FW.norm() == 0.0);
}

TEST_CASE("contact: the cell list of candidates finds every pair a brute-force sum finds, across the seams") {
  // four clusters of 60 markers, two of them straddling the seam x = 0 = 10, one far from the rest
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  const double cx[4] = {0.2, 9.6, 5.0, 5.0}, cz[4] = {0.0, 0.3, 0.0, -3.5};
  Points X(240, 3);
  for (int b = 0; b < 4; ++b)
    for (int m = 0; m < 60; ++m) X.row(60 * b + m) << cx[b] + u(rng), 5 + u(rng), cz[b] + u(rng);
  ContactSettings st = settings();
  st.walls = false;
  const Contact c(st, {0, 60, 120, 180, 240});
  Points F = Points::Zero(240, 3), G = Points::Zero(240, 3);
  c.add_forces(X, F);
  int pairs = 0;
  for (int i = 0; i < 240; ++i)
    for (int j = i + 1; j < 240; ++j) {
      if (i / 60 == j / 60) continue;
      Eigen::Vector3d r = (X.row(i) - X.row(j)).transpose();
      r.x() -= 10 * std::round(r.x() / 10);
      const double d = r.norm();
      if (d >= 0.3) continue;
      ++pairs;
      const Eigen::RowVector3d f = (2.0 * std::pow(0.3 / d - 1, 2) / d) * r.transpose();
      G.row(i) += f;
      G.row(j) -= f;
    }
  MESSAGE(pairs << " pairs in range");
  CHECK(pairs > 10);
  CHECK((F - G).cwiseAbs().maxCoeff() < 1e-12 * (1 + G.cwiseAbs().maxCoeff()));
  CHECK(F.middleRows(180, 60).cwiseAbs().maxCoeff() == 0.0);  // the far cluster
}
