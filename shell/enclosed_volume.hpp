#pragma once
// Volume enclosed by a closed quadratic surface, V = (1/3) int x . (a_1 x a_2) dxi (divergence
// theorem), with its gradient dV/dx and Hessian — the follower-pressure load p dV/dx and its load
// stiffness, and the constraint of volume control. A degree-4 rule integrates it exactly.
#include <memory>

#include "meshes/p2_basis.hpp"
#include "meshes/surface_mesh.hpp"
#include "meshes/triangle_quadrature.hpp"
#include "shell/element_gather.hpp"
#include "shell/element_pattern.hpp"
#include "shell/shell_body.hpp"

namespace capsflow::shell {

using meshes::Points;

class EnclosedVolume : public VolumeFunctional {
public:
  explicit EnclosedVolume(const meshes::SurfaceMesh& mesh);
  double volume(const Points& x) const override;
  double gradient(const Points& x, Points& g) const override;  // returns V
  // Hessian d^2V/dx^2 on the ElementPattern layout (same as ShellModel::tangent).
  const SparseMatrix& hessian(const Points& x) const override;
  // The surface's area A = int |a_1 x a_2| dxi (the same rule: not exact on a curved element) and,
  // if g, its gradient dA/dx (the global area constraint).
  double area(const Points& x, Points* g = nullptr) const;

private:
  std::vector<meshes::Tri6> elems_;
  meshes::TriangleRule rule_;
  std::vector<meshes::P2Values> basis_;
  ElementGather gather_;
  ElementPattern pattern_;
  mutable std::vector<ElementVector> ge_;
  mutable std::vector<double> ve_, ae_;
  mutable ElementMatrices He_;
  mutable SparseMatrix H_;
};

}  // namespace capsflow::shell
