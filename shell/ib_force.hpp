#pragma once
// Lagrangian forces that the immersed boundary spreads (eq. 49), two ways:
//  * Nodal: F_I = -f^int_I = -dE/dx_I, the exact nodal force (conserves total force and torque
//    to round-off; what spreading really needs: force x area). Density F_I / A_I for output.
//  * Paper (eq. 66): element forces f_En = -sum_I f^int_I S_n / S_I, element densities
//    f_En / S_n averaged to the nodes with the element angles at each node as weights; the
//    spread force is that density times the lumped area A_I.
// Lumped area A_I = sum of S_e / 6 over the elements of node I (sums to the total area).
#include <string>
#include <vector>

#include "shell/shell_model.hpp"

namespace capsflow::shell {

enum class IBForceMethod { Nodal, Paper };
IBForceMethod parse_ib_force_method(const std::string& s);  // "nodal" | "paper"

struct IBForce {
  Points force;               // F_I, force to spread
  Points density;             // F_I / A_I, force per unit current area
  std::vector<double> area;   // lumped current area A_I
  double energy = 0;          // strain energy at x
};

class IBForceEvaluator {
public:
  explicit IBForceEvaluator(const ShellModel& model);
  void evaluate(const Points& x, IBForceMethod method, IBForce& out) const;
  // Element areas S_e of the curved elements at x (Gauss quadrature).
  void element_areas(const Points& x, std::vector<double>& S) const;

private:
  const ShellModel& model_;
  meshes::TriangleRule rule_;
  std::vector<meshes::P2Values> basis_;
  mutable Points fint_;
  mutable std::vector<double> S_;
};

}  // namespace capsflow::shell
