#include "shell/element_pattern.hpp"

#include <algorithm>

namespace capsflow::shell {

ElementPattern::ElementPattern(const meshes::SurfaceMesh& mesh) {
  const int ne = mesh.num_elements();
  const int n = 3 * mesh.num_nodes();
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<std::size_t>(ne) * 324);
  for (const auto& el : mesh.elems)
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b)
        for (int c = 0; c < 3; ++c)
          for (int d = 0; d < 3; ++d) trip.emplace_back(3 * el[a] + c, 3 * el[b] + d, 0.0);
  zero_.resize(n, n);
  zero_.setFromTriplets(trip.begin(), trip.end());
  zero_.makeCompressed();
  scatter_.resize(static_cast<std::size_t>(ne) * 324);
  for (int e = 0; e < ne; ++e)
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b)
        for (int c = 0; c < 3; ++c)
          for (int d = 0; d < 3; ++d) {
            const int row = 3 * mesh.elems[e][a] + c, col = 3 * mesh.elems[e][b] + d;
            const int* begin = zero_.innerIndexPtr() + zero_.outerIndexPtr()[col];
            const int* end = zero_.innerIndexPtr() + zero_.outerIndexPtr()[col + 1];
            scatter_[static_cast<std::size_t>(e) * 324 + (3 * a + c) * 18 + (3 * b + d)] =
                static_cast<int>(std::lower_bound(begin, end, row) - zero_.innerIndexPtr());
          }
  zero_.coeffs().setZero();
}

void ElementPattern::assemble(const ElementMatrices& Ke, SparseMatrix& K) const {
  if (K.nonZeros() != zero_.nonZeros()) K = zero_;
  double* val = K.valuePtr();
  std::fill(val, val + K.nonZeros(), 0.0);
  for (std::size_t e = 0; e < Ke.size(); ++e) {
    const int* map = scatter_.data() + e * 324;
    for (int r = 0; r < 18; ++r)
      for (int c = 0; c < 18; ++c) val[map[r * 18 + c]] += Ke[e](r, c);
  }
}

}  // namespace capsflow::shell
