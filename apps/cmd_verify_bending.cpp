// capsflow verify bending — bending response of the C0 shell element against closed forms:
// cylindrical bending energy (mesh convergence) and the zero-energy fold modes of a cantilever.
//
//   capsflow verify bending                        # meshes 4,8,16,32 cells along the strip
//   capsflow verify bending --cells 4,8 --json --out out/bending
#include <iostream>
#include <memory>

#include "apps/command.hpp"
#include "apps/option_checks.hpp"
#include "verification/bending/bending.hpp"

namespace capsflow::app {
namespace {

struct Args {
  std::vector<int> cells = {4, 8, 16, 32};
  std::string out = "out/bending";
  bool json = false, no_plot = false;
};

const RegisterCommand reg("verify bending", "bending of the C0 element vs closed forms", [](CLI::App& sub) {
  auto a = std::make_shared<Args>();
  sub.add_option("--cells", a->cells, "cells along the strip, per mesh")->check(CLI::Range(1, 100000))->delimiter(',')->capture_default_str();
  sub.add_option("--out", a->out, "output directory")->capture_default_str();
  sub.add_flag("--json", a->json, "print one JSON object");
  sub.add_flag("--no-plot", a->no_plot, "skip the PNG plot");
  sub.callback([a] {
    const auto r = verification::run_bending(a->cells, a->json ? nullptr : &std::cout);
    verification::write_bending_outputs(r, a->out, !a->no_plot);
    if (a->json) std::cout << verification::bending_json(r) << "\n";
    else verification::print_bending_table(r, std::cout);
  });
});

}  // namespace
}  // namespace capsflow::app
