#include "shell/patch_assembly.hpp"

#include <algorithm>
#include <numeric>

#include "shell/parallel.hpp"

namespace capsflow::shell {

PatchAssembly::PatchAssembly(const std::vector<std::vector<int>>& element_nodes, int num_nodes)
    : nodes_(element_nodes) {
  off_.assign(num_nodes + 1, 0);
  for (const auto& el : nodes_)
    for (int a : el) ++off_[a + 1];
  std::partial_sum(off_.begin(), off_.end(), off_.begin());
  entries_.resize(off_[num_nodes]);
  entry_elem_.resize(off_[num_nodes]);
  std::vector<int> fill(off_.begin(), off_.end() - 1);
  for (int e = 0; e < static_cast<int>(nodes_.size()); ++e)
    for (int a = 0; a < static_cast<int>(nodes_[e].size()); ++a) {
      entry_elem_[fill[nodes_[e][a]]] = e;
      entries_[fill[nodes_[e][a]]++] = a;
    }
  const int n = 3 * num_nodes;
  std::vector<Eigen::Triplet<double>> trip;
  for (const auto& el : nodes_)
    for (int a : el)
      for (int b : el)
        for (int c = 0; c < 3; ++c)
          for (int d = 0; d < 3; ++d) trip.emplace_back(3 * a + c, 3 * b + d, 0.0);
  zero_.resize(n, n);
  zero_.setFromTriplets(trip.begin(), trip.end());
  zero_.makeCompressed();
  block_.assign(nodes_.size() + 1, 0);
  for (std::size_t e = 0; e < nodes_.size(); ++e) block_[e + 1] = block_[e] + 9 * nodes_[e].size() * nodes_[e].size();
  scatter_.resize(block_.back());
  for (std::size_t e = 0; e < nodes_.size(); ++e) {
    const auto& el = nodes_[e];
    const std::size_t m = 3 * el.size();
    for (std::size_t a = 0; a < el.size(); ++a)
      for (std::size_t b = 0; b < el.size(); ++b)
        for (int c = 0; c < 3; ++c)
          for (int d = 0; d < 3; ++d) {
            const int row = 3 * el[a] + c, col = 3 * el[b] + d;
            const int* begin = zero_.innerIndexPtr() + zero_.outerIndexPtr()[col];
            const int* end = zero_.innerIndexPtr() + zero_.outerIndexPtr()[col + 1];
            scatter_[block_[e] + (3 * a + c) * m + (3 * b + d)] =
                static_cast<int>(std::lower_bound(begin, end, row) - zero_.innerIndexPtr());
          }
  }
}

void PatchAssembly::gather(const std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3>>& fe, meshes::Points& f) const {
  const int nn = num_nodes();
  f.resize(nn, 3);
#pragma omp parallel for schedule(static) if (nn >= kParallelMinItems)
  for (int i = 0; i < nn; ++i) {
    Eigen::RowVector3d s = Eigen::RowVector3d::Zero();
    for (int k = off_[i]; k < off_[i + 1]; ++k) s += fe[entry_elem_[k]].row(entries_[k]);
    f.row(i) = s;
  }
}

void PatchAssembly::assemble(const std::vector<Eigen::MatrixXd>& Ke, Eigen::SparseMatrix<double>& K) const {
  if (K.nonZeros() != zero_.nonZeros() || K.rows() != zero_.rows()) K = zero_;
  double* val = K.valuePtr();
  std::fill(val, val + K.nonZeros(), 0.0);
  for (std::size_t e = 0; e < Ke.size(); ++e) {
    const int* map = scatter_.data() + block_[e];
    const Eigen::Index m = Ke[e].rows();
    for (Eigen::Index r = 0; r < m; ++r)
      for (Eigen::Index c = 0; c < m; ++c) val[map[r * m + c]] += Ke[e](r, c);
  }
}

}  // namespace capsflow::shell
