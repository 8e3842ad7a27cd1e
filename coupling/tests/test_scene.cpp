// Scene files: defaults, round trip through scene_to_toml, and errors that name the file, line
// and key for unknown keys, wrong types and impossible values.
#include <doctest/doctest.h>

#include "common/error.hpp"
#include "coupling/scene.hpp"

using namespace capsflow;
using namespace capsflow::coupling;

TEST_CASE("scene defaults, parsing and round trip") {
  const Scene d = parse_scene("", "empty.toml");
  CHECK(d.G == 0.1);
  CHECK(d.thickness == 0.02);
  CHECK(d.box == 10.0);
  const Scene s = parse_scene("[shell]\nG = 0.05\nlaw = \"skalak\"\n[flow]\nn = 48\n[time]\ndt = 0.01\n", "a.toml");
  CHECK(s.G == 0.05);
  CHECK(s.law == "skalak");
  CHECK(s.n == 48);
  CHECK(s.dt == 0.01);
  const Scene r = parse_scene(scene_to_toml(s), "round.toml");
  CHECK(r.G == s.G);
  CHECK(r.law == s.law);
  CHECK(r.n == s.n);
  CHECK(r.dt == s.dt);
  CHECK(r.newton_tol == s.newton_tol);
  CHECK(r.scheme == s.scheme);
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
  CHECK_THROWS_WITH_AS(parse_scene("[shell\nG = 1\n", "bad.toml"), doctest::Contains("bad.toml:1"), Error);
  CHECK_THROWS_WITH_AS(load_scene("/nonexistent/scene.toml"), doctest::Contains("/nonexistent/scene.toml"), Error);
}

TEST_CASE("command-line overrides") {
  Scene s;
  apply_override(s, "time.t_end=0.5");
  apply_override(s, "shell.law=\"skalak\"");
  apply_override(s, "flow.n=16");
  CHECK(s.t_end == 0.5);
  CHECK(s.law == "skalak");
  CHECK(s.n == 16);
  CHECK_THROWS_WITH_AS(apply_override(s, "time.tend=1"), doctest::Contains("unknown key time.tend"), Error);
  CHECK_THROWS_WITH_AS(apply_override(s, "flow.n=4"), doctest::Contains("flow.n"), Error);
  CHECK_THROWS_AS(apply_override(s, "nonsense"), Error);
  // several at once are validated together: the order does not matter
  Scene p;
  apply_overrides(p, {"flow.scheme=\"paper\"", "flow.Re=0.01", "time.adaptive=true", "time.integrator=\"rk2\""});
  CHECK(p.scheme == "paper");
  CHECK(p.adaptive);
  CHECK_THROWS_WITH_AS(apply_overrides(p, {"time.adaptive=1"}), doctest::Contains("expected true or false"), Error);
  CHECK_THROWS_WITH_AS(apply_overrides(p, {"time.integrator=\"euler\""}), doctest::Contains("time.adaptive"), Error);
}
