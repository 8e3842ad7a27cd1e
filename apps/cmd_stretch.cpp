// capsflow stretch — the optical-tweezers stretching test of a red cell (Dao et al. 2003, Mills et
// al. 2004), static, by the shell library, in physical units. The Evans-Fung biconcave disc (eq. 74,
// radius R0) is the stress-free reference; Skalak (or neo-Hookean) shell on C1 Loop subdivision
// elements (the 6-node element, --element p2, has fold modes at the stress-free flaccid state and
// stalls at a few pN), the enclosed volume kept (the pressure an unknown); two opposite forces +-F
// along x, each spread over the nodes of a contact patch (the surface nodes within d_c/2 of the end
// of the diameter, shares proportional to their lumped areas: a uniform traction); load-controlled
// Newton with the consistent tangent in adaptive increments; six support dofs on the symmetry axes
// remove the rigid motions. Prints, at every load, the axial diameter (x extent of the surface
// nodes) and the transverse diameter (the larger of their y and z extents: the y extent here).
//   capsflow stretch                                      # Gs = 5.3 uN/m, R0 = 3.91 um, 0..200 pN in 8 steps
//   capsflow stretch --refine 2 --C 1000 --json           # one JSON object on stdout
//   capsflow stretch --force-max-pN 150 --steps 6 --out out/stretch   # CSV, JSON, VTK under out/stretch
// Sample run (refine 3, 1026 nodes, ~13 s): 25 pN -> axial 8.90 um, transverse 7.18 um; 200 pN ->
// 14.06 um, 5.25 um. Inputs in um, pN, uN/m, J; converted once (common/units.hpp) to lengths / R0,
// forces / (Gs R0), bending modulus / (Gs R0^2), and back at output. Bending comes from the shell
// thickness h = 3 sqrt(f kappa) (S11, Gs = f E h; --bending thickness, the default), or from the
// direct Kirchhoff-Love bending energy (B1) of modulus kappa on a pure membrane (--bending direct,
// subdivision element, --bending-poisson nu_b); --membrane drops it.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/command.hpp"
#include "apps/option_checks.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/units.hpp"
#include "meshes/vtk.hpp"
#include "verification/rbc_stretch/stretch.hpp"

namespace capsflow::app {
namespace {

struct StretchArgs {
  units::CellScales scales;  // R0 = 3.91 um, Gs = 5.3 uN/m
  double C = 100, kappa_J = 2e-19, bending_poisson = 0.5, force_max_pN = 200, patch_um = 2.0, rtol = 1e-8;
  int steps = 8, refine = 3;
  std::string element = "subdivision", law = "skalak", bending = "thickness", out;
  bool json = false, membrane = false, free_volume = false, verbose = false;
};

// "thickness", "direct", or "none" with --membrane (a pure membrane whichever --bending says).
std::string bending_kind(const StretchArgs& a) { return a.membrane ? "none" : a.bending; }

void set_bending(const StretchArgs& a, verification::StretchOptions& o) {
  if (a.bending != "thickness" && a.bending != "direct")
    throw Error("--bending: expected thickness or direct, got '" + a.bending + "'");
  if (a.bending == "direct" && o.element != verification::StretchElement::Subdivision)
    throw Error("--bending direct: needs --element subdivision (the 6-node element is C0)");
  o.kappa = a.scales.energy_from_J(a.kappa_J);
  o.layers = a.membrane ? 1 : 3;
  o.direct = bending_kind(a) == "direct";
  o.bending_poisson = a.bending_poisson;
  if (!o.direct && verification::stretch_thickness(o) >= 0.5)
    throw Error("--kappa-J: the bending modulus gives a shell thickness of " + std::to_string(verification::stretch_thickness(o)) +
                " R0 (>= 0.5 R0): not a thin shell");
}

verification::StretchOptions options(const StretchArgs& a) {
  units::check_scales(a.scales);
  verification::StretchOptions o;
  o.element = verification::parse_stretch_element(a.element);
  if (a.law != "skalak" && a.law != "neo-hookean") throw Error("--law: expected skalak or neo-hookean, got '" + a.law + "'");
  o.law = a.law;
  o.refine = a.refine;
  o.C = a.C;
  set_bending(a, o);
  if (!(a.patch_um < 2 * a.scales.R0_um)) throw Error("--patch-um: the contact patch must be smaller than the cell diameter");
  o.patch_radius = a.scales.length_from_um(0.5 * a.patch_um);
  for (int k = 1; k <= a.steps; ++k) o.forces.push_back(a.scales.force_from_pN(a.force_max_pN * k / a.steps));
  o.keep_volume = !a.free_volume;
  o.rtol = a.rtol;
  return o;
}

nlohmann::json result_json(const StretchArgs& a, const verification::StretchResult& r) {
  const units::CellScales& s = a.scales;
  nlohmann::json j, forces = nlohmann::json::array(), axial = forces, transverse = forces, thick = forces, its = forces,
                 hist = forces, up = forces, um = forces, react = forces, press = forces;
  for (const auto& p : r.points) {
    forces.push_back(s.force_to_pN(p.force));
    axial.push_back(s.length_to_um(p.axial));
    transverse.push_back(s.length_to_um(p.transverse));
    thick.push_back(s.length_to_um(p.thickness));
    up.push_back(s.length_to_um(p.u_plus));
    um.push_back(s.length_to_um(p.u_minus));
    react.push_back(p.reaction);
    press.push_back(p.pressure * s.Gs_uN_per_m / s.R0_um);  // Gs / R0 in uN/m / um = Pa
    its.push_back(p.iterations);
    hist.push_back(p.history);
  }
  j["forces_pN"] = forces, j["axial_um"] = axial, j["transverse_um"] = transverse, j["thickness_um"] = thick;
  j["end_displacement_plus_um"] = up, j["end_displacement_minus_um"] = um, j["reaction_over_force"] = react;
  j["pressure_Pa"] = press, j["newton_iterations"] = its, j["newton_history"] = hist;
  const bool direct = bending_kind(a) == "direct";
  const nlohmann::json h = direct ? nlohmann::json() : nlohmann::json(r.thickness);  // null: no thickness
  j["parameters"] = {{"radius_um", s.R0_um}, {"Gs_uN_per_m", s.Gs_uN_per_m}, {"C", a.C}, {"law", a.law},
                     {"kappa_J", a.membrane ? 0.0 : a.kappa_J}, {"membrane", a.membrane},
                     {"bending", bending_kind(a)}, {"bending_poisson", direct ? nlohmann::json(a.bending_poisson) : nlohmann::json()},
                     {"thickness_over_R0", h}, {"force_max_pN", a.force_max_pN}, {"steps", a.steps},
                     {"patch_um", a.patch_um}, {"patch_nodes", r.patch_nodes},
                     {"patch_area_um2", r.patch_area * s.R0_um * s.R0_um}, {"element", a.element}, {"refine", a.refine},
                     {"elements", r.elements}, {"nodes", r.nodes}, {"keep_volume", !a.free_volume},
                     {"volume_um3", r.V0 * std::pow(s.R0_um, 3)}, {"force_scale_pN", s.force_scale_pN()},
                     {"rtol", a.rtol}, {"reference", "Evans-Fung biconcave disc (eq. 74), stress-free"}};
  j["converged"] = r.converged();
  j["wall_seconds"] = r.seconds;
  return j;
}

std::string bending_label(const nlohmann::json& p) {
  std::ostringstream s;
  s << std::setprecision(4);
  if (p["bending"] == "direct") s << "direct bending, nu_b = " << p["bending_poisson"].get<double>();
  else s << "h = " << p["thickness_over_R0"].get<double>() << " R0";
  return s.str();
}

void print_table(const nlohmann::json& j, std::ostream& os) {
  const auto& p = j["parameters"];
  std::ostringstream head;
  head << std::setprecision(4) << "red cell: R0 = " << p["radius_um"].get<double>() << " um, Gs = " << p["Gs_uN_per_m"].get<double>()
       << " uN/m, " << p["law"].get<std::string>() << " C = " << p["C"].get<double>() << ", kappa = " << p["kappa_J"].get<double>()
       << " J (" << bending_label(p) << "), " << p["element"].get<std::string>() << " refine "
       << p["refine"] << " (" << p["nodes"] << " nodes), patch " << p["patch_nodes"] << " nodes\n";
  os << head.str();
  os << "  F [pN]   axial [um]  transverse [um]  thickness [um]  Newton\n" << std::fixed;
  for (std::size_t k = 0; k < j["forces_pN"].size(); ++k)
    os << std::setw(8) << std::setprecision(2) << j["forces_pN"][k].get<double>() << std::setw(12) << std::setprecision(4)
       << j["axial_um"][k].get<double>() << std::setw(14) << j["transverse_um"][k].get<double>() << std::setw(16)
       << j["thickness_um"][k].get<double>() << std::setw(8) << j["newton_iterations"][k].get<int>() << "\n";
  os << std::defaultfloat << "wall time " << std::setprecision(3) << j["wall_seconds"].get<double>() << " s\n";
}

void write_outputs(const std::string& dir, const nlohmann::json& j, const verification::StretchResult& r, double R0) {
  namespace fs = std::filesystem;
  write_atomic((fs::path(dir) / "stretch.json").string(), j.dump(1) + "\n");
  write_atomic((fs::path(dir) / "stretch.csv").string(), [&](std::ostream& os) {
    os << "force_pN,axial_um,transverse_um,thickness_um,newton_iterations\n" << std::setprecision(12);
    for (std::size_t k = 0; k < j["forces_pN"].size(); ++k)
      os << j["forces_pN"][k].get<double>() << ',' << j["axial_um"][k].get<double>() << ','
         << j["transverse_um"][k].get<double>() << ',' << j["thickness_um"][k].get<double>() << ','
         << j["newton_iterations"][k].get<int>() << '\n';
  });
  meshes::SurfaceMesh m = r.final_shape;
  m.x *= R0;  // um
  meshes::write_vtu((fs::path(dir) / "stretch_final.vtu").string(), m);
}

void run(const StretchArgs& a) {
  verification::StretchOptions o = options(a);
  if (a.verbose) o.log = &std::cerr;
  const verification::StretchResult r = verification::run_stretch(o);
  const nlohmann::json j = result_json(a, r);
  if (!a.out.empty()) write_outputs(a.out, j, r, a.scales.R0_um);
  if (a.json) std::cout << j.dump() << "\n";
  else print_table(j, std::cout);
  if (!r.converged()) {
    const auto& last = r.points.back();
    throw Error("stretch: Newton stalled beyond " + std::to_string(a.scales.force_to_pN(last.force)) +
                " pN, the last load reached (the outputs stop there): " + last.message);
  }
}

const RegisterCommand reg("stretch", "optical-tweezers stretching of a red cell, in physical units", [](CLI::App& sub) {
  auto a = std::make_shared<StretchArgs>();
  sub.add_option("--radius-um", a->scales.R0_um, "cell radius R0 [um]")->check(option_checks::positive())->capture_default_str();
  sub.add_option("--Gs-uN-per-m", a->scales.Gs_uN_per_m, "membrane shear modulus Gs [uN/m]")
      ->check(option_checks::positive())->capture_default_str();
  sub.add_option("--C", a->C, "Skalak's C (area dilation modulus (1 + 2C) Gs)")
      ->check(option_checks::range(0, 1e6))->capture_default_str();
  sub.add_option("--kappa-J", a->kappa_J, "bending modulus [J] (sets the shell thickness, S11, or the direct bending's modulus)")
      ->check(option_checks::positive())->capture_default_str();
  sub.add_option("--bending", a->bending, "thickness (the 3D law through a shell of thickness h(kappa)) | direct (a membrane "
                 "plus the Kirchhoff-Love bending energy of modulus kappa; subdivision only)")->capture_default_str();
  sub.add_option("--bending-poisson", a->bending_poisson, "direct bending: the bending Poisson ratio nu_b (1/2: the thick "
                 "shell's small-strain bending, 1: the mean curvature only)")
      ->check(option_checks::range(0, 1))->capture_default_str();
  sub.add_option("--force-max-pN", a->force_max_pN, "largest force on each bead [pN]")->check(option_checks::positive())->capture_default_str();
  sub.add_option("--steps", a->steps, "equal load steps from 0 to the largest force")->check(CLI::Range(1, 1000))->capture_default_str();
  sub.add_option("--refine", a->refine, "octahedral sphere refinements (8 * 4^refine elements)")->check(CLI::Range(1, 6))->capture_default_str();
  sub.add_option("--element", a->element, "subdivision (Loop patches, control points = the nodes) | p2 (6-node triangles)")->capture_default_str();
  sub.add_option("--law", a->law, "skalak | neo-hookean")->capture_default_str();
  sub.add_option("--patch-um", a->patch_um, "contact patch diameter d_c [um] (nodes within d_c/2 of each end)")
      ->check(option_checks::positive())->capture_default_str();
  sub.add_option("--rtol", a->rtol, "Newton tolerance (relative residual)")->check(option_checks::range(0, 1, true, true))->capture_default_str();
  sub.add_option("--out", a->out, "output directory (stretch.csv, stretch.json, stretch_final.vtu)");
  sub.add_flag("--membrane", a->membrane, "membrane only (no bending)");
  sub.add_flag("--free-volume", a->free_volume, "do not keep the enclosed volume");
  sub.add_flag("--json", a->json, "print one JSON object on stdout");
  sub.add_flag("-v,--verbose", a->verbose, "print the Newton iterations (stderr)");
  sub.callback([a] { run(*a); });
});

}  // namespace
}  // namespace capsflow::app
