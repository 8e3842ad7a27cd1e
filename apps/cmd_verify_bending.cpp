// capsflow verify bending — bending response of the C0 shell element against closed forms:
// cylindrical bending energy (mesh convergence) and the zero-energy fold modes of a cantilever.
//
//   capsflow verify bending                        # meshes 4,8,16,32 cells along the strip
//   capsflow verify bending --cells 4,8 --json --out out/bending
//   capsflow verify bending --element subdivision   # C1 Loop elements: + square plates, patch tests
#include <iostream>
#include <memory>

#include "apps/command.hpp"
#include "apps/option_checks.hpp"
#include "common/error.hpp"
#include "verification/bending/bending.hpp"
#include "verification/bending/subdivision_bending.hpp"

namespace capsflow::app {
namespace {

struct Args {
  std::vector<int> cells = {4, 8, 16, 32};
  std::vector<int> plate_cells = {8, 16, 32, 64};
  std::string out = "out/bending", element = "p2";
  bool json = false, no_plot = false;
};

const RegisterCommand reg("verify bending", "bending of the shell elements vs closed forms", [](CLI::App& sub) {
  auto a = std::make_shared<Args>();
  sub.add_option("--cells", a->cells, "cells along the strip, per mesh")->check(CLI::Range(1, 100000))->delimiter(',')->capture_default_str();
  sub.add_option("--out", a->out, "output directory")->capture_default_str();
  sub.add_option("--element", a->element, "p2 | subdivision")->capture_default_str();
  sub.add_option("--plate-cells", a->plate_cells, "subdivision: cells per side of the square plates")
      ->delimiter(',')
      ->capture_default_str();
  sub.add_flag("--json", a->json, "print one JSON object");
  sub.add_flag("--no-plot", a->no_plot, "skip the PNG plot");
  sub.callback([a] {
    if (a->element == "subdivision") {
      const auto r = verification::run_subdivision_bending(a->cells, a->plate_cells, a->json ? nullptr : &std::cout);
      verification::write_subdivision_bending_outputs(r, a->out, !a->no_plot);
      if (a->json) std::cout << verification::subdivision_bending_json(r) << "\n";
      else verification::print_subdivision_bending(r, std::cout);
      return;
    }
    if (a->element != "p2") throw Error("--element: expected p2 or subdivision, got '" + a->element + "'");
    const auto r = verification::run_bending(a->cells, a->json ? nullptr : &std::cout);
    verification::write_bending_outputs(r, a->out, !a->no_plot);
    if (a->json) std::cout << verification::bending_json(r) << "\n";
    else verification::print_bending_table(r, std::cout);
  });
});

}  // namespace
}  // namespace capsflow::app
