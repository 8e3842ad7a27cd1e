#pragma once
// Deterministic gather of per-element nodal vectors (6 x 3) into a global nodal array: each node
// sums its element contributions in increasing element order, whatever the thread count.
#include <vector>

#include <Eigen/Core>

#include "meshes/surface_mesh.hpp"

namespace capsflow::shell {

using ElementVector = Eigen::Matrix<double, 6, 3>;

class ElementGather {
public:
  explicit ElementGather(const meshes::SurfaceMesh& mesh);
  void gather(const std::vector<ElementVector>& fe, meshes::Points& f) const;

private:
  std::vector<int> off_, entries_;  // node -> (element * 6 + local) CSR
};

}  // namespace capsflow::shell
