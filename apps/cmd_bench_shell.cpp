// capsflow bench shell — run time of the shell kernels on one mesh: internal-force evaluation,
// tangent assembly, CHOLMOD factorisation + solve (median of repeats, per thread count).
//
//   capsflow bench shell                          # 5120-element icosahedral sphere, 1 and 2 threads
//   capsflow bench shell --elements 2048 --repeats 20 --threads 1 --json
//   capsflow bench shell --quadrature-study         # how the triangle rule was chosen
//   capsflow bench shell --element subdivision --elements 20480   # Loop patches (control triangles)
//   capsflow bench shell --element subdivision --quadrature-study # rule and extraordinary-vertex levels
//   capsflow bench shell --element-study            # both families: inflation error vs force/tangent cost
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

#include <Eigen/CholmodSupport>
#include <Eigen/Eigenvalues>

#include "shell/cholmod_options.hpp"
#include <nlohmann/json.hpp>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "apps/command.hpp"
#include "apps/option_checks.hpp"
#include "common/error.hpp"
#include "common/timer.hpp"
#include "meshes/control_mesh.hpp"
#include "meshes/sphere.hpp"
#include "shell/enclosed_volume.hpp"
#include "shell/shell_model.hpp"
#include "shell/static_solver.hpp"
#include "shell/subdivision_shell.hpp"
#include "shell/tests/test_support.hpp"
#include "verification/bending/bending.hpp"
#include "verification/bending/subdivision_bending.hpp"
#include "verification/inflation/inflation.hpp"

namespace capsflow::app {
namespace {

struct Args {
  int elements = 5120, repeats = 10, quadrature = 2, layers = 3;
  std::vector<int> threads = {1, 2};
  bool json = false, quadrature_study = false, element_study = false;
  std::string element = "p2";
};

// The Loop control mesh with `elements` triangles on the sphere generator's vertices, control
// points chosen so that the limit surface passes through them.
meshes::ControlMesh sphere_control(int elements) {
  meshes::ControlMesh c = meshes::control_mesh_from(meshes::make_sphere_with_elements(elements), false);
  c.x = meshes::interpolating_control_points(c, c.x);
  return c;
}

std::unique_ptr<shell::ShellBody> make_body(const std::string& element, int elements, const shell::ShellOptions& so,
                                            int ev_levels = 4) {
  if (element == "p2") return std::make_unique<shell::ShellModel>(meshes::make_sphere_with_elements(elements), so);
  if (element == "subdivision")
    return std::make_unique<shell::SubdivisionShell>(sphere_control(elements), so, std::vector<int>{}, ev_levels);
  throw Error("--element: expected p2 or subdivision, got '" + element + "'");
}

// Energy of a fixed smooth deformation of the unit sphere on octahedral meshes, for several
// triangle rules, against a degree-8 rule on a 32768-element mesh: how much the rule matters
// next to the geometric discretisation error, and what it costs.
meshes::Points smooth_deformation(const meshes::Points& X) {
  meshes::Points x = X;
  for (int i = 0; i < X.rows(); ++i) {
    const double a = X(i, 0), b = X(i, 1), c = X(i, 2);
    x(i, 0) = 1.3 * a + 0.2 * b * c;
    x(i, 1) = 0.8 * b + 0.1 * a * a;
    x(i, 2) = c + 0.15 * std::sin(2 * a);
  }
  return x;
}

void quadrature_study(const Args& a) {
  auto model = [](const meshes::SurfaceMesh& m, int degree) {
    shell::ShellOptions o;
    o.quadrature_degree = degree;
    o.material = shell::MooneyRivlin::neo_hookean(6.0);
    return shell::ShellModel(m, o);
  };
  const meshes::SurfaceMesh fine = meshes::make_sphere(meshes::SphereBase::Octahedron, 6);
  const double Eref = model(fine, 8).energy(smooth_deformation(fine.x));
  const std::vector<int> degrees = {1, 2, 4, 5, 6};
  nlohmann::json out;
  if (!a.json) {
    std::cout << "relative energy error of a smooth deformation (reference: degree 8 on " << fine.num_elements()
              << " elements) and force time [ms], per triangle rule degree\n  elements";
    for (int d : degrees) std::cout << "      deg " << d << " (pts " << meshes::triangle_rule(d).points.size() << ")";
    std::cout << "\n";
  }
  for (int K = 2; K <= 5; ++K) {
    const meshes::SurfaceMesh mesh = meshes::make_sphere(meshes::SphereBase::Octahedron, K);
    const meshes::Points x = smooth_deformation(mesh.x);
    if (!a.json) std::cout << "  " << std::setw(8) << mesh.num_elements();
    for (int d : degrees) {
      const shell::ShellModel m = model(mesh, d);
      meshes::Points f;
      const double err = std::abs(m.energy(x) - Eref) / Eref;
      const double t = median_seconds(a.repeats, [&] { m.internal_force(x, f); });
      out["rows"].push_back({{"elements", mesh.num_elements()}, {"degree", d}, {"rel_error", err}, {"force_ms", 1e3 * t}});
      if (!a.json) std::cout << "   " << std::scientific << std::setprecision(2) << err << " " << std::fixed << std::setw(6) << 1e3 * t;
    }
    if (!a.json) std::cout << std::defaultfloat << "\n";
  }
  if (a.json) std::cout << out.dump(2) << "\n";
}

// Subdivision: energy of a fixed smooth deformation for several triangle rules and numbers of levels
// of the composite rule at extraordinary vertices, against degree 10 with 10 levels on the same
// control mesh (the quadrature error alone), force time, and zero-energy modes of the reference
// sphere on 320 triangles (6 = only the rigid motions).
void subdivision_quadrature_study(const Args& a) {
  auto options = [](int degree) {
    shell::ShellOptions o;
    o.quadrature_degree = degree;
    o.material = shell::MooneyRivlin::neo_hookean(6.0);
    return o;
  };
  const std::vector<std::pair<int, int>> rules = {{1, 4}, {2, 0}, {2, 2}, {2, 4}, {2, 6}, {4, 4}, {6, 4}};
  nlohmann::json out;
  if (!a.json) {
    std::cout << "Loop subdivision: relative energy error of a smooth deformation (reference: degree 10, 10 levels\n"
              << "at extraordinary vertices, same mesh) and force time [ms], per (degree, levels)\n  triangles";
    for (auto [d, l] : rules) std::cout << "     (" << d << "," << l << ") pts " << meshes::triangle_rule(d).points.size();
    std::cout << "\n";
  }
  for (int elements : {512, 2048, 8192}) {
    const meshes::ControlMesh c = sphere_control(elements);
    const meshes::Points x = smooth_deformation(c.x);
    const double Eref = shell::SubdivisionShell(c, options(10), {}, 10).energy(x);
    if (!a.json) std::cout << "  " << std::setw(9) << elements;
    for (auto [d, l] : rules) {
      const shell::SubdivisionShell m(c, options(d), {}, l);
      meshes::Points f;
      const double err = std::abs(m.energy(x) - Eref) / Eref;
      const double t = median_seconds(a.repeats, [&] { m.internal_force(x, f); });
      out["rows"].push_back({{"triangles", elements}, {"degree", d}, {"ev_levels", l}, {"rel_error", err}, {"force_ms", 1e3 * t}});
      if (!a.json) std::cout << "   " << std::scientific << std::setprecision(2) << err << " " << std::fixed << std::setw(6) << std::setprecision(1) << 1e3 * t;
    }
    if (!a.json) std::cout << std::defaultfloat << "\n";
  }
  const meshes::ControlMesh c = sphere_control(320);
  if (!a.json) std::cout << "  zero-energy modes of the reference sphere (320 triangles, " << 3 * c.num_vertices() << " dofs):";
  for (int d : {1, 2}) {
    const Eigen::MatrixXd K(shell::SubdivisionShell(c, options(d)).tangent(c.x));
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues();
    const long zero = (ev.array().abs() < 1e-8 * ev.cwiseAbs().maxCoeff()).count();
    out["zero_modes"].push_back({{"degree", d}, {"modes", zero}});
    if (!a.json) std::cout << " degree " << d << ": " << zero;
  }
  if (!a.json) std::cout << "\n";
  if (a.json) std::cout << out.dump(2) << "\n";
}

// Both families on the octahedral spheres: discretisation error of the inflation (prescribed
// radius, Mooney-Rivlin, gamma in (1, 5]: the error against the exact response of the layered
// model) and the cost of a force and of a tangent (1 thread), so that cost can be read at equal error.
void element_study(const Args& a) {
#ifdef _OPENMP
  omp_set_num_threads(1);
#endif
  nlohmann::json out;
  if (!a.json)
    std::cout << "inflation error (prescribed radius, MR, discretisation error) and kernel cost, 1 thread, median of "
              << a.repeats << "\n  element        elements   unknowns   disc. error   force [ms]   tangent [ms]\n";
  for (const std::string element : {"p2", "subdivision"}) {
    const std::vector<int> sizes = element == "p2" ? std::vector<int>{128, 512, 2048, 8192}
                                                   : std::vector<int>{512, 2048, 8192, 32768};
    for (int n : sizes) {
      verification::InflationOptions io;
      io.element = verification::parse_element_family(element);
      io.meshes = {n};
      io.steps = 8;
      const double err = verification::run_inflation(io).meshes[0].max_disc_error;
      shell::ShellOptions so;
      so.material = io.material;
      const auto body = make_body(element, n, so);
      const meshes::Points x = 1.5 * body->reference_positions();
      meshes::Points f;
      const double tf = median_seconds(a.repeats, [&] { body->internal_force(x, f); });
      const double tk = median_seconds(std::max(1, a.repeats / 2), [&] { body->tangent(x); });
      out["rows"].push_back({{"element", element}, {"elements", n}, {"unknowns", body->num_dofs()},
                             {"disc_error", err}, {"force_ms", 1e3 * tf}, {"tangent_ms", 1e3 * tk}});
      if (!a.json)
        std::cout << "  " << std::left << std::setw(12) << element << std::right << std::setw(10) << n << std::setw(11)
                  << body->num_dofs() << "   " << std::scientific << std::setprecision(3) << err << std::fixed
                  << std::setprecision(2) << std::setw(13) << 1e3 * tf << std::setw(15) << 1e3 * tk << "\n";
    }
  }
  // bending-dominated: cylindrical bending of a strip (energy error; force time on the strip)
  if (!a.json)
    std::cout << "cylindrical bending (energy error against the layered model) and force cost, 1 thread\n"
              << "  element        cells      unknowns   rel. error    force [ms]\n";
  const verification::BendingResult pb = verification::run_bending({8, 16, 32, 64, 128});
  const verification::SubdivisionBendingResult sb = verification::run_subdivision_bending({4, 8, 16, 32}, {});
  const verification::BendingResult dims;
  for (const auto& w : pb.rows) {
    const meshes::SurfaceMesh strip = shell::testing::flat_patch(w.cells, std::max(1, w.cells / 4), dims.length, dims.width);
    shell::ShellOptions so;
    so.thickness = dims.thickness;
    so.material = shell::MooneyRivlin::neo_hookean(dims.E);
    const shell::ShellModel m(strip, so);
    meshes::Points f;
    const double tf = median_seconds(a.repeats, [&] { m.internal_force(1.01 * strip.x, f); });
    out["bending"].push_back({{"element", "p2"}, {"cells", w.cells}, {"unknowns", m.num_dofs()}, {"rel_error", w.rel_error},
                              {"force_ms", 1e3 * tf}});
    if (!a.json)
      std::cout << "  p2          " << std::setw(7) << w.cells << std::setw(14) << m.num_dofs() << "   " << std::scientific
                << std::setprecision(3) << w.rel_error << std::fixed << std::setprecision(3) << std::setw(13) << 1e3 * tf << "\n";
  }
  for (const auto& w : sb.cylinder) {
    const meshes::ControlGrid g = meshes::make_control_grid(w.cells, std::max(1, w.cells / 4), sb.length, sb.width);
    shell::ShellOptions so;
    so.thickness = sb.thickness;
    so.material = shell::MooneyRivlin::neo_hookean(sb.E);
    const shell::SubdivisionShell m(g.mesh, so, g.physical);
    meshes::Points f;
    const double tf = median_seconds(a.repeats, [&] { m.internal_force(1.01 * g.mesh.x, f); });
    out["bending"].push_back({{"element", "subdivision"}, {"cells", w.cells}, {"unknowns", m.num_dofs()},
                              {"rel_error", w.rel_error}, {"force_ms", 1e3 * tf}});
    if (!a.json)
      std::cout << "  subdivision " << std::setw(7) << w.cells << std::setw(14) << m.num_dofs() << "   " << std::scientific
                << std::setprecision(3) << w.rel_error << std::fixed << std::setprecision(3) << std::setw(13) << 1e3 * tf << "\n";
  }
  if (a.json) std::cout << out.dump(2) << "\n";
}

void run(const Args& a) {
  if (a.element_study) return element_study(a);
  if (a.quadrature_study) return a.element == "subdivision" ? subdivision_quadrature_study(a) : quadrature_study(a);
  shell::ShellOptions so;
  so.material = shell::MooneyRivlin::neo_hookean(1.0 / (0.1 * 0.02));
  so.quadrature_degree = a.quadrature;
  so.thickness_points = a.layers;
  const auto body = make_body(a.element, a.elements, so);
  const shell::ShellBody& model = *body;
  const meshes::Points X0 = model.reference_positions();
  const meshes::Points x = shell::testing::random_deformation(X0, 0.1, 1);
  const int points = a.element == "p2" ? static_cast<const shell::ShellModel&>(model).points_per_element()
                                       : static_cast<const shell::SubdivisionShell&>(model).points_per_element();
  nlohmann::json out;
  out["element"] = a.element;
  out["elements"] = a.elements;
  out["nodes"] = model.num_nodes();
  out["dofs"] = model.num_dofs();
  out["quadrature_points"] = points;
  out["layers"] = a.layers;
  if (!a.json)
    std::cout << "shell kernels (" << a.element << ") on " << a.elements << " elements / " << model.num_nodes()
              << " nodes (" << points << " quadrature points x " << a.layers << " layers), median of " << a.repeats
              << "\n  threads   force [ms]   tangent [ms]   factorise+solve [ms]   nnz(K)\n";
  for (int t : a.threads) {
#ifdef _OPENMP
    omp_set_num_threads(t);
#else
    if (t != 1) continue;
#endif
    meshes::Points f;
    const double tf = median_seconds(a.repeats, [&] { model.internal_force(x, f); });
    const double tk = median_seconds(std::max(1, a.repeats / 2), [&] { model.tangent(x); });
    // SPD system of the static solver: tangent with the 3-2-1 rigid-body dofs eliminated
    shell::SparseMatrix K = model.tangent(X0 * 1.2);
    std::vector<char> fixed(model.num_dofs(), 0);
    for (int d : shell::rigid_body_dofs(X0)) fixed[d] = 1;
    for (int c = 0; c < K.outerSize(); ++c)
      for (shell::SparseMatrix::InnerIterator it(K, c); it; ++it)
        if (fixed[it.row()] || fixed[c]) it.valueRef() = it.row() == c ? 1.0 : 0.0;
    Eigen::CholmodSupernodalLLT<shell::SparseMatrix, Eigen::Lower> llt;
    shell::configure_cholmod(llt.cholmod());
    llt.analyzePattern(K);
    const Eigen::VectorXd b = Eigen::VectorXd::Ones(model.num_dofs());
    Eigen::VectorXd sol;
    const double ts = median_seconds(std::max(1, a.repeats / 2), [&] {
      llt.factorize(K);
      sol = llt.solve(b);
    });
    if (llt.info() != Eigen::Success) throw Error("bench shell: CHOLMOD factorisation failed");
    out["runs"].push_back({{"threads", t},
                           {"force_ms", 1e3 * tf},
                           {"tangent_ms", 1e3 * tk},
                           {"factorise_solve_ms", 1e3 * ts},
                           {"nnz", K.nonZeros()}});
    if (!a.json)
      std::cout << std::fixed << std::setprecision(2) << "  " << std::setw(7) << t << "  " << std::setw(11) << 1e3 * tf
                << "  " << std::setw(13) << 1e3 * tk << "  " << std::setw(21) << 1e3 * ts << "   " << K.nonZeros()
                << "\n";
  }
  if (a.json) std::cout << out.dump(2) << "\n";
}

const RegisterCommand reg("bench shell", "time force, tangent and CHOLMOD solve of the shell", [](CLI::App& sub) {
  auto a = std::make_shared<Args>();
  sub.add_option("--elements", a->elements, "sphere mesh size (8*4^K or 20*4^K)")->check(CLI::Range(8, 100000000))->capture_default_str();
  sub.add_option("--repeats", a->repeats, "repeats per measurement (median reported)")->check(CLI::Range(1, 100000))->capture_default_str();
  sub.add_option("--threads", a->threads, "OpenMP thread counts")->check(CLI::Range(1, 256))->delimiter(',')->capture_default_str();
  sub.add_option("--quadrature", a->quadrature, "triangle rule degree")->check(CLI::Range(1, 20))->capture_default_str();
  sub.add_option("--layers", a->layers, "through-thickness points (1, 3, 5)")->check(CLI::IsMember({1, 3, 5}))->capture_default_str();
  sub.add_flag("--json", a->json, "print one JSON object");
  sub.add_flag("--quadrature-study", a->quadrature_study, "energy error and cost per triangle rule degree");
  sub.add_option("--element", a->element, "p2 | subdivision (--elements counts control triangles)")->capture_default_str();
  sub.add_flag("--element-study", a->element_study, "both families: inflation error against force/tangent cost");
  sub.callback([a] { run(*a); });
});

}  // namespace
}  // namespace capsflow::app
