// capsflow verify fluid — the fluid module's verification cases (Couette for every scheme, Poisson
// and projection round-off checks, manufactured steady Stokes at lambda = 1, 5, 0.2 for the FFT,
// Krylov and paper's schemes, Couette start-up against its Fourier series, a decaying vortex at
// Re = 10): per case the errors and observed orders; fails (exit 2) if any case fails.
//
//   capsflow verify fluid            # reduced sizes (a few seconds), as CI runs it
//   capsflow verify fluid --full --json > fluid_verify.json   # 16^3..128^3 (minutes)
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "apps/command.hpp"
#include "apps/option_checks.hpp"
#include "common/error.hpp"
#include "common/timer.hpp"
#include "fluid/threads.hpp"
#include "fluid/verify.hpp"

namespace capsflow::app {
namespace {

void run(bool full, bool json, int threads) {
  fluid::set_threads(threads);
  Timer t;
  const auto cases = fluid::verify::run_all(!full);
  nlohmann::json out = nlohmann::json::array();
  bool ok = true;
  for (const auto& c : cases) {
    ok = ok && c.pass;
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : c.rows)
      rows.push_back({{"n", r.n}, {"dt", r.dt}, {"error", r.error}, {"order", r.order}, {"iterations", r.iterations}});
    out.push_back({{"case", c.name}, {"scheme", c.scheme}, {"note", c.note}, {"pass", c.pass},
                   {"expected_order", c.expected_order}, {"tolerance", c.tolerance}, {"rows", rows}});
    if (json) continue;
    std::cout << (c.pass ? "PASS " : "FAIL ") << c.name << " [" << c.scheme << "]: " << c.note << "\n";
    std::cout << "       n        dt        error   order   iters\n";
    for (const auto& r : c.rows)
      std::cout << std::setw(8) << r.n << std::setw(10) << std::setprecision(3) << r.dt << std::setw(13)
                << std::scientific << std::setprecision(3) << r.error << std::defaultfloat << std::fixed
                << std::setw(8) << std::setprecision(2) << (r.order == 0 ? 0.0 : r.order) << std::setw(8) << r.iterations
                << std::defaultfloat << "\n";
  }
  if (json)
    std::cout << nlohmann::json{{"cases", out}, {"seconds", t.seconds()}, {"pass", ok}}.dump(2) << "\n";
  else
    std::cout << (ok ? "all fluid cases passed" : "SOME FLUID CASES FAILED") << " (" << std::setprecision(3)
              << t.seconds() << " s)\n";
  if (!ok) throw Error("verify fluid: a case failed");
}

RegisterCommand reg("verify fluid", "fluid module verification: Couette, Poisson, MMS orders, start-up, vortex",
                    [](CLI::App& sub) {
                      static bool full = false, json = false;
                      static int threads = 1;
                      sub.add_flag("--full", full, "16^3..128^3 instead of the reduced CI sizes");
                      sub.add_flag("--json", json, "print JSON instead of tables");
                      sub.add_option("--threads", threads, "threads (OpenMP loops and FFTW)")->check(CLI::Range(1, 256));
                      sub.callback([] { run(full, json, threads); });
                    });

}  // namespace
}  // namespace capsflow::app
