#include "coupling/scene.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <toml++/toml.h>

#include "common/error.hpp"

namespace capsflow::coupling {

namespace {

using Setter = std::function<void(Scene&, const toml::node&, const std::string& where)>;

template <class T>
T get(const toml::node& n, const std::string& where) {
  if constexpr (std::is_same_v<T, std::string>) {
    if (auto v = n.value<std::string>()) return *v;
    throw Error(where + ": expected a string");
  } else if constexpr (std::is_same_v<T, bool>) {
    if (n.is_boolean()) return *n.value<bool>();
    throw Error(where + ": expected true or false");
  } else if constexpr (std::is_same_v<T, int>) {
    if (n.is_integer()) return static_cast<int>(*n.value<int64_t>());
    throw Error(where + ": expected an integer");
  } else {
    if (auto v = n.value<double>()) return *v;
    throw Error(where + ": expected a number");
  }
}

template <class T>
Setter field(T Scene::*member) {
  return [member](Scene& s, const toml::node& n, const std::string& where) { s.*member = get<T>(n, where); };
}

const std::map<std::string, std::map<std::string, Setter>>& keys() {
  static const std::map<std::string, std::map<std::string, Setter>> k = {
      {"capsule",
       {{"shape", field(&Scene::shape)},
        {"ratio", field(&Scene::ratio)},
        {"base", field(&Scene::base)},
        {"refine", field(&Scene::refine)},
        {"mesh_file", field(&Scene::mesh_file)},
        {"theta0", field(&Scene::theta0)}}},
      {"shell",
       {{"law", field(&Scene::law)},
        {"G", field(&Scene::G)},
        {"thickness", field(&Scene::thickness)},
        {"c11", field(&Scene::c11)},
        {"c2_ratio", field(&Scene::c2_ratio)},
        {"layers", field(&Scene::layers)},
        {"force", field(&Scene::force)},
        {"element", field(&Scene::element)},
        {"markers", field(&Scene::markers)},
        {"bending_modulus", field(&Scene::bending_modulus)}}},
      {"flow",
       {{"lambda", field(&Scene::lambda)}, {"Re", field(&Scene::Re)}, {"scheme", field(&Scene::scheme)}, {"n", field(&Scene::n)}, {"box", field(&Scene::box)}}},
      {"time",
       {{"integrator", field(&Scene::integrator)},
        {"dt", field(&Scene::dt)},
        {"t_end", field(&Scene::t_end)},
        {"output_every", field(&Scene::output_every)},
        {"vtk_every", field(&Scene::vtk_every)},
        {"checkpoint_every", field(&Scene::checkpoint_every)},
        {"newton_tol", field(&Scene::newton_tol)},
        {"krylov_rtol", field(&Scene::krylov_rtol)},
        {"refresh_every", field(&Scene::refresh_every)},
        {"dt_min_factor", field(&Scene::dt_min_factor)},
        {"volume_correction", field(&Scene::volume_correction)},
        {"adaptive", field(&Scene::adaptive)},
        {"tolerance", field(&Scene::tolerance)},
        {"dt_max", field(&Scene::dt_max)}}},
  };
  return k;
}

std::string at(const std::string& src, const toml::node& n) {
  return src + ":" + std::to_string(n.source().begin.line);
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& source) {
  toml::table tbl;
  try {
    tbl = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw Error(source, static_cast<int>(e.source().begin.line), std::string("TOML syntax: ") + std::string(e.description()));
  }
  Scene s;
  s.source = source;
  for (const auto& [section, node] : tbl) {
    const std::string sec(section.str());
    auto it = keys().find(sec);
    if (it == keys().end()) throw Error(at(source, node) + ": unknown section [" + sec + "] (expected capsule, shell, flow, time)");
    const toml::table* t = node.as_table();
    if (!t) throw Error(at(source, node) + ": '" + sec + "' must be a table [" + sec + "]");
    for (const auto& [key, value] : *t) {
      const std::string k(key.str());
      auto kt = it->second.find(k);
      const std::string where = at(source, value) + ": " + sec + "." + k;
      if (kt == it->second.end()) throw Error(where + ": unknown key");
      kt->second(s, value, where);
    }
  }
  validate(s);
  return s;
}

namespace {
void set_key(Scene& s, const std::string& assignment) {
  const auto eq = assignment.find('='), dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw Error("--set '" + assignment + "': expected section.key=value");
  const std::string sec = assignment.substr(0, dot), key = assignment.substr(dot + 1, eq - dot - 1);
  auto it = keys().find(sec);
  if (it == keys().end()) throw Error("--set '" + assignment + "': unknown section '" + sec + "'");
  auto kt = it->second.find(key);
  if (kt == it->second.end()) throw Error("--set '" + assignment + "': unknown key " + sec + "." + key);
  toml::table t;
  try {
    t = toml::parse("v = " + assignment.substr(eq + 1), std::string("--set"));
  } catch (const toml::parse_error& e) {
    throw Error("--set '" + assignment + "': bad value (" + std::string(e.description()) + ")");
  }
  kt->second(s, *t.get("v"), "--set " + sec + "." + key);
}
}  // namespace

void apply_override(Scene& s, const std::string& assignment) {
  set_key(s, assignment);
  validate(s);
}

void apply_overrides(Scene& s, const std::vector<std::string>& assignments) {
  for (const auto& a : assignments) set_key(s, a);
  validate(s);  // once, after all of them: the order of --set options does not matter
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, 0, "cannot open scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path);
}

void validate(const Scene& s) {
  auto bad = [&](const std::string& key, const std::string& why) { throw Error(s.source + ": " + key + ": " + why); };
  if (s.shape != "sphere" && s.shape != "spheroid" && s.shape != "biconcave")
    bad("capsule.shape", "expected sphere, spheroid or biconcave, got '" + s.shape + "'");
  if (!(s.ratio > 0 && s.ratio <= 1)) bad("capsule.ratio", "must be in (0, 1]");
  if (s.base != "octa" && s.base != "icosa") bad("capsule.base", "expected octa or icosa");
  if (s.refine < 0 || s.refine > 6) bad("capsule.refine", "must be between 0 and 6");
  if (s.law != "neo-hookean" && s.law != "skalak" && s.law != "mooney-rivlin")
    bad("shell.law", "expected neo-hookean, skalak or mooney-rivlin, got '" + s.law + "'");
  if (!(s.G > 0)) bad("shell.G", "must be positive");
  if (!(s.thickness > 0 && s.thickness < 0.5)) bad("shell.thickness", "must be in (0, 0.5)");
  if (!(s.c11 > 0)) bad("shell.c11", "must be positive");
  if (!(s.c2_ratio >= 0)) bad("shell.c2_ratio", "must be >= 0");
  if (s.layers != 1 && s.layers != 3 && s.layers != 5) bad("shell.layers", "must be 1, 3 or 5");
  if (s.force != "nodal" && s.force != "paper") bad("shell.force", "expected nodal or paper");
  if (s.element != "p2" && s.element != "subdivision") bad("shell.element", "expected p2 or subdivision");
  if (s.markers != "control" && s.markers != "limit") bad("shell.markers", "expected control or limit");
  if (!(s.bending_modulus >= 0)) bad("shell.bending_modulus", "must be >= 0 (0: bending from shell.thickness)");
  if (s.bending_modulus > 0 && !(3 * std::sqrt(s.bending_modulus) < 0.5))
    bad("shell.bending_modulus", "gives a thickness 3 sqrt(K_b) >= 0.5a (K_b must be < 0.0278 E h a^2)");
  if (s.element == "subdivision" && s.force == "paper")
    bad("shell.force", "the paper's redistribution (66) is for the 6-node element; use nodal with subdivision");
  if (s.element == "subdivision" && s.volume_correction)
    bad("time.volume_correction", "is not available with shell.element = subdivision");
  if (!(s.lambda > 0)) bad("flow.lambda", "must be positive");
  if (!(s.Re >= 0)) bad("flow.Re", "must be >= 0");
  if (s.n < 8 || s.n > 512) bad("flow.n", "must be between 8 and 512");
  if (!(s.box > 2.5)) bad("flow.box", "must exceed 2.5 (the capsule must clear the walls)");
  if (s.integrator != "euler" && s.integrator != "rk2" && s.integrator != "jfnk" && s.integrator != "preconditioned")
    bad("time.integrator", "expected euler, rk2, jfnk or preconditioned");
  if (!(s.dt > 0)) bad("time.dt", "must be positive");
  if (!(s.t_end > 0)) bad("time.t_end", "must be positive");
  if (!(s.output_every > 0)) bad("time.output_every", "must be positive");
  if (!(s.vtk_every >= 0)) bad("time.vtk_every", "must be >= 0");
  if (s.checkpoint_every < 1) bad("time.checkpoint_every", "must be >= 1");
  if (!(s.newton_tol > 0)) bad("time.newton_tol", "must be positive");
  if (!(s.krylov_rtol > 0 && s.krylov_rtol < 1)) bad("time.krylov_rtol", "must be in (0, 1)");
  if (s.refresh_every < 1) bad("time.refresh_every", "must be >= 1");
  if (!(s.dt_min_factor > 0 && s.dt_min_factor <= 1)) bad("time.dt_min_factor", "must be in (0, 1]");
  if (s.adaptive && s.integrator == "euler")
    bad("time.adaptive", "needs an error estimate: use rk2, jfnk or preconditioned (euler has none)");
  if (!(s.tolerance > 0)) bad("time.tolerance", "must be positive");
  if (!(s.dt_max > 0)) bad("time.dt_max", "must be positive");
  if (s.adaptive && s.dt_max < s.dt) bad("time.dt_max", "must be >= time.dt");
  if (s.Re > 0 && s.integrator == "preconditioned")
    bad("time.integrator", "the preconditioned integrator needs Re = 0 (use jfnk, euler or rk2 at finite Re)");
  if (s.Re > 100) bad("flow.Re", "must be <= 100 (explicit advection)");
  if (s.scheme != "fast" && s.scheme != "paper") bad("flow.scheme", "expected fast or paper");
  if (s.scheme == "paper" && !(s.Re > 0)) bad("flow.scheme", "the paper's projection scheme needs Re > 0 (it uses rho/dt)");
  if (s.scheme == "paper" && s.integrator == "preconditioned") bad("time.integrator", "use jfnk with the paper's scheme");
}

namespace {
// Shortest text that reads back to the same double (TOML: integers read back as numbers too).
std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
}  // namespace

std::string scene_to_toml(const Scene& s) {
  std::ostringstream o;
  o << "# scene as run (source: " << s.source << ")\n[capsule]\nshape = \"" << s.shape << "\"\nratio = " << num(s.ratio)
    << "\nbase = \"" << s.base << "\"\nrefine = " << s.refine << "\nmesh_file = \"" << s.mesh_file
    << "\"\ntheta0 = " << num(s.theta0) << "\n\n[shell]\nlaw = \"" << s.law << "\"\nG = " << num(s.G) << "\nthickness = " << num(s.thickness)
    << "\nc11 = " << num(s.c11) << "\nc2_ratio = " << num(s.c2_ratio) << "\nlayers = " << s.layers << "\nforce = \"" << s.force
    << "\"\nelement = \"" << s.element << "\"\nmarkers = \"" << s.markers << "\"\nbending_modulus = " << num(s.bending_modulus)
    << "\n\n[flow]\nlambda = " << num(s.lambda) << "\nRe = " << num(s.Re) << "\nscheme = \"" << s.scheme << "\"\nn = " << s.n << "\nbox = " << num(s.box)
    << "\n\n[time]\nintegrator = \"" << s.integrator << "\"\ndt = " << num(s.dt) << "\nt_end = " << num(s.t_end)
    << "\noutput_every = " << num(s.output_every) << "\nvtk_every = " << num(s.vtk_every) << "\ncheckpoint_every = " << s.checkpoint_every
    << "\nnewton_tol = " << num(s.newton_tol) << "\nkrylov_rtol = " << num(s.krylov_rtol) << "\nrefresh_every = " << s.refresh_every
    << "\ndt_min_factor = " << num(s.dt_min_factor) << "\nvolume_correction = " << (s.volume_correction ? "true" : "false")
    << "\nadaptive = " << (s.adaptive ? "true" : "false") << "\ntolerance = " << num(s.tolerance) << "\ndt_max = " << num(s.dt_max) << "\n";
  return o.str();
}

}  // namespace capsflow::coupling
