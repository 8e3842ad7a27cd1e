#include "coupling/bodies/contact.hpp"

#include "common/profile.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace capsflow::coupling {

Contact::Contact(const ContactSettings& s, std::vector<Eigen::Index> offsets) : s_(s), offsets_(std::move(offsets)) {}

int Contact::body_of(Eigen::Index m) const {
  return static_cast<int>(std::upper_bound(offsets_.begin(), offsets_.end(), m) - offsets_.begin()) - 1;
}

namespace {
double wrap(double d, double l) { return d - l * std::round(d / l); }  // minimum image
// The distinct periodic neighbours a - 1, a, a + 1 of a cell among n.
std::vector<int> neighbours(int a, int n) {
  if (n == 1) return {a};
  if (n == 2) return {a, (a + 1) % 2};
  return {(a + n - 1) % n, a, (a + 1) % n};
}
}  // namespace

// The markers that may be within `radius` of another body: those inside another body's bounding box
// and bounding sphere grown by radius (minimum image in x and y). Bodies apart cost one pass over their markers.
std::vector<Eigen::Index> Contact::candidates(const Points& X, double radius) const {
  const int n = static_cast<int>(offsets_.size()) - 1;
  std::vector<Eigen::Vector3d> lo(static_cast<std::size_t>(n)), hi(static_cast<std::size_t>(n));
  std::vector<double> R(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b) {
    const auto B = X.middleRows(offsets_[std::size_t(b)], offsets_[std::size_t(b) + 1] - offsets_[std::size_t(b)]);
    lo[std::size_t(b)] = B.colwise().minCoeff().transpose();
    hi[std::size_t(b)] = B.colwise().maxCoeff().transpose();
    const Eigen::RowVector3d m = 0.5 * (lo[std::size_t(b)] + hi[std::size_t(b)]).transpose();
    R[std::size_t(b)] = (B.rowwise() - m).rowwise().norm().maxCoeff();  // the bounding sphere about the box's centre
  }
  const double L[3] = {s_.lx, s_.ly, 0};
  // x within `grow` of body c's box (grown by `box_grow` per axis) and of its sphere (grown by `sphere_grow`)
  const auto near = [&](const Eigen::Vector3d& x, int c, const Eigen::Vector3d& box_grow, double sphere_grow) {
    double r2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double m = 0.5 * (lo[std::size_t(c)][k] + hi[std::size_t(c)][k]), h = 0.5 * (hi[std::size_t(c)][k] - lo[std::size_t(c)][k]);
      const double d = L[k] > 0 ? wrap(x[k] - m, L[k]) : x[k] - m;
      if (std::abs(d) > h + box_grow[k]) return false;
      r2 += d * d;
    }
    return r2 <= (R[std::size_t(c)] + sphere_grow) * (R[std::size_t(c)] + sphere_grow);
  };
  const Eigen::Vector3d grow = Eigen::Vector3d::Constant(radius);
  std::vector<Eigen::Index> out;
  for (int b = 0; b < n; ++b) {
    std::vector<int> close;  // bodies whose grown boxes meet b's
    const Eigen::Vector3d mb = 0.5 * (lo[std::size_t(b)] + hi[std::size_t(b)]), hb = 0.5 * (hi[std::size_t(b)] - lo[std::size_t(b)]);
    for (int c = 0; c < n; ++c)
      if (c != b && near(mb, c, hb + grow, R[std::size_t(b)] + radius)) close.push_back(c);
    if (close.empty()) continue;
    for (Eigen::Index i = offsets_[std::size_t(b)]; i < offsets_[std::size_t(b) + 1]; ++i) {
      const Eigen::Vector3d x = X.row(i).transpose();
      for (const int c : close)
        if (near(x, c, grow, radius)) {
          out.push_back(i);
          break;
        }
    }
  }
  return out;
}

template <class F>
void Contact::pairs(const Points& X, double radius, F&& f) const {
  // the candidates in cells of side >= radius, periodic in x and y; a marker's neighbours are in its 27 cells
  const std::vector<Eigen::Index> cand = candidates(X, radius);
  if (cand.empty()) return;
  const int cx = std::max(1, int(std::floor(s_.lx / radius))), cy = std::max(1, int(std::floor(s_.ly / radius)));
  const double hx = s_.lx / cx, hy = s_.ly / cy;
  auto cell = [&](Eigen::Index i, int& a, int& b, long& c) {
    a = ((int(std::floor(X(i, 0) / hx)) % cx) + cx) % cx;
    b = ((int(std::floor(X(i, 1) / hy)) % cy) + cy) % cy;
    c = long(std::floor(X(i, 2) / radius));
  };
  const auto key = [&](int a, int b, long c) { return (static_cast<long long>(c) * cy + b) * cx + a; };
  std::vector<std::pair<long long, Eigen::Index>> cells;  // (cell, marker), sorted: a cell's markers in a run
  cells.reserve(cand.size());
  for (const Eigen::Index i : cand) {
    int a, b;
    long c;
    cell(i, a, b, c);
    cells.emplace_back(key(a, b, c), i);
  }
  std::sort(cells.begin(), cells.end());
  const double r2 = radius * radius;
  for (const Eigen::Index i : cand) {
    int a, b;
    long c;
    cell(i, a, b, c);
    const int bi = body_of(i);
    for (const int na : neighbours(a, cx))
      for (const int nb : neighbours(b, cy))
        for (int dc = -1; dc <= 1; ++dc) {
          const long long k = key(na, nb, c + dc);
          auto it = std::lower_bound(cells.begin(), cells.end(), std::pair<long long, Eigen::Index>(k, -1));
          for (; it != cells.end() && it->first == k; ++it) {
            const Eigen::Index j = it->second;
            if (j <= i || body_of(j) == bi) continue;
            const Eigen::Vector3d r(wrap(X(i, 0) - X(j, 0), s_.lx), wrap(X(i, 1) - X(j, 1), s_.ly), X(i, 2) - X(j, 2));
            if (r.squaredNorm() < r2) f(i, j, r);
          }
        }
  }
}

bool Contact::add_forces(const Points& X, Points& F) const {
  const profile::Scope prof(profile::kContact);
  if (!(s_.range > 0)) return false;
  const double delta = s_.range, F0 = s_.strength;
  const auto law = [&](double d) { const double q = delta / d - 1; return F0 * q * q; };
  bool acted = false;
  if (offsets_.size() > 2)  // (one body: the walls only)
    pairs(X, delta, [&](Eigen::Index i, Eigen::Index j, const Eigen::Vector3d& r) {
    const double d = r.norm();
    const Eigen::RowVector3d f = (law(d) / d) * r.transpose();
    F.row(i) += f;
    F.row(j) -= f;
    acted = true;
  });
  if (!s_.walls) return acted;
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const double d = s_.z_limit - std::abs(X(i, 2));  // distance to the band's edge
    if (d < delta && d > 0) {
      F(i, 2) -= std::copysign(law(d), X(i, 2));  // away from the nearer wall
      acted = true;
    }
  }
  return acted;
}

Contact::Gaps Contact::gaps(const Points& X, double cap) const {
  const profile::Scope prof(profile::kContact);
  const int n = static_cast<int>(offsets_.size()) - 1;
  Gaps g{std::vector<double>(std::size_t(n), cap), std::vector<double>(std::size_t(n), 1e300)};
  if (n > 1)
    pairs(X, cap, [&](Eigen::Index i, Eigen::Index j, const Eigen::Vector3d& r) {
    const double d = r.norm();
    double& a = g.bodies[std::size_t(body_of(i))];
    double& b = g.bodies[std::size_t(body_of(j))];
    a = std::min(a, d);
    b = std::min(b, d);
  });
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    double& w = g.walls[std::size_t(body_of(i))];
    w = std::min(w, s_.z_limit - std::abs(X(i, 2)));
  }
  return g;
}

}  // namespace capsflow::coupling
