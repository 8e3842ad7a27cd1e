#pragma once
// ShellBody: what solvers and the coupling need of an assembled shell, whatever its element family
// (the 6-node triangles of ShellModel, the Loop subdivision patches of SubdivisionShell): energy,
// internal force f = dE/dx, consistent tangent, and the enclosed volume with its derivatives on the
// tangent's sparsity pattern (for follower pressure and volume control). x holds one row per
// node (6-node element) or control point (subdivision).
#include <memory>

#include <Eigen/Sparse>

#include "meshes/surface_mesh.hpp"

namespace capsflow::shell {

using meshes::Points;
using SparseMatrix = Eigen::SparseMatrix<double>;  // column-major; dof 3*I + c

// V(x) of a closed surface, dV/dx, and d^2V/dx^2 with the sparsity pattern of the shell's tangent.
class VolumeFunctional {
public:
  virtual ~VolumeFunctional() = default;
  virtual double volume(const Points& x) const = 0;
  virtual double gradient(const Points& x, Points& g) const = 0;  // returns V
  virtual const SparseMatrix& hessian(const Points& x) const = 0;
};

class ShellBody {
public:
  virtual ~ShellBody() = default;
  virtual int num_nodes() const = 0;
  int num_dofs() const { return 3 * num_nodes(); }
  virtual double energy(const Points& x) const = 0;
  // f = dE/dx; returns the energy.
  virtual double internal_force(const Points& x, Points& f) const = 0;
  // K = d^2E/dx^2 (fixed pattern); optionally f and E.
  virtual const SparseMatrix& tangent(const Points& x, Points* f = nullptr, double* energy = nullptr) const = 0;
  // The enclosed volume of the body's surface as a function of its nodes.
  virtual std::unique_ptr<VolumeFunctional> make_volume() const = 0;
  // Nodes of the undeformed body.
  virtual const Points& reference_positions() const = 0;
};

}  // namespace capsflow::shell
