// Where bodies may start: inside a closed surface, overlaps (also across the periodic boundary, and
// not when unbounded), bodies outside the walls or larger than the box, and the random packing of
// a suspension (reproducible, non-overlapping, the asked fraction, refused when too dense).
#include <doctest/doctest.h>

#include <cmath>

#include "common/error.hpp"
#include "coupling/bodies/placement.hpp"
#include "meshes/shapes.hpp"

using namespace capsflow;
using namespace capsflow::coupling;

namespace {
meshes::SurfaceMesh sphere_at(double x, double y, double z, double r = 1) {
  meshes::SurfaceMesh m = meshes::make_sphere(meshes::SphereBase::Icosahedron, 1, r);
  m.x.rowwise() += Eigen::RowVector3d(x, y, z);
  return m;
}
}  // namespace

TEST_CASE("placement: inside a closed surface by its winding number") {
  const meshes::SurfaceMesh m = sphere_at(5, 5, 0);
  CHECK(inside_surface(m, Eigen::Vector3d(5, 5, 0)));
  CHECK(inside_surface(m, Eigen::Vector3d(5.9, 5, 0)));
  CHECK_FALSE(inside_surface(m, Eigen::Vector3d(6.1, 5, 0)));
  CHECK_FALSE(inside_surface(m, Eigen::Vector3d(8, 2, 3)));
}

TEST_CASE("placement: overlapping bodies, bodies outside the walls or larger than the box are refused by name") {
  const Box box;  // 10 x 10 x 10, walls at z = -+5
  CHECK_NOTHROW(check_placement({sphere_at(3, 5, 0), sphere_at(5.5, 5, 0)}, box, "s.toml"));
  CHECK_THROWS_WITH_AS(check_placement({sphere_at(3, 5, 0), sphere_at(8, 5, 0), sphere_at(4.5, 5, 0.2)}, box, "s.toml"),
                       "s.toml: capsule[0] and capsule[2] overlap at the start: move their capsule.center", Error);
  CHECK_THROWS_WITH_AS(check_placement({sphere_at(0.4, 5, 0), sphere_at(9.6, 5, 0)}, box, "s.toml"),
                       doctest::Contains("capsule[0] and capsule[1] overlap at the start (across the periodic boundary)"), Error);
  Box unbounded;
  unbounded.bounded = false;
  CHECK_NOTHROW(check_placement({sphere_at(0.4, 5, 0), sphere_at(9.6, 5, 0)}, unbounded, "s.toml"));
  CHECK_THROWS_WITH_AS(check_placement({sphere_at(5, 5, 0), sphere_at(2, 2, 4.5)}, box, "s.toml"),
                       doctest::Contains("capsule[1] reaches z = 5.5"), Error);
  CHECK_THROWS_WITH_AS(check_placement({sphere_at(5, 5, 0, 5.5)}, box, "s.toml"),
                       doctest::Contains("capsule[0] is 11 x 11 across, not less than the periodic box 10 x 10"), Error);
}

TEST_CASE("placement: a random suspension is reproducible, non-overlapping, of the asked fraction") {
  Box box;
  box.lx = box.ly = 12;
  PackingRequest r;
  r.volume_fraction = 0.15;
  r.seed = 7;
  const std::vector<Vec3> a = random_packing(box, r), b = random_packing(box, r);
  CHECK(a.size() == std::size_t(std::lround(0.15 * 1440 / r.body_volume)));
  CHECK(a == b);
  r.seed = 8;
  CHECK(random_packing(box, r) != a);
  double closest = 1e9;
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(std::abs(a[i][2]) <= 5 - 1 - r.wall_gap);
    for (std::size_t j = i + 1; j < a.size(); ++j) {
      double dx = std::abs(a[i][0] - a[j][0]), dy = std::abs(a[i][1] - a[j][1]);
      dx = std::min(dx, 12 - dx), dy = std::min(dy, 12 - dy);
      closest = std::min(closest, std::sqrt(dx * dx + dy * dy + std::pow(a[i][2] - a[j][2], 2)));
    }
  }
  MESSAGE(a.size() << " bodies, closest centres " << closest);
  CHECK(closest >= 2 + r.gap);
  r.volume_fraction = 0.5;  // beyond random addition
  CHECK_THROWS_WITH_AS(random_packing(box, r), doctest::Contains("random addition placed only"), Error);
}
