// Scene files: defaults, round trip through scene_to_toml, and errors that name the file, line
// and key for unknown keys, wrong types and impossible values.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "coupling/scene.hpp"

using namespace capsflow;
using namespace capsflow::coupling;

TEST_CASE("scene defaults, parsing and round trip") {
  const Scene d = parse_scene("", "empty.toml");
  CHECK(d.body().shell.G == 0.1);
  CHECK(d.body().shell.thickness == 0.02);
  CHECK(d.flow.box == 10.0);
  const Scene s = parse_scene("[shell]\nG = 0.05\nlaw = \"skalak\"\n[flow]\nn = 48\n[time]\ndt = 0.01\n", "a.toml");
  CHECK(s.body().shell.G == 0.05);
  CHECK(s.body().shell.law.name == "skalak");
  CHECK(s.flow.n == 48);
  CHECK(s.time.dt == 0.01);
  const Scene r = parse_scene(scene_to_toml(s), "round.toml");
  CHECK(r.body().shell.G == s.body().shell.G);
  CHECK(r.body().shell.law.name == s.body().shell.law.name);
  CHECK(r.flow.n == s.flow.n);
  CHECK(r.time.dt == s.time.dt);
  CHECK(r.time.newton_tol == s.time.newton_tol);
  CHECK(r.flow.scheme == s.flow.scheme);
}

TEST_CASE("bad scenes give errors naming file, line and key") {
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nG = 0.1\nGee = 3\n", "bad.toml"), doctest::Contains("bad.toml:3: shell.Gee: unknown key"),
                       Error);
  CHECK_THROWS_WITH_AS(parse_scene("[fluid]\nn = 3\n", "bad.toml"), doctest::Contains("unknown section [fluid]"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[flow]\nn = \"many\"\n", "bad.toml"), doctest::Contains("flow.n: expected an integer"),
                       Error);
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nG = -1\n", "bad.toml"), doctest::Contains("bad.toml:2: shell.G: must be a finite number > 0, got -1"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[time]\nintegrator = \"leapfrog\"\n", "bad.toml"), doctest::Contains("time.integrator"),
                       Error);
  CHECK_THROWS_WITH_AS(parse_scene("[time]\nintegrator = \"rkc\"\nrkc_stages = 1\n", "bad.toml"),
                       doctest::Contains("time.rkc_stages"), Error);
  CHECK_NOTHROW(parse_scene("[time]\nintegrator = \"rkc\"\nrkc_stages = 7\n", "ok.toml"));
  CHECK_THROWS_WITH_AS(parse_scene("[flow]\nRe = 1\n[time]\nintegrator = \"rkc\"\n", "bad.toml"), doctest::Contains("Re = 0"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[shell\nG = 1\n", "bad.toml"), doctest::Contains("bad.toml:1"), Error);
  CHECK_THROWS_WITH_AS(load_scene("/nonexistent/scene.toml"), doctest::Contains("/nonexistent/scene.toml"), Error);
}

TEST_CASE("command-line overrides") {
  Scene s;
  apply_override(s, "time.t_end=0.5");
  apply_override(s, "shell.law=\"skalak\"");
  apply_override(s, "flow.n=16");
  CHECK(s.time.t_end == 0.5);
  CHECK(s.body().shell.law.name == "skalak");
  CHECK(s.flow.n == 16);
  CHECK_THROWS_WITH_AS(apply_override(s, "time.tend=1"), doctest::Contains("unknown key time.tend"), Error);
  CHECK_THROWS_WITH_AS(apply_override(s, "flow.n=4"), doctest::Contains("flow.n"), Error);
  CHECK_THROWS_AS(apply_override(s, "nonsense"), Error);
  // several at once are validated together: the order does not matter
  Scene p;
  apply_overrides(p, {"flow.scheme=\"paper\"", "flow.Re=0.01", "time.adaptive=true", "time.integrator=\"rk2\""});
  CHECK(p.flow.scheme == "paper");
  CHECK(p.time.adaptive);
  CHECK_THROWS_WITH_AS(apply_overrides(p, {"time.adaptive=1"}), doctest::Contains("expected true or false"), Error);
  CHECK_THROWS_WITH_AS(apply_overrides(p, {"time.integrator=\"euler\""}), doctest::Contains("time.adaptive"), Error);
}

TEST_CASE("every number must be finite and in range, the message names the key and its origin") {
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nG = inf\n", "s.toml"), doctest::Contains("s.toml:2: shell.G: must be a finite number > 0, got inf"),
                       Error);
  CHECK_THROWS_WITH_AS(parse_scene("[time]\nt_end = inf\n", "s.toml"), doctest::Contains("time.t_end"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[time]\ndt = nan\n", "s.toml"), doctest::Contains("time.dt: must be a finite number > 0, got nan"),
                       Error);
  CHECK_THROWS_WITH_AS(parse_scene("[flow]\nbox = inf\n", "s.toml"), doctest::Contains("flow.box: must be in (2.5, 1000], got inf"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[flow]\nlambda = inf\n", "s.toml"), doctest::Contains("flow.lambda"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[capsule]\ntheta0 = nan\n", "s.toml"), doctest::Contains("s.toml:2: capsule.theta0"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[flow]\nn = 4294967360\n", "s.toml"), doctest::Contains("flow.n: integer out of range, got 4294967360"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[time]\ndt = 1e-300\n", "s.toml"), doctest::Contains("more than 1e9"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[time]\noutput_every = 0.1\nvtk_every = 0.25\n", "s.toml"),
                       doctest::Contains("multiple of time.output_every"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[checks]\nsteady_window = 2\n", "s.toml"), doctest::Contains("checks.steady_window"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[flow]\nfft_planning = \"patient\"\n", "s.toml"), doctest::Contains("flow.fft_planning"), Error);
  CHECK(parse_scene("[flow]\nfft_planning = \"measure\"\n", "s.toml").flow.fft_planning == "measure");
  // a --set value is blamed on --set, not on the scene file
  Scene s = parse_scene("[shell]\nG = 0.1\n", "s.toml");
  CHECK_THROWS_WITH_AS(apply_overrides(s, {"shell.G=inf"}), doctest::Contains("--set shell.G: must be a finite number > 0, got inf"),
                       Error);
  Scene d;
  CHECK_THROWS_WITH_AS(apply_overrides(d, {"time.dt=0.5", "time.adaptive=true", "time.integrator=\"rk2\""}),
                       doctest::Contains("time.dt_max (default): must be >= time.dt"), Error);
}

TEST_CASE("--set takes bare words for strings, scene files: directories refused, mesh_file relative to the file") {
  Scene s;
  apply_overrides(s, {"shell.law=skalak", "time.integrator=rk2"});
  CHECK(s.body().shell.law.name == "skalak");
  CHECK(s.time.integrator == "rk2");
  CHECK_THROWS_WITH_AS(apply_overrides(s, {"time.dt=fast"}), doctest::Contains("--set time.dt: expected a number"), Error);
  CHECK_THROWS_WITH_AS(apply_overrides(s, {"time.dt=1 2"}), doctest::Contains("--set time.dt: cannot read the value"), Error);
  CHECK_THROWS_WITH_AS(load_scene(CAPSFLOW_SOURCE_DIR), doctest::Contains("is a directory"), Error);
  const std::string dir = std::string(CAPSFLOW_BINARY_DIR) + "/test-scene-dir";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/s.toml") << "[capsule]\nmesh_file = \"meshes/c.msh\"\n";
  CHECK(load_scene(dir + "/s.toml").body().mesh_file == dir + "/meshes/c.msh");
  Scene o;
  apply_overrides(o, {"capsule.mesh_file=\"rel/c.msh\""});  // on the command line: relative to the working directory
  CHECK(o.body().mesh_file == "rel/c.msh");
  apply_overrides(o, {"capsule.mesh_file=/abs/c.msh"});  // a path as a bare word
  CHECK(o.body().mesh_file == "/abs/c.msh");
  apply_overrides(o, {"capsule.mesh_file=./c.msh"});
  CHECK(o.body().mesh_file == "./c.msh");
}

TEST_CASE("scene keys for resuming: physics, time, output and free keys") {
  CHECK(key_kind("shell.G") == KeyKind::Physics);
  CHECK(key_kind("flow.n") == KeyKind::Physics);
  CHECK(key_kind("capsule.refine") == KeyKind::Physics);
  CHECK(key_kind("time.dt") == KeyKind::Time);
  CHECK(key_kind("time.integrator") == KeyKind::Time);
  CHECK(key_kind("time.output_every") == KeyKind::Output);
  CHECK(key_kind("time.t_end") == KeyKind::Free);
  CHECK(key_kind("checks.volume_change") == KeyKind::Free);
  Scene a, b;
  b.time.t_end = 20;
  b.time.dt = 0.01;
  CHECK(physics_text(a) == physics_text(b));
  b.body().shell.G = 0.2;
  CHECK(physics_text(a) != physics_text(b));
  const auto v = scene_values(a);
  CHECK(v.size() >= 40);  // every key of the scene
  CHECK(std::find(v.begin(), v.end(), std::make_pair(std::string("shell.G"), std::string("0.1"))) != v.end());
}

TEST_CASE("several bodies: [[capsule]] entries with their own [capsule.shell] over the [shell] defaults") {
  const std::string text =
      "[shell]\nG = 0.05\n"
      "[[capsule]]\ncenter = [3, 5, 0]\n"
      "[[capsule]]\ncenter = [7, 5, 0.5]\nshape = \"spheroid\"\nratio = 0.5\n[capsule.shell]\nG = 0.2\nlaw = { name = \"skalak\", c11 = 10 }\n";
  const Scene s = parse_scene(text, "two.toml");
  REQUIRE(s.num_bodies() == 2);
  CHECK(s.body(0).shell.G == 0.05);
  CHECK(s.body(1).shell.G == 0.2);
  CHECK(s.body(1).shell.law.name == "skalak");
  CHECK(s.body(1).shell.law.params.at("c11") == 10);
  CHECK(s.body(0).shell.law.name == "neo-hookean");
  CHECK(s.center(1) == Vec3{7, 5, 0.5});
  CHECK(s.center(0) == Vec3{3, 5, 0});
  const Scene r = parse_scene(scene_to_toml(s), "round.toml");  // the echo reads back the same
  CHECK(physics_text(r) == physics_text(s));
  CHECK(r.num_bodies() == 2);
  Scene o = s;  // --set: one body, or all
  apply_overrides(o, {"capsule[1].shell.G=0.3", "capsule.refine=1"});
  CHECK(o.body(1).shell.G == 0.3);
  CHECK(o.body(0).shell.G == 0.05);
  CHECK(o.body(0).refine == 1);
  CHECK(o.body(1).refine == 1);
  CHECK_THROWS_WITH_AS(apply_overrides(o, {"capsule[2].refine=1"}), doctest::Contains("has 2 bodies"), Error);
  CHECK_THROWS_WITH_AS(parse_scene(text + "[[capsule]]\nratio = 2\n", "three.toml"),
                       doctest::Contains("three.toml:13: capsule[2].ratio: must be in (0, 1], got 2"), Error);
}

TEST_CASE("laws from the registry: a name or a table, parameters checked, older spellings, the echo") {
  const Scene y = parse_scene("[shell]\nlaw = { name = \"yeoh\", c3_ratio = 0.2 }\n", "y.toml");
  CHECK(y.body().shell.law.name == "yeoh");
  CHECK(y.body().shell.law.params.at("c3_ratio") == 0.2);
  const Scene t = parse_scene("[shell.law]\nname = \"mooney-rivlin\"\nc2_ratio = 0.5\n", "t.toml");
  CHECK(t.body().shell.law.params.at("c2_ratio") == 0.5);
  const Scene old = parse_scene("[shell]\nlaw = \"skalak\"\nc11 = 50\n", "old.toml");  // the older spelling
  CHECK(old.body().shell.law.params.at("c11") == 50);
  CHECK(scene_to_toml(old).find("law = { name = \"skalak\", c11 = 50 }") != std::string::npos);
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nlaw = \"hooke\"\n", "h.toml"), doctest::Contains("h.toml:2: shell.law: unknown law 'hooke'"),
                       Error);
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nlaw = { name = \"skalak\", c11 = -1 }\n", "c.toml"),
                       doctest::Contains("shell.law.c11: must be in (0, 1e+06], got -1"), Error);
  Scene s;
  apply_overrides(s, {"shell.law=skalak", "shell.law.c11=7"});
  CHECK(s.body().shell.law.params.at("c11") == 7);
}

TEST_CASE("keys without effect are named, unknown keys suggest the nearest, grid refusals name the key") {
  const Scene s = parse_scene("[shell]\nc11 = 10\n[time]\nintegrator = \"rk2\"\nnewton_tol = 1e-9\n", "w.toml");
  const std::vector<std::string> w = ignored_keys(s);
  REQUIRE(w.size() == 2);
  CHECK(w[0].find("w.toml:5: time.newton_tol has no effect: it is used when time.integrator is implicit") != std::string::npos);
  CHECK(w[1].find("w.toml:2: shell.law.c11 has no effect: the neo-hookean law has no parameter c11") != std::string::npos);
  CHECK(ignored_keys(Scene{}).empty());  // defaults never warn
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nC = 3\n", "u.toml"),
                       doctest::Contains("u.toml:2: shell.C: unknown key (did you mean shell.law.c11?)"), Error);  // Skalak's C
  const Scene k = parse_scene("[shell]\nlaw = { name = \"skalak\", C = 10 }\n", "k.toml");
  REQUIRE(ignored_keys(k).size() == 1);
  CHECK(ignored_keys(k)[0].find("the skalak law has no parameter C (did you mean c11, Skalak's C?)") != std::string::npos);
  CHECK_THROWS_WITH_AS(parse_scene("[shell]\nGG = 3\n", "u.toml"), doctest::Contains("(did you mean shell.G?)"), Error);
  CHECK_THROWS_WITH_AS(parse_scene("[time]\ntend = 3\n", "u.toml"), doctest::Contains("(did you mean time.t_end?)"), Error);
  Scene g;
  CHECK_THROWS_WITH_AS(apply_overrides(g, {"flow.n=47"}), doctest::Contains("--set flow.n: must be even, got 47"), Error);
  CHECK_THROWS_WITH_AS(apply_overrides(g, {"flow.ny=25"}), doctest::Contains("--set flow.ny: must be even, got 25"), Error);
  apply_overrides(g, {"flow.nx=48", "flow.lz=12"});
  CHECK(g.flow.cells(0) == 48);
  CHECK(g.flow.cells(1) == g.flow.n);
  CHECK(g.flow.length(2) == 12);
  CHECK(g.center(0) == Vec3{5, 5, 0});
}

TEST_CASE("the commented echo (--print-default-scene) reads back to the defaults, every key in the reference") {
  const std::string t = scene_to_toml(Scene{}, true);
  CHECK(t.find("# capillary number G") != std::string::npos);
  const Scene d = parse_scene(t, "default.toml");
  CHECK(physics_text(d) == physics_text(Scene{}));
  CHECK(scene_values(d) == scene_values(Scene{}));
  const std::string ref = key_reference(true);
  for (const auto& [k, v] : scene_values(Scene{})) CHECK(ref.find("| `" + k.substr(k.find('.') + 1) + "` |") != std::string::npos);
  CHECK(ref.find("`yeoh`") != std::string::npos);
  CHECK(ref.find("`rkc`") != std::string::npos);
}
