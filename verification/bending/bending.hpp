#pragma once
// Bending response of the C0 6-node Kirchhoff-Love element, measured against closed forms:
//  1. cylindrical bending: a flat strip mapped onto a cylinder of curvature kappa (nodes placed
//     exactly); strain energy vs the exact energy of the layered model, E = L W sum_s w_s W(1 - xi3_s kappa)
//     (plane strain in the width), and vs the linear plate value E h^3 kappa^2 / 18 per area (neo-Hookean);
//  2. the clamped strip (cantilever): C0 elements carry no bending across element edges, so fold lines
//     along straight rows of edges are zero-energy mechanisms; counted from the tangent's spectrum.
#include <iosfwd>
#include <string>
#include <vector>

namespace capsflow::verification {

struct BendingRow {
  int cells = 0, elements = 0, nodes = 0;
  double energy = 0, energy_model = 0, energy_linear = 0;
  double rel_error = 0;           // vs energy_model
  double membrane_fraction = 0;   // share of the energy from mid-surface stretching (1 layer)
  double seconds = 0;
};

struct BendingResult {
  double length = 1, width = 0.25, thickness = 0.01, kappa = 1, E = 6;
  std::vector<BendingRow> rows;
  double observed_order = 0;  // of rel_error, two finest meshes
  // cantilever: zero-energy modes of the clamped flat strip (out of its dofs)
  int cantilever_cells = 0, cantilever_free_dofs = 0, cantilever_zero_modes = 0;
  int cantilever_expected_fold_lines = 0;
};

BendingResult run_bending(const std::vector<int>& cells, std::ostream* log = nullptr);
void print_bending_table(const BendingResult& r, std::ostream& os);
std::string bending_json(const BendingResult& r);
void write_bending_outputs(const BendingResult& r, const std::string& dir, bool plot = true);

}  // namespace capsflow::verification
