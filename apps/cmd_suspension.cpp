// capsflow suspension — writes the scene of a random suspension: the bodies of a base scene's
// first capsule (shape, size, law) at a volume fraction in its box, placed by random sequential
// addition of their bounding spheres (non-overlapping with a gap, clear of the walls, periodic in x
// and y), reproducible from the seed; non-spherical bodies get a random theta0. The scene has one
// [[capsule]] entry per body and runs with capsflow shear as it is.
//
//   capsflow suspension apps/scenes/sphere_nh_G0.1.toml --phi 0.1 --seed 1 --out out/susp.toml
//   capsflow suspension --phi 0.15 --set flow.lx=15 --set flow.nx=48 --out out/susp15.toml
//   capsflow shear out/susp.toml --out out/susp
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>

#include "apps/command.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "coupling/bodies/body.hpp"
#include "coupling/bodies/placement.hpp"
#include "meshes/geometry.hpp"

namespace capsflow::app {
namespace {

struct Args {
  std::string scene, out;
  std::vector<std::string> overrides;
  double phi = 0.1, gap = 0.2;
  std::uint64_t seed = 1;
};

// Random theta0 in [0, pi), one per body, from the seed.
std::vector<double> angles(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
  std::uniform_real_distribution<double> angle(0, M_PI);
  std::vector<double> t(n);
  for (double& x : t) x = angle(rng);
  return t;
}

// The one-body scene's TOML with its [capsule] table repeated as one [[capsule]] per centre (its
// shell, flow, time and checks once: they apply to every body).
std::string compact_toml(const coupling::Scene& one, const std::vector<coupling::Vec3>& c, const std::vector<double>& theta) {
  std::istringstream in(coupling::scene_to_toml(one));
  std::string line, capsule, rest;
  bool in_capsule = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '[') in_capsule = line == "[capsule]";
    if (line == "[capsule]" || line.rfind("center", 0) == 0 || line.rfind("# center", 0) == 0 || line.rfind("# scene as run", 0) == 0)
      continue;
    if (in_capsule && !theta.empty() && line.rfind("theta0", 0) == 0) continue;
    (in_capsule ? capsule : rest) += line + "\n";
  }
  while (capsule.size() > 1 && capsule[capsule.size() - 2] == '\n') capsule.pop_back();  // (one blank line)
  std::ostringstream out;
  out << std::setprecision(10);
  for (std::size_t i = 0; i < c.size(); ++i) {
    out << "[[capsule]]\n" << capsule << "center = [" << c[i][0] << ", " << c[i][1] << ", " << c[i][2] << "]\n";
    if (!theta.empty()) out << "theta0 = " << theta[i] << "\n";
    out << "\n";
  }
  return out.str() + rest;
}

void run(const Args& a) {
  coupling::Scene s = a.scene.empty() ? coupling::Scene{} : coupling::load_scene(a.scene);
  coupling::apply_overrides(s, a.overrides);
  coupling::Scene one = s;
  one.bodies = {s.body(0)};
  one.body().center = coupling::Vec3{0, 0, 0};
  const meshes::SurfaceMesh m = coupling::body_mesh(one, 0);  // about the origin
  coupling::PackingRequest r;
  r.volume_fraction = a.phi;
  r.gap = a.gap;
  const double hz = s.flow.length(2) / s.flow.cells(2);  // clear of the kernel's reach and the walls' contact band
  r.wall_gap = std::max(a.gap, (2 + s.flow.contact_range) * hz + 0.05);
  r.seed = a.seed;
  r.body_volume = meshes::enclosed_volume(m);
  r.bounding_radius = m.x.rowwise().norm().maxCoeff();
  const coupling::Box box{s.flow.length(0), s.flow.length(1), s.flow.length(2), true};
  const std::vector<coupling::Vec3> c = coupling::random_packing(box, r);
  const bool round = s.body(0).mesh_file.empty() && s.body(0).shape == "sphere";
  const double phi = double(c.size()) * r.body_volume / (box.lx * box.ly * box.lz);
  std::ostringstream head;
  head << std::setprecision(6) << "# A random suspension (capsflow suspension --phi " << a.phi << " --seed " << a.seed
       << " --gap " << a.gap << (a.scene.empty() ? "" : " " + a.scene) << "): " << c.size() << " bodies, volume fraction "
       << phi << " in " << box.lx << " x " << box.ly << " x " << box.lz << "\n";
  write_atomic(a.out, head.str() + compact_toml(one, c, round ? std::vector<double>() : angles(c.size(), a.seed)));
  std::cout << a.out << ": " << c.size() << " bodies, volume fraction " << phi << " (bounding radius "
            << r.bounding_radius << ", gap " << a.gap << ", seed " << a.seed << ")\n";
}

const RegisterCommand reg("suspension", "write the scene of a random suspension at a volume fraction", [](CLI::App& sub) {
  auto a = std::make_shared<Args>();
  sub.add_option("scene", a->scene, "base scene (TOML): its first capsule, flow and time keys (default: the defaults)");
  sub.add_option("--set", a->overrides, "override a key of the base scene: section.key=value (repeatable)");
  sub.add_option("--phi", a->phi, "volume fraction of the bodies in the box")
      ->check(CLI::Range(1e-6, 0.45))
      ->capture_default_str();
  sub.add_option("--seed", a->seed, "seed of the random placement (the same seed: the same scene)")->capture_default_str();
  sub.add_option("--gap", a->gap,
                 "smallest gap between bounding spheres (a); to the walls at least the kernel's reach and the contact "
                 "range (2 + flow.contact_range grid spacings)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub.add_option("--out", a->out, "the scene file to write")->required();
  sub.callback([a] { run(*a); });
});

}  // namespace
}  // namespace capsflow::app
