#pragma once
// SubdivisionShell: the Kirchhoff-Love shell on the limit surface of a Loop subdivision control
// mesh (C1 across elements; Cirak & Ortiz 2001 for the shell, Cirak, Ortiz & Schroeder 2000 for
// the elements). One element per control triangle, its control points the patch of
// meshes::LoopSurface; the same kinematics, laws, thickness rule, resultants, AD tangent and
// assembly as the 6-node ShellModel (patch_kernel.hpp, patch_assembly.hpp). The unknowns are the
// control points. Open surfaces: a control mesh with a ring of ghost triangles, and the list of
// physical triangles (those integrated); boundary conditions act on control points.
#include <memory>
#include <vector>

#include "meshes/control_mesh.hpp"
#include "meshes/loop_patch.hpp"
#include "shell/patch_assembly.hpp"
#include "shell/patch_kernel.hpp"
#include "shell/shell_body.hpp"
#include "shell/shell_model.hpp"  // ShellOptions (basis is ignored)

namespace capsflow::shell {

class SubdivisionShell : public ShellBody {
public:
  // ev_levels: levels of the composite rule on patches with an extraordinary vertex
  // (meshes::irregular_patch_rule; chosen by measurement, docs/validation/subdivision.md).
  SubdivisionShell(const meshes::ControlMesh& control, const ShellOptions& options,
                   std::vector<int> triangles = {}, int ev_levels = 4);
  SubdivisionShell(const SubdivisionShell&) = delete;  // refs_ point into the object
  SubdivisionShell& operator=(const SubdivisionShell&) = delete;

  int num_nodes() const override { return control_.num_vertices(); }
  int num_elements() const { return surface_.num_patches(); }
  int points_per_element() const { return static_cast<int>(rule_.points.size()); }  // regular patches
  int ev_levels() const { return ev_levels_; }
  // The quadrature rule of element e (the base rule, or the composite one at an extraordinary vertex).
  meshes::TriangleRule element_rule(int e, const meshes::TriangleRule& base) const;
  const ShellOptions& options() const { return opt_; }
  const meshes::ControlMesh& control() const { return control_; }
  const meshes::LoopSurface& surface() const { return surface_; }
  const PatchRef& element_ref(int e) const { return refs_[e]; }
  const std::vector<int>& element_nodes(int e) const { return surface_.patch(e).nodes; }
  const PatchAssembly& assembly() const { return assembly_; }

  double energy(const Points& x) const override;
  double internal_force(const Points& x, Points& f) const override;
  const SparseMatrix& tangent(const Points& x, Points* f = nullptr, double* energy = nullptr) const override;
  std::unique_ptr<VolumeFunctional> make_volume() const override;
  const Points& reference_positions() const override { return control_.x; }

  // Resultants, eta and energy density at the quadrature points of element e.
  std::vector<Resultants<double>> element_resultants(const Points& x, int e) const;
  // Integrals of the basis functions over the reference surface, int N_I dA (a uniform dead load
  // q per unit reference area gives the nodal forces q int N_I dA).
  Eigen::VectorXd basis_integrals() const;
  PatchNodes nodes(const Points& x, int e) const;

private:
  meshes::ControlMesh control_;
  ShellOptions opt_;
  meshes::TriangleRule rule_;
  int ev_levels_;
  meshes::LoopSurface surface_;
  std::vector<PatchTable> regular_;                    // basis of every regular patch at the rule's points
  std::vector<std::unique_ptr<std::vector<PatchTable>>> irregular_;  // the others' (stable addresses)
  std::vector<PatchRef> refs_;
  PatchAssembly assembly_;

  mutable std::vector<PatchNodes> fe_;
  mutable std::vector<double> ee_;
  mutable std::vector<Eigen::MatrixXd> Ke_;
  mutable SparseMatrix K_;
};

// Volume enclosed by the limit surface, V = (1/3) int x . (a_1 x a_2) dxi, with its gradient and
// Hessian on the shell's tangent pattern. The integrand is piecewise polynomial of degree 10 on a
// regular patch; the rule degree (default 6) was chosen by measurement (docs/validation/subdivision.md).
class SubdivisionVolume : public VolumeFunctional {
public:
  explicit SubdivisionVolume(const SubdivisionShell& shell, int degree = 6);
  double volume(const Points& x) const override;
  double gradient(const Points& x, Points& g) const override;
  const SparseMatrix& hessian(const Points& x) const override;
  // The limit surface's area A = int |a_1 x a_2| dxi (the same rule) and, if g, its gradient dA/dx
  // (the global area constraint).
  double area(const Points& x, Points* g = nullptr) const;

private:
  const SubdivisionShell& shell_;
  meshes::TriangleRule rule_, irregular_rule_;    // base rule; composite at extraordinary vertices
  std::vector<const meshes::TriangleRule*> rules_;  // per element
  std::vector<std::vector<PatchTable>> basis_;      // per element, per point
  const PatchAssembly& assembly_;               // the shell's (same pattern as its tangent)
  mutable std::vector<PatchNodes> ge_;
  mutable std::vector<double> ve_, ae_;
  mutable std::vector<Eigen::MatrixXd> He_;
  mutable SparseMatrix H_;
};

}  // namespace capsflow::shell
