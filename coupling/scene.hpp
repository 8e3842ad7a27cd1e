#pragma once
// Scene files (TOML) of coupled capsule runs. Every key has a default (the paper's §4.2 set-up:
// neo-Hookean sphere, h = 0.02a, box 10a with walls at z = +-5a, lambda = 1); unknown keys and
// impossible values are errors naming the file, line and key. Units: a = 1 (equal-volume radius),
// shear rate 1, external viscosity 1; G = mu gammadot a / (E h) (72) sets E = 1 / (G h).
#include <string>
#include <vector>

namespace capsflow::coupling {

struct Scene {
  std::string source = "(defaults)";
  // [capsule]
  std::string shape = "sphere";     // sphere | spheroid | biconcave
  double ratio = 1.0;               // spheroid b/a
  std::string base = "icosa";       // octa | icosa
  int refine = 2;                   // subdivisions of the base solid
  std::string mesh_file;            // a .msh file instead of a generated shape
  double theta0 = 0.0;              // initial rotation about y [rad]
  // [shell]
  std::string law = "neo-hookean";  // neo-hookean | skalak | mooney-rivlin
  double G = 0.1;                   // capillary number (72)
  double thickness = 0.02;          // h / a
  double c11 = 1.0;                 // Skalak area-dilation ratio
  double c2_ratio = 0.0;            // Mooney-Rivlin c2 / c1
  int layers = 3;                   // Simpson points through the thickness (1 = membrane)
  std::string force = "nodal";      // nodal | paper (eq. 66)
  std::string element = "p2";       // p2 (6-node triangles) | subdivision (Loop patches, docs/shell.md)
  std::string markers = "limit";    // subdivision: IB markers at the limit points | control points (docs/shell.md)
  double bending_modulus = 0;       // K_b / (E h a^2) > 0 sets thickness = 3 sqrt(K_b) (0: use thickness)
  // [flow]
  double lambda = 1.0;              // viscosity ratio (3)
  double Re = 0.0;                  // Reynolds number (73); 0 = Stokes (the exact fast path)
  std::string scheme = "fast";      // fast (exact Stokes / unsteady fast path) | paper (52)-(56), needs Re > 0
  int n = 32;                       // cells per direction (cubic box)
  double box = 10.0;                // box side / a
  // [time]
  std::string integrator = "jfnk";  // euler | rk2 | jfnk | preconditioned (jfnk: measured fastest, docs/capsules.md)
  double dt = 0.02;
  double t_end = 10.0;
  double output_every = 0.25;       // diagnostics interval (time units)
  double vtk_every = 1.0;           // snapshot interval (0 = none)
  int checkpoint_every = 25;        // steps
  double newton_tol = 1e-7;
  double krylov_rtol = 1e-2;
  int refresh_every = 20;
  double dt_min_factor = 1.0 / 64;  // retries halve dt down to dt * this
  bool volume_correction = false;   // restore the enclosed volume after each step (docs/capsules.md)
  bool adaptive = false;            // adapt dt to the local error estimate (rk2, jfnk, preconditioned)
  double tolerance = 1e-4;          // local error per step [a] for adaptive steps
  double dt_max = 0.2;              // largest adaptive step
};

Scene load_scene(const std::string& path);
Scene parse_scene(const std::string& text, const std::string& source);
std::string scene_to_toml(const Scene& s);
// Applies "section.key=value" (TOML value syntax, e.g. time.t_end=0.5, shell.law="skalak").
void apply_override(Scene& s, const std::string& assignment);
// Applies several and validates once at the end (so their order does not matter).
void apply_overrides(Scene& s, const std::vector<std::string>& assignments);
void validate(const Scene& s);  // throws capsflow::Error naming the key

}  // namespace capsflow::coupling
