#pragma once
// Contact between bodies, and between a body and the walls: a short-range repulsion between markers
// of different bodies (and between a marker and the wall band the immersed boundary may not enter),
// so that membranes never cross where the grid cannot resolve the lubrication film between them.
//   pair force   F(d) = F0 (delta / d - 1)^2 along the line of centres, for d < delta, 0 beyond
// (zero with zero slope at d = delta, unbounded as d -> 0: no two markers can meet), delta =
// flow.contact_range x the grid spacing, F0 = flow.contact_strength x mu gammadot a^2 (the viscous
// force on a patch of a^2: what pushes two membranes together in shear). Distances are periodic in x
// and y (minimum image). The walls: the same law in the distance to the band |z| <= lz/2 - r hz that
// the transfer kernel must stay in (r its reach). Neighbours by a cell list of the markers inside
// another body's bounding box grown by the range (bodies apart cost one pass over their markers).
#include <vector>

#include "meshes/surface_mesh.hpp"

namespace capsflow::coupling {

using meshes::Points;

struct ContactSettings {
  double range = 0;     // delta (0: no contact)
  double strength = 0;  // F0
  double lx = 1, ly = 1;  // periodic lengths
  double z_limit = 1e300;  // the markers' band |z| <= z_limit (the walls' reach)
  bool walls = true;
};

class Contact {
public:
  // offsets: the first marker of each body and the total (size bodies + 1).
  Contact(const ContactSettings& s, std::vector<Eigen::Index> offsets);
  // Adds the repulsion to F (forces on the markers X, all bodies stacked); true if any acted.
  bool add_forces(const Points& X, Points& F) const;
  // For each body, the smallest distance from one of its markers to a marker of another body,
  // below `cap` (else cap), and to the wall band (z_limit - |z|).
  struct Gaps {
    std::vector<double> bodies, walls;
  };
  Gaps gaps(const Points& X, double cap) const;
  const ContactSettings& settings() const { return s_; }

private:
  int body_of(Eigen::Index marker) const;
  // Calls f(i, j, r) for each pair of markers of different bodies closer than radius (r = x_i - x_j,
  // minimum image).
  template <class F>
  void pairs(const Points& X, double radius, F&& f) const;
  std::vector<Eigen::Index> candidates(const Points& X, double radius) const;
  ContactSettings s_;
  std::vector<Eigen::Index> offsets_;
};

}  // namespace capsflow::coupling
