#pragma once
// Global area and volume constraints of a closed membrane, as red-cell models use them (e.g.
// Fedosov, Caswell & Karniadakis 2010): the energy
//   E = k_A (A - A0)^2 / (2 A0) + k_V (V - V0)^2 / (2 V0)
// on the surface's total area A and enclosed volume V (A0, V0 the reference surface's), added to the
// shell's energy in a run (shell.area_constraint = k_A / (E h), shell.volume_constraint = k_V a / (E h)).
// Its gradient is k_A (A - A0) / A0 dA/dx + k_V (V - V0) / V0 dV/dx, by the element family's own
// area and volume functionals (shell::EnclosedVolume, shell::SubdivisionVolume). The stiffness a
// structure hands out for preconditioning leaves these terms out (their Hessian has a dense
// rank-one part).
#include "meshes/surface_mesh.hpp"

namespace capsflow::coupling {

struct GlobalConstraints {
  double k_area = 0, k_volume = 0;  // 0: off
  double A0 = 0, V0 = 0;
  bool on() const { return k_area > 0 || k_volume > 0; }
};

// Adds dE/dx at x to g (the measure: area(x, &grad) and gradient(x, grad) -> V) and returns E.
template <class Measure>
double add_global_constraints(const Measure& m, const GlobalConstraints& c, const meshes::Points& x, meshes::Points& g,
                              meshes::Points& tmp) {
  double E = 0;
  if (c.k_area > 0) {
    const double d = (m.area(x, &tmp) - c.A0) / c.A0;
    g += (c.k_area * d) * tmp;
    E += 0.5 * c.k_area * c.A0 * d * d;
  }
  if (c.k_volume > 0) {
    const double d = (m.gradient(x, tmp) - c.V0) / c.V0;
    g += (c.k_volume * d) * tmp;
    E += 0.5 * c.k_volume * c.V0 * d * d;
  }
  return E;
}

}  // namespace capsflow::coupling
