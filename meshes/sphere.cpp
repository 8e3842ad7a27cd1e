#include "meshes/sphere.hpp"

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "common/error.hpp"

namespace capsflow::meshes {
namespace {

using V3 = Eigen::Vector3d;

void platonic(SphereBase base, std::vector<V3>& v, std::vector<std::array<int, 3>>& f) {
  if (base == SphereBase::Octahedron) {
    v = {V3(1, 0, 0), V3(-1, 0, 0), V3(0, 1, 0), V3(0, -1, 0), V3(0, 0, 1), V3(0, 0, -1)};
    f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  } else {
    const double p = (1.0 + std::sqrt(5.0)) / 2.0;
    v = {V3(-1, p, 0), V3(1, p, 0), V3(-1, -p, 0), V3(1, -p, 0), V3(0, -1, p), V3(0, 1, p),
         V3(0, -1, -p), V3(0, 1, -p), V3(p, 0, -1), V3(p, 0, 1), V3(-p, 0, -1), V3(-p, 0, 1)};
    f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
         {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
         {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  }
  for (auto& x : v) x.normalize();
  for (auto& t : f) {  // orient outward
    const V3 n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    if (n.dot(v[t[0]] + v[t[1]] + v[t[2]]) < 0) std::swap(t[1], t[2]);
  }
}

// Index of the normalised midpoint of (a, b), created once per edge.
int midpoint(std::vector<V3>& v, std::map<std::pair<int, int>, int>& cache, int a, int b) {
  const auto key = std::minmax(a, b);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  v.push_back((v[a] + v[b]).normalized());
  const int id = static_cast<int>(v.size()) - 1;
  cache.emplace(key, id);
  return id;
}

}  // namespace

SphereBase parse_sphere_base(const std::string& name) {
  if (name == "octa" || name == "octahedron") return SphereBase::Octahedron;
  if (name == "icosa" || name == "icosahedron") return SphereBase::Icosahedron;
  throw Error("--base: unknown sphere base '" + name + "' (expected octa or icosa)");
}

SurfaceMesh make_sphere(SphereBase base, int refine, double radius) {
  if (refine < 0 || refine > 8) throw Error("--refine: must be between 0 and 8, got " + std::to_string(refine));
  if (!(radius > 0)) throw Error("sphere radius must be positive");
  std::vector<V3> v;
  std::vector<std::array<int, 3>> f;
  platonic(base, v, f);
  for (int level = 0; level < refine; ++level) {
    std::map<std::pair<int, int>, int> cache;
    std::vector<std::array<int, 3>> g;
    g.reserve(4 * f.size());
    for (const auto& t : f) {
      const int ab = midpoint(v, cache, t[0], t[1]);
      const int bc = midpoint(v, cache, t[1], t[2]);
      const int ca = midpoint(v, cache, t[2], t[0]);
      g.push_back({t[0], ab, ca});
      g.push_back({ab, t[1], bc});
      g.push_back({ca, bc, t[2]});
      g.push_back({ab, bc, ca});
    }
    f.swap(g);
  }
  // Quadratic elements: one mid-edge node per edge, on the sphere.
  std::map<std::pair<int, int>, int> cache;
  SurfaceMesh m;
  m.elems.reserve(f.size());
  for (const auto& t : f) {
    Tri6 e{t[0], t[1], t[2], 0, 0, 0};
    for (int k = 0; k < 3; ++k) e[mid_node_of_edge(k)] = midpoint(v, cache, t[k], t[(k + 1) % 3]);
    m.elems.push_back(e);
  }
  m.x.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) m.x.row(static_cast<Eigen::Index>(i)) = radius * v[i].transpose();
  m.source = std::string(base == SphereBase::Octahedron ? "octahedral" : "icosahedral") + " sphere, refine " +
             std::to_string(refine);
  return m;
}

SurfaceMesh make_sphere_with_elements(int elements, double radius) {
  for (int k = 0; k <= 8; ++k) {
    if (8 * (1 << (2 * k)) == elements) return make_sphere(SphereBase::Octahedron, k, radius);
    if (20 * (1 << (2 * k)) == elements) return make_sphere(SphereBase::Icosahedron, k, radius);
  }
  throw Error("no octahedral (8*4^K) or icosahedral (20*4^K) sphere has " + std::to_string(elements) +
              " elements");
}

}  // namespace capsflow::meshes
