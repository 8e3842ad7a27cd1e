#include "shell/element_gather.hpp"
#include "shell/parallel.hpp"

#include <numeric>

namespace capsflow::shell {

ElementGather::ElementGather(const meshes::SurfaceMesh& mesh) {
  const int nn = mesh.num_nodes();
  off_.assign(nn + 1, 0);
  for (const auto& el : mesh.elems)
    for (int a : el) ++off_[a + 1];
  std::partial_sum(off_.begin(), off_.end(), off_.begin());
  entries_.resize(off_[nn]);
  std::vector<int> fill(off_.begin(), off_.end() - 1);
  for (int e = 0; e < mesh.num_elements(); ++e)
    for (int a = 0; a < 6; ++a) entries_[fill[mesh.elems[e][a]]++] = 6 * e + a;
}

void ElementGather::gather(const std::vector<ElementVector>& fe, meshes::Points& f) const {
  const int nn = static_cast<int>(off_.size()) - 1;
  f.resize(nn, 3);
#pragma omp parallel for schedule(static) if (nn >= kParallelMinItems)
  for (int i = 0; i < nn; ++i) {
    Eigen::RowVector3d s = Eigen::RowVector3d::Zero();
    for (int k = off_[i]; k < off_[i + 1]; ++k) s += fe[entries_[k] / 6].row(entries_[k] % 6);
    f.row(i) = s;
  }
}

}  // namespace capsflow::shell
