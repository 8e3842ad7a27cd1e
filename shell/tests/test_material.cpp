// Material laws: zero stress in the reference state, reduced energy = 3D energy at the closure,
// stress = 2 dW/dg by differences, the paper's explicit Mooney-Rivlin form (27)+(31), and the
// membrane tensions of homogeneous stretches against closed forms.
#include <doctest/doctest.h>

#include <cmath>

#include <Eigen/Dense>

#include "shell/material.hpp"

using namespace capsflow::shell;

namespace {

// In-plane stress tau^{ab} from a law, for metrics g (deformed) and gb (reference), 2x2.
template <class Law>
Eigen::Matrix2d tau_of(const Law& law, const Eigen::Matrix2d& g, const Eigen::Matrix2d& gb) {
  const Eigen::Matrix2d gbi = gb.inverse(), gi = g.inverse();
  const double t = (gbi.cwiseProduct(g)).sum();
  const double d = g.determinant() / gb.determinant();
  const auto e = law.reduced(t, d);
  return 2.0 * (e.W_t * gbi + e.W_d * d * gi);
}

template <class Law>
double W_of(const Law& law, const Eigen::Matrix2d& g, const Eigen::Matrix2d& gb) {
  const double t = (gb.inverse().cwiseProduct(g)).sum();
  return law.reduced(t, g.determinant() / gb.determinant()).W;
}

Eigen::Matrix2d spd(double a, double b, double c) {
  Eigen::Matrix2d m;
  m << a, b, b, c;
  return m;
}

}  // namespace

TEST_CASE("all laws are stress free in the reference state") {
  const Eigen::Matrix2d gb = spd(1.3, 0.2, 0.8);
  CHECK(tau_of(MooneyRivlin{20, 10}, gb, gb).norm() < 1e-12);
  CHECK(tau_of(MooneyRivlin::neo_hookean(3.0), gb, gb).norm() < 1e-13);
  CHECK(tau_of(Skalak{2.0, 10.0}, gb, gb).norm() < 1e-12);
  CHECK(std::abs(W_of(MooneyRivlin{20, 10}, gb, gb)) < 1e-13);
  CHECK(std::abs(W_of(Skalak{2.0, 10.0}, gb, gb)) < 1e-13);
}

TEST_CASE("Mooney-Rivlin: reduced energy equals the 3D energy (22) with g33 from (33); stress matches (27)+(31)") {
  const MooneyRivlin mr{20, 10};
  const Eigen::Matrix2d gb = spd(1.1, 0.3, 0.9), g = spd(2.0, 0.7, 1.4);
  // 3D metrics with g_{a3} = 0 and the closure g33 = det(gb)/det(g)
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero(), Gb = Eigen::Matrix3d::Zero();
  G.topLeftCorner<2, 2>() = g;
  Gb.topLeftCorner<2, 2>() = gb;
  G(2, 2) = gb.determinant() / g.determinant();
  Gb(2, 2) = 1.0;
  const Eigen::Matrix3d Gbi = Gb.inverse(), Gi = G.inverse();
  const Eigen::Matrix3d C = Gbi * G;  // mixed components of C
  const double I1 = C.trace(), I2 = 0.5 * (I1 * I1 - (C * C).trace());
  CHECK(W_of(mr, g, gb) == doctest::Approx(mr.c1 * (I1 - 3) + mr.c2 * (I2 - 3)).epsilon(1e-13));
  // eq. (31) and (27)
  const double trGbG = (Gbi.cwiseProduct(G)).sum();
  const double ps = (2 * (mr.c1 + mr.c2 * trGbG) * Gbi(2, 2) - 2 * mr.c2 * (Gbi * G * Gbi)(2, 2)) / Gi(2, 2);
  const Eigen::Matrix3d tau27 = 2 * (mr.c1 + mr.c2 * trGbG) * Gbi - 2 * mr.c2 * Gbi * G * Gbi - ps * Gi;
  CHECK(std::abs(tau27(2, 2)) < 1e-12);  // plane stress (30)
  const Eigen::Matrix2d tau = tau_of(mr, g, gb);
  CHECK((tau - tau27.topLeftCorner<2, 2>()).norm() < 1e-11 * tau.norm());
}

TEST_CASE("stress equals 2 dW/dg_ab by central differences (every law)") {
  const Eigen::Matrix2d gb = spd(1.2, -0.1, 0.7), g = spd(1.9, 0.4, 1.1);
  auto check = [&](const auto& law) {
    const Eigen::Matrix2d tau = tau_of(law, g, gb);
    const double h = 1e-6;
    for (int a = 0; a < 2; ++a)
      for (int b = a; b < 2; ++b) {
        Eigen::Matrix2d dp = g, dm = g;  // symmetric perturbation of g_ab and g_ba
        dp(a, b) += h, dm(a, b) -= h;
        if (a != b) dp(b, a) += h, dm(b, a) -= h;
        const double dW = (W_of(law, dp, gb) - W_of(law, dm, gb)) / (2 * h);
        // dW = (1/2) tau^{ab} dg_ab summed over both off-diagonal entries
        const double expect = a == b ? 0.5 * tau(a, b) : tau(a, b);
        CHECK(dW == doctest::Approx(expect).epsilon(1e-7));
      }
  };
  check(MooneyRivlin{20, 10});
  check(MooneyRivlin::neo_hookean(5));
  check(Skalak{3, 10});
}

TEST_CASE("membrane tensions under homogeneous stretch match the closed forms") {
  // Flat membrane, reference metric identity, stretches l1, l2; Cauchy tension per deformed length
  // T1 = tau^{11} l1^2 h_d with h_d = h / (l1 l2) (incompressible thickness).
  const double h = 0.02;
  auto T = [&](const auto& law, double l1, double l2) {
    const Eigen::Matrix2d t = tau_of(law, spd(l1 * l1, 0, l2 * l2), Eigen::Matrix2d::Identity());
    return Eigen::Vector2d(t(0, 0) * l1 * l1 * h / (l1 * l2), t(1, 1) * l2 * l2 * h / (l1 * l2));
  };
  const double E = 3.0, c1 = 20, c2 = 10, c11 = 10;
  for (double l : {0.8, 1.0, 1.3, 2.0, 3.5}) {
    CAPTURE(l);
    // equibiaxial, Mooney-Rivlin: sigma = 2 (l^2 - l^-4)(c1 + c2 l^2)
    const double sig = 2 * (l * l - std::pow(l, -4)) * (c1 + c2 * l * l);
    CHECK(T(MooneyRivlin{c1, c2}, l, l)(0) == doctest::Approx(sig * h / (l * l)).epsilon(1e-12));
    // uniaxial neo-Hookean: free lateral stretch l^-1/2, T1 = (E h/3)(l^2 - 1/l) l^-1/2
    const double l2 = 1.0 / std::sqrt(l);
    const Eigen::Vector2d tu = T(MooneyRivlin::neo_hookean(E), l, l2);
    CHECK(std::abs(tu(1)) < 1e-12);
    CHECK(tu(0) == doctest::Approx(E * h / 3 * (l * l - 1 / l) / std::sqrt(l)).epsilon(1e-12));
    // Skalak (Barthes-Biesel): T1 = (E h/2)(l1/l2)[l1^2 - 1 + c11 l2^2 (l1^2 l2^2 - 1)]
    for (double m : {0.7, 1.0, 1.6}) {
      const Eigen::Vector2d ts = T(Skalak{E, c11}, l, m);
      CHECK(ts(0) == doctest::Approx(E * h / 2 * (l / m) * (l * l - 1 + c11 * m * m * (l * l * m * m - 1))).epsilon(1e-12));
      CHECK(ts(1) == doctest::Approx(E * h / 2 * (m / l) * (m * m - 1 + c11 * l * l * (l * l * m * m - 1))).epsilon(1e-12));
    }
  }
}
