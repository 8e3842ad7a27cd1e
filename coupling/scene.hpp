#pragma once
// Scenes of coupled runs (TOML files and --set). Every key is defined once, in the schema
// (coupling/run/scene_keys.cpp): its type, default, range, unit and meaning; parsing, validation,
// the TOML echo, --print-default-scene, the run's fingerprint and the key reference (capsflow keys,
// docs/user/keys.md) all come from it. Defaults are the paper's §4.2 set-up: a neo-Hookean sphere,
// h = 0.02a, box 10a with walls at z = +-5a, lambda = 1, simple shear.
//
// Units: a = 1 (equal-volume radius), shear rate 1, external viscosity 1; G = mu gammadot a / (E h)
// (72) sets E = 1 / (G h). Bodies: one [capsule] table (with [shell]), or [[capsule]] entries, each
// with an optional [capsule.shell] table over the top-level [shell] defaults. Messages name the key
// and where its value came from (the file and line, or --set).
#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shell/laws/law.hpp"

namespace capsflow::coupling {

using Vec3 = std::array<double, 3>;

// shell.law: the law's name (shell/material.hpp) and its parameters (defaults where absent).
struct LawSpec {
  std::string name;
  shell::LawParams params;
};

struct ShellSpec {
  LawSpec law;
  double G, thickness, bending_modulus, bending_poisson;
  double area_constraint, volume_constraint;  // global constraints' moduli (0: none)
  int layers;
  std::string force, element, markers, bending;
  std::optional<double> spontaneous_curvature;  // unset: the reference curvature is stress-free
  ShellSpec();
};

struct BodySpec {
  std::string shape, base, mesh_file;
  double ratio, theta0, radius;
  int refine;
  std::optional<Vec3> center;  // unset: the centre of the box
  ShellSpec shell;
  BodySpec();
};

struct FlowSpec {
  std::string background, scheme, kernel, fft_planning;
  double lambda, Re, box, viscous_tol, indicator_cutoff, u_max, contact_range, contact_strength;
  int n;
  int nx, ny, nz;     // 0: n
  double lx, ly, lz;  // 0: box
  bool window, viscous_warm;
  FlowSpec();
  int cells(int axis) const;      // nx, ny, nz resolved
  double length(int axis) const;  // lx, ly, lz resolved
};

struct TimeSpec {
  std::string integrator, flow_region;
  double dt, t_end, output_every, vtk_every, flow_every, newton_tol, krylov_rtol, rkc_damping, dt_min_factor, tolerance,
      dt_max;
  int checkpoint_every, refresh_every, rkc_stages;
  bool volume_correction, adaptive, stress;
  TimeSpec();
};

struct ChecksSpec {
  double volume_change, area_change, min_angle_deg, aspect_ratio, energy_growth, max_speed, steady_window, steady_tol,
      steady_theta_tol, min_gap, tension_noise;
  bool compression;
  ChecksSpec();
};

struct OutputSpec {
  std::string format;  // snapshots: "vtk", "hdf5" or "both"
  OutputSpec();
};

// [cell]: a red cell's physical parameters (0: not given); when given they set shell.G,
// shell.bending_modulus and flow.lambda once at input (coupling/run/scene_cell.cpp).
struct CellSpec {
  double radius_um;            // the cell's radius R0 (the rest shape's rim)
  double Gs_uN_per_m;          // membrane shear modulus
  double kappa_J;              // bending modulus
  double kappa_pN_um;          // the same in pN um (one of the two)
  double mu_plasma_mPa_s;      // outer viscosity
  double mu_cytoplasm_mPa_s;   // inner viscosity
  double shear_rate_per_s;     // gammadot
  CellSpec();
  bool given() const;          // any key set
};

struct Scene {
  std::string source = "(defaults)";
  std::vector<BodySpec> bodies = {BodySpec{}};
  bool body_array = false;  // written as [[capsule]] entries (several bodies, or asked for)
  FlowSpec flow;
  TimeSpec time;
  ChecksSpec checks;
  OutputSpec output;
  CellSpec cell;
  // where each key's value came from ("file:line" or "--set"), for messages; keys as written
  // (capsule.refine, or capsule[1].refine for one entry of several)
  std::map<std::string, std::string> origin;

  BodySpec& body(int i = 0) { return bodies.at(std::size_t(i)); }
  const BodySpec& body(int i = 0) const { return bodies.at(std::size_t(i)); }
  int num_bodies() const { return static_cast<int>(bodies.size()); }
  Vec3 center(int body) const;  // the body's centre (the box centre when unset)
};

Scene load_scene(const std::string& path);
Scene parse_scene(const std::string& text, const std::string& source);
// The scene as TOML, every key with its value (keys left at an unset default as comments).
// commented = true adds each key's one-line doc and unit (--print-default-scene).
std::string scene_to_toml(const Scene& s, bool commented = false);
// Applies "section.key=value" (TOML value syntax, e.g. time.t_end=0.5, shell.law="skalak"; a bare
// word is a string). capsule.* and shell.* apply to every body, capsule[i].* and capsule[i].shell.*
// to body i (from 0).
void apply_override(Scene& s, const std::string& assignment);
// Applies several and validates once at the end (so their order does not matter); all or nothing.
void apply_overrides(Scene& s, const std::vector<std::string>& assignments);
void validate(const Scene& s);
// Converts [cell] (when given) into shell.G, shell.bending_modulus and flow.lambda; throws
// capsflow::Error naming the keys when it contradicts one of them set explicitly.
void apply_cell(Scene& s);  // throws capsflow::Error naming the key and its origin
// Keys set in the scene, to a value other than their default, that have no effect on this run (an
// integrator's key with another integrator, ...) and law parameters the law lacks: one message
// each naming the key and why.
std::vector<std::string> ignored_keys(const Scene& s);

// Every key of the scene as ("section.key", value as TOML text), in the echo's order; a body's
// keys as capsule[i].key when there are several bodies.
std::vector<std::pair<std::string, std::string>> scene_values(const Scene& s);
// What a key is for resuming a run: Physics (capsule, shell, flow: the run is another run if it
// changes), Time (the time integration: changes allowed with --force), Output (output and
// checkpoint intervals: allowed with --force), Free (t_end and [checks]: always allowed).
enum class KeyKind { Physics, Time, Output, Free };
KeyKind key_kind(const std::string& section_key);
// The physics and discretisation keys as canonical text (capsule.mesh_file left out: the run
// fingerprints the mesh itself).
std::string physics_text(const Scene& s);

// The key reference: every key with type, default, range, unit, meaning and when it is used, and
// every law with its parameters; markdown = true for docs/user/keys.md.
std::string key_reference(bool markdown);

}  // namespace capsflow::coupling
