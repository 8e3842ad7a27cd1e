#include "verification/bending/bending.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/timer.hpp"
#include "shell/shell_model.hpp"
#include "shell/tests/test_support.hpp"
#include "shell/thickness_rule.hpp"
#include "verification/plotting.hpp"

namespace capsflow::verification {

namespace {

shell::ShellOptions strip_options(const BendingResult& r, int layers) {
  shell::ShellOptions o;
  o.thickness = r.thickness;
  o.material = shell::MooneyRivlin::neo_hookean(r.E);
  o.thickness_points = layers;
  return o;
}

// Strip on the cylinder of curvature kappa bending toward its normal (+z).
meshes::Points roll(const meshes::Points& X, double kappa) {
  meshes::Points x = X;
  for (int i = 0; i < X.rows(); ++i) {
    const double s = X(i, 0);
    x(i, 0) = std::sin(kappa * s) / kappa;
    x(i, 2) = (1 - std::cos(kappa * s)) / kappa;
  }
  return x;
}

}  // namespace

BendingResult run_bending(const std::vector<int>& cells, std::ostream* log) {
  if (cells.empty()) throw Error("bending: give at least one mesh size");
  BendingResult r;
  const shell::MooneyRivlin law = shell::MooneyRivlin::neo_hookean(r.E);
  // exact energy per unit area of the layered model: lambda_1 = 1 - xi3 kappa, lambda_2 = 1
  double w_model = 0;
  for (const auto& q : shell::simpson_rule(r.thickness, 3)) {
    const double l = 1 - q.xi3 * r.kappa;
    w_model += q.w * law.reduced(l * l + 1.0, l * l).W;
  }
  const double area = r.length * r.width;
  for (int n : cells) {
    if (n < 1) throw Error("bending: mesh size must be >= 1");
    Timer t;
    BendingRow row;
    const int m = std::max(1, n / 4);
    const meshes::SurfaceMesh strip = shell::testing::flat_patch(n, m, r.length, r.width);
    const meshes::Points x = roll(strip.x, r.kappa);
    row.cells = n;
    row.elements = strip.num_elements();
    row.nodes = strip.num_nodes();
    row.energy = shell::ShellModel(strip, strip_options(r, 3)).energy(x);
    row.membrane_fraction = shell::ShellModel(strip, strip_options(r, 1)).energy(x) / row.energy;
    row.energy_model = w_model * area;
    row.energy_linear = r.E * std::pow(r.thickness, 3) * r.kappa * r.kappa / 18.0 * area;
    row.rel_error = std::abs(row.energy - row.energy_model) / row.energy_model;
    row.seconds = t.seconds();
    r.rows.push_back(row);
    if (log) *log << "  cylindrical bending, " << n << " x " << m << " cells: rel. error " << row.rel_error << "\n";
  }
  if (r.rows.size() >= 2) {
    const auto &a = r.rows[r.rows.size() - 2], &b = r.rows.back();
    r.observed_order = std::log(a.rel_error / b.rel_error) / std::log(double(b.cells) / a.cells);
  }
  // cantilever: clamp the first two node columns of a 4 x 1 strip; count near-zero eigenvalues
  {
    const int n = 4;
    const meshes::SurfaceMesh strip = shell::testing::flat_patch(n, 1, r.length, r.width);
    const shell::ShellModel model(strip, strip_options(r, 3));
    const Eigen::MatrixXd K(model.tangent(strip.x));
    std::vector<int> free;
    for (int i = 0; i < strip.num_nodes(); ++i)
      if (strip.x(i, 0) > 0.5 * r.length / n + 1e-12)
        for (int c = 0; c < 3; ++c) free.push_back(3 * i + c);
    Eigen::MatrixXd Kf(free.size(), free.size());
    for (std::size_t a = 0; a < free.size(); ++a)
      for (std::size_t b = 0; b < free.size(); ++b) Kf(a, b) = K(free[a], free[b]);
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Kf).eigenvalues();
    r.cantilever_cells = n;
    r.cantilever_free_dofs = static_cast<int>(free.size());
    r.cantilever_zero_modes = static_cast<int>((ev.array().abs() < 1e-10 * ev.cwiseAbs().maxCoeff()).count());
    r.cantilever_expected_fold_lines = n - 1;  // interior edge columns x = const (the last column is free)
  }
  return r;
}

void print_bending_table(const BendingResult& r, std::ostream& os) {
  os << "cylindrical bending of a strip L = " << r.length << ", W = " << r.width << ", h = " << r.thickness
     << ", kappa = " << r.kappa << " (neo-Hookean E = " << r.E << ", 3 layers)\n"
     << "  cells  elements   nodes   energy        exact(model)  linear(Eh^3k^2/18)  rel.error   membrane share\n";
  for (const auto& w : r.rows)
    os << std::setw(7) << w.cells << std::setw(10) << w.elements << std::setw(8) << w.nodes << "   " << std::scientific
       << std::setprecision(5) << w.energy << "   " << w.energy_model << "   " << w.energy_linear << "        "
       << std::setprecision(3) << w.rel_error << "   " << w.membrane_fraction << std::defaultfloat << "\n";
  os << "  observed order (two finest meshes, error ~ (1/cells)^q): " << std::setprecision(3) << r.observed_order << "\n"
     << "cantilever (clamped flat strip, " << r.cantilever_cells << " x 1 cells, " << r.cantilever_free_dofs
     << " free dofs): " << r.cantilever_zero_modes << " zero-energy modes of the tangent (a bending-stiff\n"
     << "  discretisation has none; folds along the " << r.cantilever_expected_fold_lines
     << " interior rows of element edges are among them: C0 elements carry no bending across edges)\n";
}

std::string bending_json(const BendingResult& r) {
  nlohmann::json j{{"length", r.length},
                   {"width", r.width},
                   {"thickness", r.thickness},
                   {"kappa", r.kappa},
                   {"E", r.E},
                   {"observed_order", r.observed_order},
                   {"cantilever_zero_modes", r.cantilever_zero_modes},
                   {"cantilever_free_dofs", r.cantilever_free_dofs},
                   {"cantilever_expected_fold_lines", r.cantilever_expected_fold_lines}};
  for (const auto& w : r.rows)
    j["meshes"].push_back({{"cells", w.cells},
                           {"elements", w.elements},
                           {"nodes", w.nodes},
                           {"energy", w.energy},
                           {"energy_model", w.energy_model},
                           {"energy_linear", w.energy_linear},
                           {"rel_error", w.rel_error},
                           {"membrane_fraction", w.membrane_fraction},
                           {"seconds", w.seconds}});
  return j.dump(2);
}

void write_bending_outputs(const BendingResult& r, const std::string& dir, bool plot) {
  namespace fs = std::filesystem;
  write_atomic((fs::path(dir) / "bending.csv").string(), [&](std::ostream& os) {
    os << "cells,elements,nodes,energy,energy_model,energy_linear,rel_error,membrane_fraction,seconds\n"
       << std::setprecision(12);
    for (const auto& w : r.rows)
      os << w.cells << ',' << w.elements << ',' << w.nodes << ',' << w.energy << ',' << w.energy_model << ','
         << w.energy_linear << ',' << w.rel_error << ',' << w.membrane_fraction << ',' << w.seconds << '\n';
  });
  write_atomic((fs::path(dir) / "bending.json").string(), bending_json(r) + "\n");
  if (plot) run_plot("plot_bending.py", "'" + dir + "'");
}

}  // namespace capsflow::verification
