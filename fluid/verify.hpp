#pragma once
// Verification cases of the fluid module (run by `capsflow verify fluid` and the ctest suites):
// each returns its table (grid size, time step, error, observed order, Krylov iterations).
#include <string>
#include <vector>

namespace capsflow::fluid::verify {

struct Row {
  int n = 0;            // cells per direction (nz for 1D-like cases)
  double dt = 0;        // time step (0: steady)
  double error = 0;     // max-norm error (or residual for the algebraic checks)
  double order = 0;     // observed order against the previous row (0 for the first)
  int iterations = 0;   // Krylov iterations or pseudo-time steps, where meaningful
};

struct Case {
  std::string name, scheme, note;
  std::vector<Row> rows;
  double expected_order = 0;  // 0: an algebraic check (error must be at round-off)
  double tolerance = 0;       // pass if all errors <= tolerance (algebraic) or last order >= expected - 0.25
  bool pass = false;
};

// Individual cases; `sizes` lists grid sizes per direction.
Case couette(const std::string& scheme);  // "stokes", "stokes-varmu", "paper", "unsteady"
Case couette_startup(const std::string& scheme, const std::vector<int>& nz);  // "unsteady" | "paper"
Case mms_steady(const std::string& scheme, double lambda, const std::vector<int>& sizes);  // stokes, stokes-varmu, paper
Case projection_divergence(int n);
Case poisson_random(int n, bool dct);
Case vortex_decay(const std::vector<int>& sizes);

// All cases; reduced: the small sizes CI runs (a few seconds).
std::vector<Case> run_all(bool reduced);

}  // namespace capsflow::fluid::verify
