#include "fluid/manufactured.hpp"
#include "fluid/threads.hpp"

#include <algorithm>
#include <cmath>

namespace capsflow::fluid {

namespace {

// Second-order Taylor jet in one direction: value, first and second derivative.
struct Jet {
  double v = 0, d = 0, dd = 0;
  Jet() = default;
  Jet(double c) : v(c) {}  // NOLINT: constants promote
  Jet(double v_, double d_, double dd_) : v(v_), d(d_), dd(dd_) {}
};
Jet operator+(Jet a, Jet b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
Jet operator-(Jet a, Jet b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
Jet operator*(Jet a, Jet b) { return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2 * a.d * b.d + a.v * b.dd}; }
Jet sin(Jet a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {s, c * a.d, c * a.dd - s * a.d * a.d};
}
Jet cos(Jet a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {c, -s * a.d, -s * a.dd - c * a.d * a.d};
}

struct Formulas {
  const Manufactured& m;
  // Non-Couette part: u = -phi_z b, v = phi_z a, w = phi (b_x - a_y) (curl of phi (a, b, 0)).
  template <class T>
  std::array<T, 3> vel(T x, T y, T z) const {
    using std::cos;
    using std::sin;
    const double kx = 2 * M_PI / m.g.lx, ky = 2 * M_PI / m.g.ly, s = 2 / m.g.lz;
    const T Z = s * z, q = 1.0 - Z * Z;
    const T phi = q * q, phiz = -4.0 * s * Z * q;
    const T a = cos(kx * x) * sin(ky * y), ay = ky * cos(kx * x) * cos(ky * y);
    const T b = sin(kx * x + 0.3) * cos(ky * y), bx = kx * cos(kx * x + 0.3) * cos(ky * y);
    return {-m.amp * phiz * b, m.amp * phiz * a, m.amp * phi * (bx - ay)};
  }
  template <class T>
  T pre(T x, T y, T z) const {
    using std::cos;
    using std::sin;
    return m.amp * cos(2 * M_PI / m.g.lx * x) * sin(2 * M_PI / m.g.ly * y) * sin(M_PI / m.g.lz * z);
  }
  template <class T>
  T psi(T x, T y, T z) const {
    using std::cos;
    using std::sin;
    return 0.5 + 0.4 * sin(2 * M_PI / m.g.lx * x) * sin(2 * M_PI / m.g.ly * y) * cos(M_PI / m.g.lz * z) +
           0.1 * cos(4 * M_PI / m.g.lx * x);  // in [0, 1]
  }
};

}  // namespace

std::array<double, 3> Manufactured::velocity(double x, double y, double z, double t) const {
  auto u = Formulas{*this}.vel(x, y, z);
  const double e = std::exp(-sigma * t);
  return {shear_rate * z + e * u[0], e * u[1], e * u[2]};
}

double Manufactured::pressure(double x, double y, double z, double t) const {
  return std::exp(-sigma * t) * Formulas{*this}.pre(x, y, z);
}

double Manufactured::psi(double x, double y, double z) const { return Formulas{*this}.psi(x, y, z); }

double Manufactured::force(int c, double x, double y, double z, double t) const {
  const Formulas F{*this};
  const double e = std::exp(-sigma * t);
  const double X[3] = {x, y, z};
  double grad[3][3], lap[3] = {0, 0, 0}, dmu[3], dp[3];
  for (int j = 0; j < 3; ++j) {
    Jet J[3] = {Jet(x), Jet(y), Jet(z)};
    J[j] = Jet(X[j], 1, 0);
    const auto u = F.vel(J[0], J[1], J[2]);
    for (int i = 0; i < 3; ++i) {
      grad[i][j] = e * u[i].d + (i == 0 && j == 2 ? shear_rate : 0.0);  // d u_i / d x_j (with Couette)
      lap[i] += e * u[i].dd;
    }
    dmu[j] = mu_e * (lambda - 1) * F.psi(J[0], J[1], J[2]).d;
    dp[j] = e * F.pre(J[0], J[1], J[2]).d;
  }
  // div(mu [grad u + grad u^T]) = mu lap u + grad mu . (grad u + grad u^T)   (div u = 0)
  double f = -mu(x, y, z) * lap[c] + dp[c];
  for (int j = 0; j < 3; ++j) f -= dmu[j] * (grad[c][j] + grad[j][c]);
  if (rho > 0) {
    const auto u = velocity(x, y, z, t);
    const auto u0 = F.vel(x, y, z);
    double adv = 0;
    for (int j = 0; j < 3; ++j) adv += u[j] * grad[c][j];
    f += rho * (-sigma * e * u0[c] + adv);
  }
  return f;
}

void Manufactured::sample_velocity(MacField& u, double t) const {
  u = MacField(g);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < (c == 2 ? g.nz + 1 : g.nz); ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const auto X = g.pos(Comp(c), i, j, k);
          u[c][g.idx(i, j, k)] = velocity(X[0], X[1], X[2], t)[c];
        }
}

void Manufactured::sample_force(MacField& f, double t) const {
  f = MacField(g);
#pragma omp parallel for num_threads(threads())
  for (int k = 0; k <= g.nz; ++k)
    for (int c = 0; c < 3; ++c) {
      if (c < 2 && k == g.nz) continue;
      if (c == 2 && k == 0) continue;
      if (c == 2 && k == g.nz) continue;
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const auto X = g.pos(Comp(c), i, j, k);
          f[c][g.idx(i, j, k)] = force(c, X[0], X[1], X[2], t);
        }
    }
}

void Manufactured::sample_mu(Field& m) const {
  m.resize(g.cells());
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const auto X = g.pos(Comp::P, i, j, k);
        m[g.idx(i, j, k)] = mu(X[0], X[1], X[2]);
      }
}

double Manufactured::velocity_error(const MacField& u, double t) const {
  MacField ex;
  sample_velocity(ex, t);
  return max_abs_diff(u, ex);
}

}  // namespace capsflow::fluid
