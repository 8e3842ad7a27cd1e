#include "coupling/bodies/placement.hpp"

#include <cmath>
#include <random>
#include <sstream>

#include "common/error.hpp"

namespace capsflow::coupling {

namespace {

struct Bounds {
  Eigen::Vector3d lo, hi;
};
Bounds bounds(const meshes::SurfaceMesh& m) { return {m.x.colwise().minCoeff().transpose(), m.x.colwise().maxCoeff().transpose()}; }

std::string name(int b) { return "capsule[" + std::to_string(b) + "]"; }

void check_in_box(const Bounds& b, int i, const Box& box, const std::string& src) {
  std::ostringstream m;
  m.precision(4);
  if (b.hi.x() - b.lo.x() >= box.lx || b.hi.y() - b.lo.y() >= box.ly)
    m << name(i) << " is " << b.hi.x() - b.lo.x() << " x " << b.hi.y() - b.lo.y()
      << " across, not less than the periodic box " << box.lx << " x " << box.ly << " (it would touch its own image)";
  else if (b.lo.z() <= -box.lz / 2 || b.hi.z() >= box.lz / 2)
    m << name(i) << " reaches z = " << (b.lo.z() <= -box.lz / 2 ? b.lo.z() : b.hi.z()) << ", outside the walls at z = -+"
      << box.lz / 2 << (b.hi.z() - b.lo.z() >= box.lz ? " (it is taller than the channel)" : " (move its capsule.center)");
  if (!m.str().empty()) throw Error(src + ": " + m.str());
}

// The periodic shifts (x, y) that bring b's bounds near a's (none when unbounded or apart).
std::vector<Eigen::Vector3d> near_shifts(const Bounds& a, const Bounds& b, const Box& box) {
  std::vector<Eigen::Vector3d> out;
  const int k = box.bounded ? 1 : 0;
  for (int i = -k; i <= k; ++i)
    for (int j = -k; j <= k; ++j) {
      const Eigen::Vector3d s(i * box.lx, j * box.ly, 0);
      if (((a.lo - (b.hi + s)).array() <= 0).all() && ((b.lo + s - a.hi).array() <= 0).all()) out.push_back(s);
    }
  return out;
}

bool any_inside(const meshes::SurfaceMesh& of, const Eigen::Vector3d& shift, const meshes::SurfaceMesh& in, const Bounds& bin) {
  for (Eigen::Index n = 0; n < of.x.rows(); ++n) {
    const Eigen::Vector3d p = of.x.row(n).transpose() + shift;
    if (((p - bin.lo).array() >= 0).all() && ((bin.hi - p).array() >= 0).all() && inside_surface(in, p)) return true;
  }
  return false;
}

}  // namespace

bool inside_surface(const meshes::SurfaceMesh& m, const Eigen::Vector3d& p) {
  double w = 0;  // the solid angle of every corner triangle seen from p (Van Oosterom & Strackee)
  const int sub[4][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}, {3, 4, 5}};
  for (const meshes::Tri6& e : m.elems)
    for (const auto& t : sub) {
      const Eigen::Vector3d a = m.x.row(e[t[0]]).transpose() - p, b = m.x.row(e[t[1]]).transpose() - p,
                            c = m.x.row(e[t[2]]).transpose() - p;
      const double la = a.norm(), lb = b.norm(), lc = c.norm();
      w += 2 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
    }
  return std::abs(w) / (4 * M_PI) > 0.5;
}

void check_placement(const std::vector<meshes::SurfaceMesh>& surfaces, const Box& box, const std::string& src) {
  std::vector<Bounds> b;
  for (const auto& m : surfaces) b.push_back(bounds(m));
  if (box.bounded)
    for (std::size_t i = 0; i < b.size(); ++i) check_in_box(b[i], int(i), box, src);
  for (std::size_t i = 0; i < b.size(); ++i)
    for (std::size_t j = i + 1; j < b.size(); ++j)
      for (const Eigen::Vector3d& s : near_shifts(b[i], b[j], box))
        if (any_inside(surfaces[j], s, surfaces[i], b[i]) || any_inside(surfaces[i], -s, surfaces[j], b[j]))
          throw Error(src + ": " + name(int(i)) + " and " + name(int(j)) + " overlap at the start" +
                      (s.norm() > 0 ? " (across the periodic boundary)" : "") + ": move their capsule.center");
}

std::vector<Vec3> random_packing(const Box& box, const PackingRequest& r) {
  const double Vbox = box.lx * box.ly * box.lz;
  const int n = int(std::lround(r.volume_fraction * Vbox / r.body_volume));
  const double R = r.bounding_radius, d_min = 2 * R + r.gap, zmax = box.lz / 2 - R - r.wall_gap;
  if (n < 1) throw Error("volume fraction " + std::to_string(r.volume_fraction) + ": not one body in the box");
  if (zmax < -zmax || d_min > std::min(box.lx, box.ly))
    throw Error("the box " + std::to_string(box.lx) + " x " + std::to_string(box.ly) + " x " + std::to_string(box.lz) +
                " is too small for a body of bounding radius " + std::to_string(R) + " with the gap");
  std::mt19937_64 rng(r.seed);
  std::uniform_real_distribution<double> ux(0, box.lx), uy(0, box.ly), uz(-zmax, zmax);
  std::vector<Vec3> c;
  for (int attempt = 0; attempt < r.max_attempts && int(c.size()) < n; ++attempt) {
    const Vec3 p{ux(rng), uy(rng), uz(rng)};
    bool ok = true;
    for (const Vec3& q : c) {
      double dx = std::abs(p[0] - q[0]), dy = std::abs(p[1] - q[1]);
      dx = std::min(dx, box.lx - dx), dy = std::min(dy, box.ly - dy);
      if (dx * dx + dy * dy + (p[2] - q[2]) * (p[2] - q[2]) < d_min * d_min) { ok = false; break; }
    }
    if (ok) c.push_back(p);
  }
  if (int(c.size()) < n) {
    std::ostringstream m;
    m << "volume fraction " << r.volume_fraction << " (" << n << " bodies): random addition placed only " << c.size()
      << " (fraction " << c.size() * r.body_volume / Vbox << ") in " << r.max_attempts
      << " attempts; lower the fraction or the gap, or enlarge the box";
    throw Error(m.str());
  }
  return c;
}

}  // namespace capsflow::coupling
