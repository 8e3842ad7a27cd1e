#pragma once
// Assembly for elements with any number of nodes (the Loop patches: 12 control points when
// regular, N + 6 around a vertex of valence N): deterministic gather of element vectors and the
// sparsity pattern / scatter of element matrices, summed in element order whatever the thread
// count (as ElementGather / ElementPattern for the 6-node element).
#include <vector>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include "meshes/surface_mesh.hpp"

namespace capsflow::shell {

class PatchAssembly {
public:
  PatchAssembly(const std::vector<std::vector<int>>& element_nodes, int num_nodes);
  int num_nodes() const { return static_cast<int>(off_.size()) - 1; }
  // f <- sum over elements of fe[e] (rows: the element's nodes).
  void gather(const std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3>>& fe, meshes::Points& f) const;
  // A matrix with the pattern and zero values.
  const Eigen::SparseMatrix<double>& zero() const { return zero_; }
  // K <- sum_e Ke[e] (3n_e x 3n_e, dof 3 I + c).
  void assemble(const std::vector<Eigen::MatrixXd>& Ke, Eigen::SparseMatrix<double>& K) const;

private:
  std::vector<std::vector<int>> nodes_;
  std::vector<int> off_, entries_, entry_elem_;  // node -> (element, local) CSR
  Eigen::SparseMatrix<double> zero_;
  std::vector<std::size_t> block_;  // start of element e's entries in scatter_
  std::vector<int> scatter_;        // (element, entry) -> position in the value array
};

}  // namespace capsflow::shell
