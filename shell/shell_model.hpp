#pragma once
// ShellModel: the assembled Kirchhoff-Love shell on a reference SurfaceMesh — total strain
// energy, global internal force f^int = dE/dx (eq. 64) and its sparse consistent tangent.
// Elements are processed in parallel (OpenMP); results do not depend on the thread count
// (element results are gathered in a fixed order). Not safe to call from two threads at once.
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Sparse>

#include "meshes/surface_mesh.hpp"
#include "shell/element_gather.hpp"
#include "shell/element_kernel.hpp"
#include "shell/element_pattern.hpp"
#include "shell/material.hpp"
#include "shell/shell_body.hpp"

namespace capsflow::shell {

using meshes::Points;

enum class BasisKind { Lagrange, Pozrikidis };

struct ShellOptions {
  double thickness = 0.02;                      // h-bar
  Material material = MooneyRivlin{20.0, 10.0};
  int quadrature_degree = 2;  // triangle rule degree: 2 = 3 points (chosen by measurement, docs/validation/shell.md)
  int thickness_points = 3;                     // 3 or 5 (Simpson), 1 = membrane only (no bending)
  BasisKind basis = BasisKind::Lagrange;
  // Direct bending term (shell/bending_kernel.hpp, eq. B1), C1 elements only (SubdivisionShell):
  // modulus k_b (0: none) and bending Poisson ratio; the stress-free curvature is the reference one,
  // or the isotropic spontaneous curvature c0 (1/length).
  double bending_modulus = 0;
  double bending_poisson = 0.5;
  std::optional<double> spontaneous_curvature;  // c0: b0_ab = -c0 abar_ab (B4); unset: the reference curvature
};

class ShellModel : public ShellBody {
public:
  ShellModel(const meshes::SurfaceMesh& reference, const ShellOptions& options);

  int num_nodes() const override { return reference_.num_nodes(); }
  int num_dofs() const { return 3 * num_nodes(); }
  const meshes::SurfaceMesh& reference() const { return reference_; }
  const ShellOptions& options() const { return opt_; }

  double energy(const Points& x) const override;
  // f = dE/dx (paper's internal force). Returns the energy.
  double internal_force(const Points& x, Points& f) const override;
  // K = d^2E/dx^2 on a fixed sparsity pattern (built once). Optionally also f and E.
  const SparseMatrix& tangent(const Points& x, Points* f = nullptr, double* energy = nullptr) const override;
  std::unique_ptr<VolumeFunctional> make_volume() const override;  // an EnclosedVolume
  const Points& reference_positions() const override { return reference_.x; }

  // Resultants, eta and energy density at every quadrature point of element e.
  std::vector<Resultants<double>> element_resultants(const Points& x, int e) const;
  // Paper's (64) with eta frozen at the given per-quadrature-point values (for verification).
  void internal_force_frozen_eta(const Points& x, const std::vector<double>& eta, Points& f) const;
  double energy_frozen_eta(const Points& x, const std::vector<double>& eta) const;
  std::vector<double> quadrature_eta(const Points& x) const;  // eta at all quadrature points
  int points_per_element() const { return static_cast<int>(rule_.points.size()); }
  // Basis values at quadrature point k of element e (the table the kernels use).
  const meshes::P2Values& basis_at(int e, int k) const { return (*refs_[e].basis)[k]; }
  double quadrature_weight(int k) const { return rule_.points[k].w; }

private:
  ElementNodes<double> nodes(const Points& x, int e) const;
  void gather(const std::vector<ElementNodes<double>>& fe, Points& f) const;

  meshes::SurfaceMesh reference_;
  ShellOptions opt_;
  meshes::TriangleRule rule_;
  std::vector<std::vector<meshes::P2Values>> bases_;  // one table (Lagrange) or one per element
  std::vector<ElementRef> refs_;
  ElementGather gather_;

  mutable std::vector<ElementNodes<double>> fe_;       // scratch
  mutable std::vector<double> ee_;
  mutable std::unique_ptr<ElementPattern> pattern_;   // built on first tangent()
  mutable ElementMatrices Ke_;
  mutable SparseMatrix K_;
};

}  // namespace capsflow::shell
