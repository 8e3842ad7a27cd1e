// The scene keys: the one place where a key is defined (type, default, range, unit, meaning, when
// it has an effect). Everything else reads this table (coupling/run/scene_schema.hpp).
#include <climits>

#include "coupling/run/scene_schema.hpp"
#include "coupling/bodies/body.hpp"
#include "coupling/bodies/element_family.hpp"
#include "coupling/ib/background_flow.hpp"
#include "coupling/time/integrator.hpp"

namespace capsflow::coupling::schema {

namespace {

// Which part of the scene a key of owner type O belongs to, and that part of a scene (body b).
template <class O>
struct Part;
template <>
struct Part<FlowSpec> {
  static constexpr Scope scope = Scope::Flow;
  template <class S>
  static auto& of(S& s, int) { return s.flow; }
};
template <>
struct Part<TimeSpec> {
  static constexpr Scope scope = Scope::Time;
  template <class S>
  static auto& of(S& s, int) { return s.time; }
};
template <>
struct Part<ChecksSpec> {
  static constexpr Scope scope = Scope::Checks;
  template <class S>
  static auto& of(S& s, int) { return s.checks; }
};
template <>
struct Part<OutputSpec> {
  static constexpr Scope scope = Scope::Output;
  template <class S>
  static auto& of(S& s, int) { return s.output; }
};
template <>
struct Part<CellSpec> {
  static constexpr Scope scope = Scope::Cell;
  template <class S>
  static auto& of(S& s, int) { return s.cell; }
};
template <>
struct Part<BodySpec> {
  static constexpr Scope scope = Scope::Body;
  template <class S>
  static auto& of(S& s, int b) { return s.body(b); }
};
template <>
struct Part<ShellSpec> {
  static constexpr Scope scope = Scope::Shell;
  template <class S>
  static auto& of(S& s, int b) { return s.body(b).shell; }
};

template <class T>
constexpr Type type_of() {
  if constexpr (std::is_same_v<T, bool>) return Type::Bool;
  else if constexpr (std::is_same_v<T, int>) return Type::Int;
  else if constexpr (std::is_same_v<T, double>) return Type::Real;
  else return Type::Text;
}

const char* section_of(Scope s) {
  switch (s) {
    case Scope::Flow: return "flow";
    case Scope::Time: return "time";
    case Scope::Checks: return "checks";
    case Scope::Output: return "output";
    case Scope::Cell: return "cell";
    case Scope::Body: return "capsule";
    default: return "shell";
  }
}

// A key bound to the field m of its part; kind from the section unless given.
template <class O, class T>
KeyDef key(const char* name, T O::*m, T def, Range r, const char* unit, const char* doc,
           std::optional<KeyKind> kind = std::nullopt) {
  KeyDef k;
  k.scope = Part<O>::scope;
  k.section = section_of(k.scope);
  k.name = name;
  k.type = type_of<T>();
  k.kind = kind ? *kind
               : k.scope == Scope::Checks ? KeyKind::Free
               : k.scope == Scope::Output ? KeyKind::Output
               : k.scope == Scope::Cell   ? KeyKind::Free
               : k.scope == Scope::Time   ? KeyKind::Time
                                          : KeyKind::Physics;
  k.def = Value(def);
  k.range = r;
  k.unit = unit;
  k.doc = doc;
  k.get = [m](const Scene& s, int b) -> std::optional<Value> { return Value(Part<O>::of(s, b).*m); };
  k.set = [m](Scene& s, int b, const std::optional<Value>& v) { Part<O>::of(s, b).*m = std::get<T>(*v); };
  k.init = [m, def](void* o) { static_cast<O*>(o)->*m = def; };
  return k;
}

KeyDef center_key() {
  KeyDef k;
  k.scope = Scope::Body;
  k.section = "capsule";
  k.name = "center";
  k.type = Type::Point;
  k.def = Value(Vec3{0, 0, 0});
  k.range = {Range::Finite};
  k.unit = "a";
  k.doc = "centre of the body: its mesh, generated about the origin (or read from mesh_file), is translated by this vector";
  k.unset_means("the centre of the box, (lx/2, ly/2, 0)");
  k.get = [](const Scene& s, int b) -> std::optional<Value> {
    const auto& c = s.body(b).center;
    return c ? std::optional<Value>(Value(*c)) : std::nullopt;
  };
  k.set = [](Scene& s, int b, const std::optional<Value>& v) {
    s.body(b).center = v ? std::optional<Vec3>(std::get<Vec3>(*v)) : std::nullopt;
  };
  k.init = [](void* o) { static_cast<BodySpec*>(o)->center.reset(); };
  return k;
}

KeyDef spontaneous_curvature_key() {
  KeyDef k;
  k.scope = Scope::Shell;
  k.section = "shell";
  k.name = "spontaneous_curvature";
  k.type = Type::Real;
  k.def = Value(0.0);
  k.range = {Range::Finite};
  k.unit = "1/a";
  k.doc = "direct bending: the isotropic spontaneous curvature c0, b0_ab = -c0 abar_ab in (B1) (c0 > 0: convex with "
          "the outward normal, a sphere of radius 1/c0; Helfrich's spontaneous curvature is (1 + nu_b) c0, docs/developer/bending.md)";
  k.unset_means("the reference surface's own curvature (the reference shape is stress-free)");
  k.get = [](const Scene& s, int b) -> std::optional<Value> {
    const auto& c = s.body(b).shell.spontaneous_curvature;
    return c ? std::optional<Value>(Value(*c)) : std::nullopt;
  };
  k.set = [](Scene& s, int b, const std::optional<Value>& v) {
    s.body(b).shell.spontaneous_curvature = v ? std::optional<double>(std::get<double>(*v)) : std::nullopt;
  };
  k.init = [](void* o) { static_cast<ShellSpec*>(o)->spontaneous_curvature.reset(); };
  k.when("the bending is direct", [](const Scene& s, int b) { return direct_bending(s.body(b).shell); });
  return k;
}

KeyDef law_key() {
  KeyDef k;
  k.scope = Scope::Shell;
  k.section = "shell";
  k.name = "law";
  k.type = Type::Law;
  k.def = Value(std::string("neo-hookean"));
  k.doc = "membrane law: its name, or a table { name = \"...\", <parameter> = ... } (capsflow keys lists the laws "
          "and their parameters)";
  k.init = [](void* o) { static_cast<ShellSpec*>(o)->law = LawSpec{"neo-hookean", {}}; };
  return k;
}

Range any() { return {Range::Any}; }
Range finite() { return {Range::Finite}; }
Range positive() { return {Range::Positive}; }
Range nonneg() { return {Range::NonNegative}; }
Range interval(double lo, double hi, bool lo_open = false, bool hi_open = false) {
  return {Range::Interval, lo, hi, lo_open, hi_open};
}

bool generated(const Scene& s, int b) { return s.body(b).mesh_file.empty(); }
bool thickness_bending(const Scene& s, int b) { return !direct_bending(s.body(b).shell); }
bool contrast(const Scene& s, int) { return s.flow.lambda != 1.0; }
bool steady_stokes(const Scene& s, int) { return s.flow.Re == 0; }
template <bool IntegratorInfo::*flag>
bool integrator_has(const Scene& s, int) {
  const IntegratorInfo* i = find_integrator(s.time.integrator);
  return i && i->*flag;
}
bool rkc(const Scene& s, int) { return s.time.integrator == "rkc"; }
bool adaptive(const Scene& s, int) { return s.time.adaptive; }
std::vector<std::string> background_list() {
  std::vector<std::string> v;
  for (const BackgroundInfo& b : backgrounds()) v.push_back(b.name);
  return v;
}
std::vector<std::string> element_list() {
  std::vector<std::string> v;
  for (const ElementFamily& e : element_families()) v.push_back(e.name);
  return v;
}
std::vector<std::string> integrator_list() {
  std::vector<std::string> v;
  for (const IntegratorInfo& i : integrators()) v.push_back(i.name);
  return v;
}

std::vector<KeyDef> body_keys() {
  return {
      key("shape", &BodySpec::shape, std::string("sphere"), any(), "",
          "rest shape: a sphere, an oblate spheroid of aspect ratio capsule.ratio, or the biconcave disc of eq. (74); "
          "all of the unit sphere's volume")
          .choose({"sphere", "spheroid", "biconcave"})
          .when("capsule.mesh_file is empty", generated),
      key("ratio", &BodySpec::ratio, 1.0, interval(0, 1, true), "", "aspect ratio b/a of the spheroid")
          .when("capsule.shape = \"spheroid\"",
                [](const Scene& s, int b) { return generated(s, b) && s.body(b).shape == "spheroid"; }),
      key("base", &BodySpec::base, std::string("icosa"), any(), "", "base solid of the generated mesh")
          .choose({"octa", "icosa"})
          .when("capsule.mesh_file is empty", generated),
      key("refine", &BodySpec::refine, 2, interval(0, 6), "",
          "subdivisions of the base solid (icosa: 1 -> 162 nodes, 2 -> 642, 3 -> 2562, 4 -> 10242)")
          .when("capsule.mesh_file is empty", generated),
      key("mesh_file", &BodySpec::mesh_file, std::string(), any(), "",
          "a gmsh .msh file of second-order triangles instead of a generated shape (relative to the scene file; "
          "a run records it as an absolute path; the run fingerprints the mesh itself)",
          KeyKind::Free),
      key("theta0", &BodySpec::theta0, 0.0, finite(), "rad", "initial rotation about the vorticity (y) axis"),
      key("radius", &BodySpec::radius, 1.0, interval(0.05, 100, false, false), "a",
          "size: the mesh (its equal-volume radius 1) is scaled by this factor about its centre; G and the "
          "thickness keep their values, so the body's own capillary number mu gammadot r / (E h) is G x radius"),
      center_key(),
  };
}

std::vector<KeyDef> shell_keys() {
  return {
      law_key(),
      key("G", &ShellSpec::G, 0.1, positive(), "", "capillary number G = mu gammadot a / (E h), eq. (72): sets E = 1 / (G h)"),
      key("thickness", &ShellSpec::thickness, 0.02, interval(0, 0.5, true, true), "a", "shell thickness h")
          .when("shell.bending_modulus = 0 and the bending is by thickness",
                [](const Scene& s, int b) { return s.body(b).shell.bending_modulus == 0 && thickness_bending(s, b); }),
      key("layers", &ShellSpec::layers, 3, any(), "", "Simpson points through the thickness (1: a membrane without bending)")
          .choose({"1", "3", "5"})
          .when("the bending is by thickness", thickness_bending),
      key("force", &ShellSpec::force, std::string("nodal"), any(), "",
          "immersed-boundary force: the nodal force -dE/dx, or the paper's redistribution (66)")
          .choose({"nodal", "paper"})
          .when("shell.element = \"p2\"", [](const Scene& s, int b) { return s.body(b).shell.element == "p2"; }),
      key("element", &ShellSpec::element, std::string("p2"), any(), "",
          "element family: 6-node quadratic triangles (p2) or C1 Loop subdivision patches")
          .choose_from(element_list),
      key("markers", &ShellSpec::markers, std::string("limit"), any(), "",
          "subdivision: the IB markers at the limit points of the control vertices, or at the control points")
          .choose({"limit", "control"})
          .when("shell.element = \"subdivision\"",
                [](const Scene& s, int b) { return s.body(b).shell.element == "subdivision"; }),
      key("bending_modulus", &ShellSpec::bending_modulus, 0.0, nonneg(), "E h a^2",
          "bending modulus K_b: by thickness, > 0 sets the thickness to 3 sqrt(K_b) (K_b = E h^3 / 9 for the "
          "incompressible shell; 0: shell.thickness); direct, the modulus of the bending energy added to a membrane"),
      key("bending", &ShellSpec::bending, std::string("auto"), any(), "",
          "what gives the bending stiffness: the shell's thickness (3D law through the thickness), or a direct "
          "curvature energy with modulus K_b on a pure membrane (subdivision element only; b0 the reference curvature or shell.spontaneous_curvature); auto: "
          "direct on the subdivision element when shell.bending_modulus > 0, thickness otherwise")
          .choose({"auto", "thickness", "direct"}),
      key("bending_poisson", &ShellSpec::bending_poisson, 0.5, interval(0, 1), "",
          "direct bending: W = (K_b/2)[(1 - nu_b)|db|^2 + nu_b (tr db)^2]; 1/2 (the incompressible shell's: the "
          "same small-strain bending as by thickness), 1: the mean curvature only (Helfrich-like)")
          .when("the bending is direct", [](const Scene& s, int b) { return direct_bending(s.body(b).shell); }),
      spontaneous_curvature_key(),
      key("area_constraint", &ShellSpec::area_constraint, 0.0, nonneg(), "E h",
          "global area constraint k_A: adds k_A (A - A0)^2 / (2 A0) on the surface's total area (A0 the "
          "reference's; red-cell models' global constraint; 0: none)"),
      key("volume_constraint", &ShellSpec::volume_constraint, 0.0, nonneg(), "E h / a",
          "global volume constraint k_V: adds k_V (V - V0)^2 / (2 V0) on the enclosed volume (V0 the reference's; "
          "0: none)"),
  };
}

std::vector<KeyDef> flow_keys() {
  return {
      key("background", &FlowSpec::background, std::string("shear"), any(), "",
          "imposed flow: simple shear u = (z, 0, 0) by the walls at z = -+lz/2, plane Poiseuille flow between the "
          "walls at rest, or none")
          .choose_from(background_list),
      key("u_max", &FlowSpec::u_max, 1.0, positive(), "a gammadot",
          "centreline speed of the Poiseuille flow (its wall shear rate is 4 u_max / lz)")
          .when("flow.background = \"poiseuille\"", [](const Scene& s, int) { return s.flow.background == "poiseuille"; }),
      key("lambda", &FlowSpec::lambda, 1.0, interval(0, 1e4, true), "", "viscosity ratio, interior / exterior, eq. (3)"),
      key("Re", &FlowSpec::Re, 0.0, interval(0, 100), "", "Reynolds number rho gammadot a^2 / mu, eq. (73); 0: Stokes flow"),
      key("scheme", &FlowSpec::scheme, std::string("fast"), any(), "",
          "finite Re: the fast path (implicit viscous term, exact per-mode pressure) or the paper's projection/ADI "
          "scheme (52)-(56)")
          .choose({"fast", "paper"})
          .when("flow.Re > 0", [](const Scene& s, int) { return s.flow.Re > 0; }),
      key("n", &FlowSpec::n, 32, interval(8, 512), "", "cells per direction, even (flow.nx, ny, nz override it)"),
      key("nx", &FlowSpec::nx, 0, interval(0, 2048), "", "cells in x, even (0: flow.n)"),
      key("ny", &FlowSpec::ny, 0, interval(0, 2048), "", "cells in y, even (0: flow.n)"),
      key("nz", &FlowSpec::nz, 0, interval(0, 2048), "", "cells in z, between the walls (0: flow.n)"),
      key("box", &FlowSpec::box, 10.0, interval(2.5, 1e3, true), "a",
          "box side, walls at z = -+box/2 (flow.lx, ly, lz override it)"),
      key("lx", &FlowSpec::lx, 0.0, interval(0, 1e4), "a", "box length in x, periodic (0: flow.box)"),
      key("ly", &FlowSpec::ly, 0.0, interval(0, 1e4), "a", "box length in y, periodic (0: flow.box)"),
      key("lz", &FlowSpec::lz, 0.0, interval(0, 1e4), "a", "distance between the walls (0: flow.box)"),
      key("contact_range", &FlowSpec::contact_range, 2.0, nonneg(), "h",
          "range of the contact repulsion between bodies and from the walls' band, in grid spacings (0: none)"),
      key("contact_strength", &FlowSpec::contact_strength, 1.0, positive(), "mu gammadot a^2",
          "scale F0 of the contact force F0 (range / d - 1)^2 between two markers at distance d")
          .when("flow.contact_range > 0", [](const Scene& s, int) { return s.flow.contact_range > 0; }),
      key("viscous_tol", &FlowSpec::viscous_tol, 0.0, interval(0, 1, false, true), "",
          "relative residual of the variable-viscosity solve; 0: automatic (adaptive explicit steps 1e-2 x "
          "time.tolerance, fixed explicit 1e-6, implicit 1e-9)")
          .when("flow.lambda != 1", contrast),
      key("kernel", &FlowSpec::kernel, std::string("divfree"), any(), "",
          "transfer kernel: composite B-splines (divergence-free interpolation, no volume leak) or the paper's "
          "3-point kernel (51)")
          .choose({"divfree", "roma3"}),
      key("indicator_cutoff", &FlowSpec::indicator_cutoff, 2e-3, interval(0, 0.1, false, true), "",
          "the indicator Psi within this of 0 or 1 is set to 0 or 1 (the Poisson indicator's noise)")
          .when("flow.lambda != 1", contrast),
      key("window", &FlowSpec::window, true, any(), "",
          "Stokes flow: solve on the z-planes and y-rows the bodies reach (exact there, stale elsewhere)")
          .when("flow.Re = 0", steady_stokes),
      key("fft_planning", &FlowSpec::fft_planning, std::string("estimate"), any(), "",
          "FFT plans of the steady Stokes solve: estimate (the same in every process) or measure (faster; kept as "
          "wisdom in the run directory for --resume)",
          KeyKind::Time)
          .choose({"estimate", "measure"}),
      key("viscous_warm", &FlowSpec::viscous_warm, true, any(), "",
          "warm-start each variable-viscosity solve from the previous one")
          .when("flow.lambda != 1", contrast),
  };
}

std::vector<KeyDef> time_keys() {
  return {
      key("integrator", &TimeSpec::integrator, std::string("jfnk"), any(), "",
          "time integrator of the markers (the user's guide compares them)")
          .choose_from(integrator_list),
      key("dt", &TimeSpec::dt, 0.02, positive(), "1/gammadot", "time step (adaptive: the first one)"),
      key("t_end", &TimeSpec::t_end, 10.0, positive(), "1/gammadot", "end of the run", KeyKind::Free),
      key("output_every", &TimeSpec::output_every, 0.25, positive(), "1/gammadot",
          "interval of the diagnostics (timeseries.csv)", KeyKind::Output),
      key("vtk_every", &TimeSpec::vtk_every, 1.0, nonneg(), "1/gammadot",
          "interval of the snapshots, a multiple of time.output_every (0: none)", KeyKind::Output),
      key("flow_every", &TimeSpec::flow_every, 0.0, nonneg(), "1/gammadot",
          "interval of the flow-field snapshots (flow/*.vti, flow.pvd: velocity and pressure on the grid), a "
          "multiple of time.output_every (0: none)",
          KeyKind::Output),
      key("flow_region", &TimeSpec::flow_region, std::string("xz"), any(), "",
          "where the flow field is written: the shear plane y = ly/2 (xz), or the whole box (box)", KeyKind::Output)
          .choose({"xz", "box"})
          .when("time.flow_every > 0", [](const Scene& s, int) { return s.time.flow_every > 0; }),
      key("stress", &TimeSpec::stress, false, any(), "",
          "the particle stress at every output: each body's stresslet (time series columns S_xx ... S_yz over "
          "mu gammadot V) and the suspension's effective viscosity and normal-stress differences (suspension.csv)",
          KeyKind::Physics),
      key("checkpoint_every", &TimeSpec::checkpoint_every, 25, interval(1, INT_MAX), "steps", "checkpoint interval",
          KeyKind::Output),
      key("newton_tol", &TimeSpec::newton_tol, 1e-7, positive(), "a", "Newton tolerance on ||g||_inf of (69)")
          .when("time.integrator is implicit (jfnk, preconditioned)", integrator_has<&IntegratorInfo::implicit>),
      key("krylov_rtol", &TimeSpec::krylov_rtol, 1e-2, interval(0, 1, true, true), "",
          "relative tolerance of each GMRES solve (inexact Newton)")
          .when("time.integrator is implicit (jfnk, preconditioned)", integrator_has<&IntegratorInfo::implicit>),
      key("refresh_every", &TimeSpec::refresh_every, 20, interval(1, INT_MAX), "steps",
          "preconditioner refactorisation (preconditioned) or spectral-radius refresh (rkc) interval")
          .when("time.integrator = \"preconditioned\" or \"rkc\"", integrator_has<&IntegratorInfo::refreshes>),
      key("rkc_stages", &TimeSpec::rkc_stages, 0, interval(0, 1000), "", "stages per step (0: from the spectral radius)")
          .when("time.integrator = \"rkc\"", rkc),
      key("rkc_damping", &TimeSpec::rkc_damping, 2.0 / 13.0, interval(0, 100, true, true), "",
          "damping eps of the Chebyshev stability polynomial (larger: stiff modes damped faster, more stages)")
          .when("time.integrator = \"rkc\"", rkc),
      key("dt_min_factor", &TimeSpec::dt_min_factor, 1.0 / 64, interval(0, 1, true), "",
          "retries halve the step down to time.dt x this"),
      key("volume_correction", &TimeSpec::volume_correction, false, any(), "",
          "restore each body's enclosed volume after each step (the smallest normal displacement)"),
      key("adaptive", &TimeSpec::adaptive, false, any(), "", "adapt the step to the local error estimate"),
      key("tolerance", &TimeSpec::tolerance, 1e-4, positive(), "a", "local error per step of adaptive steps")
          .when("time.adaptive = true", adaptive),
      key("dt_max", &TimeSpec::dt_max, 0.2, positive(), "1/gammadot", "largest adaptive step")
          .when("time.adaptive = true", adaptive),
  };
}

std::vector<KeyDef> checks_keys() {
  return {
      key("volume_change", &ChecksSpec::volume_change, 0.01, positive(), "", "largest |V - V0| / V0 of a body"),
      key("area_change", &ChecksSpec::area_change, 1.0, positive(), "", "largest |A - A0| / A0 (absurd stretch)"),
      key("min_angle_deg", &ChecksSpec::min_angle_deg, 10.0, interval(0, 60, false, true), "deg",
          "smallest angle of a vertex triangle"),
      key("aspect_ratio", &ChecksSpec::aspect_ratio, 10.0, interval(1, 1e6), "",
          "largest aspect ratio of a vertex triangle (1: equilateral)"),
      key("energy_growth", &ChecksSpec::energy_growth, 10.0, interval(1, 1e12, true), "",
          "largest factor of the elastic energy between two outputs"),
      key("max_speed", &ChecksSpec::max_speed, 0.0, nonneg(), "a gammadot",
          "marker speed of an exploding step, checked each step (0: twice the largest wall speed)"),
      key("steady_window", &ChecksSpec::steady_window, 0.2, interval(0, 1, true), "",
          "the steady value: over this last fraction of the run"),
      key("steady_tol", &ChecksSpec::steady_tol, 0.01, positive(), "",
          "steady if (max - min) of D_xz over the window <= this x its mean (and theta steady)"),
      key("steady_theta_tol", &ChecksSpec::steady_theta_tol, 0.01, positive(), "pi",
          "steady if (max - min) of theta over the window <= this x pi (and D_xz steady)"),
      key("min_gap", &ChecksSpec::min_gap, 0.25, nonneg(), "h",
          "smallest distance between markers of two bodies, in grid spacings, below which they overlap (the contact "
          "repulsion was overrun)"),
      key("tension_noise", &ChecksSpec::tension_noise, 0.3, nonneg(), "",
          "largest mesh-scale noise of the membrane's tension: the rms over elements of its isotropic tension minus "
          "that of its neighbours, over the rms tension (0: not measured)"),
      key("compression", &ChecksSpec::compression, false, any(), "",
          "track the membrane's compression at every output: timeseries.csv columns min_tension_over_Gs (the "
          "smallest principal tension) and compressed_area_fraction (area below -0.05 Gs)",
          KeyKind::Physics),
  };
}

std::vector<KeyDef> output_keys() {
  return {
      key("format", &OutputSpec::format, std::string("vtk"), any(), "",
          "format of the snapshots (time.vtk_every, time.flow_every): \"vtk\" (snapshots/*.vtu + capsule.pvd, "
          "flow/*.vti + flow.pvd), \"hdf5\" (run.h5 with the XDMF indexes capsule.xmf and flow.xmf) or \"both\"")
          .choose({"vtk", "hdf5", "both"}),
  };
}

// [cell]: inputs only (kind Free: the keys they set are the run's physics).
std::vector<KeyDef> cell_keys() {
  return {
      key("radius_um", &CellSpec::radius_um, 0.0, nonneg(), "um",
          "the cell's radius R0, the rim's radius of the rest shape (Evans-Fung: 3.91 um); the solver's length a, the "
          "equal-volume radius, is R0 over the shape's rim radius in a (biconcave: 1.3857, spheroid: ratio^(-1/3), "
          "sphere: 1) and over capsule.radius. [cell] sets shell.G, shell.bending_modulus and flow.lambda (0: no [cell])"),
      key("Gs_uN_per_m", &CellSpec::Gs_uN_per_m, 0.0, nonneg(), "uN/m",
          "membrane shear modulus Gs: E h = Gs / f with f the law's shear-modulus factor (1/3 neo-Hookean, 1/2 "
          "Skalak); sets shell.G = mu_plasma gammadot a / (E h), eq. (72)"),
      key("kappa_J", &CellSpec::kappa_J, 0.0, nonneg(), "J",
          "bending modulus kappa; sets shell.bending_modulus = kappa / (E h a^2) (0: shell.bending_modulus as given)"),
      key("kappa_pN_um", &CellSpec::kappa_pN_um, 0.0, nonneg(), "pN um", "bending modulus in pN um (1e-18 J), instead of cell.kappa_J"),
      key("mu_plasma_mPa_s", &CellSpec::mu_plasma_mPa_s, 0.0, nonneg(), "mPa s", "viscosity of the outer liquid (the unit of viscosity)"),
      key("mu_cytoplasm_mPa_s", &CellSpec::mu_cytoplasm_mPa_s, 0.0, nonneg(), "mPa s",
          "viscosity of the cytoplasm; sets flow.lambda = mu_cytoplasm / mu_plasma (0: flow.lambda as given)"),
      key("shear_rate_per_s", &CellSpec::shear_rate_per_s, 0.0, nonneg(), "1/s",
          "shear rate gammadot (the unit of rate: the summary's \"physical\" block gives times in s and rates in 1/s)"),
  };
}

}  // namespace

const std::vector<KeyDef>& keys() {
  static const std::vector<KeyDef> k = [] {
    std::vector<KeyDef> all;
    for (auto part : {body_keys(), shell_keys(), flow_keys(), time_keys(), checks_keys(), output_keys(), cell_keys()})
      all.insert(all.end(), part.begin(), part.end());
    return all;
  }();
  return k;
}

}  // namespace capsflow::coupling::schema
