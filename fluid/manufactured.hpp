#pragma once
// Manufactured solutions for verification: a smooth divergence-free field, periodic in x, y,
// vanishing at the walls, on top of Couette flow; smooth indicator Psi and viscosity (3); the body
// force that makes them exact, from second-order Taylor jets (exact derivatives, no differencing).
#include <array>

#include "fluid/field.hpp"

namespace capsflow::fluid {

struct Manufactured {
  Grid g;
  double shear_rate = 1.0;
  double lambda = 1.0;      // viscosity ratio; mu = mu_e [1 + (lambda - 1) Psi]
  double mu_e = 1.0;
  double rho = 0.0;         // rho > 0 adds rho (du/dt + u.grad u) to the force
  double sigma = 0.0;       // the non-Couette part decays like exp(-sigma t)
  double amp = 1.0;

  std::array<double, 3> velocity(double x, double y, double z, double t = 0) const;
  double pressure(double x, double y, double z, double t = 0) const;
  double psi(double x, double y, double z) const;
  double mu(double x, double y, double z) const { return mu_e * (1 + (lambda - 1) * psi(x, y, z)); }
  // Force component c at (x, y, z, t) of rho (du/dt + u.grad u) - div(mu [grad u + grad u^T]) + grad p.
  double force(int c, double x, double y, double z, double t = 0) const;

  void sample_velocity(MacField& u, double t = 0) const;
  void sample_force(MacField& f, double t = 0) const;
  void sample_mu(Field& mu) const;
  double velocity_error(const MacField& u, double t = 0) const;  // max norm over all unknowns
};

}  // namespace capsflow::fluid
