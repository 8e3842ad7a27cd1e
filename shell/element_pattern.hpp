#pragma once
// Sparsity pattern of element-coupled 3-dof-per-node matrices (tangent, volume Hessian) and the
// deterministic scatter of 18 x 18 element matrices into it. All matrices built on one
// ElementPattern share the same layout, so they can be combined value by value.
#include <vector>

#include <Eigen/Sparse>

#include "meshes/surface_mesh.hpp"

namespace capsflow::shell {

using SparseMatrix = Eigen::SparseMatrix<double>;  // column-major; dof 3*I + c
using ElementMatrix = Eigen::Matrix<double, 18, 18>;
using ElementMatrices = std::vector<ElementMatrix, Eigen::aligned_allocator<ElementMatrix>>;

class ElementPattern {
public:
  explicit ElementPattern(const meshes::SurfaceMesh& mesh);
  // A matrix with the pattern and zero values.
  SparseMatrix zero() const { return zero_; }
  // K <- sum_e Ke (K must have this pattern; summed in element order).
  void assemble(const ElementMatrices& Ke, SparseMatrix& K) const;

private:
  SparseMatrix zero_;
  std::vector<int> scatter_;  // (element, 18x18 entry) -> position in the value array
};

}  // namespace capsflow::shell
