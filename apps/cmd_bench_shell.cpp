// capsflow bench shell — run time of the shell kernels on one mesh: internal-force evaluation,
// tangent assembly, CHOLMOD factorisation + solve (median of repeats, per thread count).
//
//   capsflow bench shell                          # 5120-element icosahedral sphere, 1 and 2 threads
//   capsflow bench shell --elements 2048 --repeats 20 --threads 1 --json
//   capsflow bench shell --quadrature-study         # how the triangle rule was chosen
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

#include <Eigen/CholmodSupport>

#include "shell/cholmod_options.hpp"
#include <nlohmann/json.hpp>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "apps/command.hpp"
#include "apps/option_checks.hpp"
#include "common/error.hpp"
#include "common/timer.hpp"
#include "meshes/sphere.hpp"
#include "shell/enclosed_volume.hpp"
#include "shell/shell_model.hpp"
#include "shell/static_solver.hpp"
#include "shell/tests/test_support.hpp"

namespace capsflow::app {
namespace {

struct Args {
  int elements = 5120, repeats = 10, quadrature = 2, layers = 3;
  std::vector<int> threads = {1, 2};
  bool json = false, quadrature_study = false;
};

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

void run(const Args& a) {
  if (a.quadrature_study) return quadrature_study(a);
  const meshes::SurfaceMesh mesh = meshes::make_sphere_with_elements(a.elements);
  shell::ShellOptions so;
  so.material = shell::MooneyRivlin::neo_hookean(1.0 / (0.1 * 0.02));
  so.quadrature_degree = a.quadrature;
  so.thickness_points = a.layers;
  const shell::ShellModel model(mesh, so);
  const meshes::Points x = shell::testing::random_deformation(mesh.x, 0.1, 1);
  nlohmann::json out;
  out["elements"] = mesh.num_elements();
  out["nodes"] = mesh.num_nodes();
  out["dofs"] = model.num_dofs();
  out["quadrature_points"] = model.points_per_element();
  out["layers"] = a.layers;
  if (!a.json)
    std::cout << "shell kernels on " << mesh.num_elements() << " elements / " << mesh.num_nodes() << " nodes ("
              << model.points_per_element() << " quadrature points x " << a.layers << " layers), median of "
              << a.repeats << "\n  threads   force [ms]   tangent [ms]   factorise+solve [ms]   nnz(K)\n";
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
    shell::SparseMatrix K = model.tangent(mesh.x * 1.2);
    std::vector<char> fixed(model.num_dofs(), 0);
    for (int d : shell::rigid_body_dofs(mesh.x)) fixed[d] = 1;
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
  sub.callback([a] { run(*a); });
});

}  // namespace
}  // namespace capsflow::app
