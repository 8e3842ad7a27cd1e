#include "shell/subdivision_shell.hpp"

#include <cmath>
#include <numeric>

#include "common/error.hpp"
#include "shell/parallel.hpp"

namespace capsflow::shell {

namespace {

template <class F>
auto with_law(const Material& m, F&& f) {
  return std::visit([&](const auto& law) { return f(law); }, m);
}

std::vector<std::vector<int>> patch_nodes(const meshes::LoopSurface& s) {
  std::vector<std::vector<int>> n;
  for (const auto& p : s.patches()) n.push_back(p.nodes);
  return n;
}

// Basis tables of patch k at the rule's points (regular patches share `regular`, precomputed).
std::vector<PatchTable> tables(const meshes::LoopSurface& s, int k, const meshes::TriangleRule& rule,
                               const std::vector<PatchTable>& regular) {
  if (s.patch(k).valence == 6 && rule.points.size() == regular.size()) return regular;
  std::vector<PatchTable> t;
  for (const auto& q : rule.points) t.push_back(s.eval(k, q.xi1, q.xi2));
  return t;
}

std::vector<PatchTable> regular_tables(const meshes::TriangleRule& rule) {
  std::vector<PatchTable> t;
  for (const auto& q : rule.points) t.push_back(meshes::regular_patch_basis(q.xi1, q.xi2));
  return t;
}

// Control points of patch e as an N x 3 matrix (N = 12: regular, fixed size).
template <int N>
PatchNodesN<N> gather_nodes(const Points& x, const std::vector<int>& n) {
  PatchNodesN<N> X(n.size(), 3);
  for (std::size_t a = 0; a < n.size(); ++a) X.row(a) = x.row(n[a]);
  return X;
}

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0, -a(2), a(1), a(2), 0, -a(0), -a(1), a(0), 0;
  return m;
}

}  // namespace

SubdivisionShell::SubdivisionShell(const meshes::ControlMesh& control, const ShellOptions& options,
                                   std::vector<int> triangles, int ev_levels)
    : control_(control),
      opt_(options),
      rule_(meshes::triangle_rule(options.quadrature_degree)),
      ev_levels_(ev_levels),
      surface_(control, std::move(triangles)),
      assembly_(patch_nodes(surface_), control.num_vertices()) {
  if (!(opt_.thickness > 0)) throw Error("shell thickness must be positive, got " + std::to_string(opt_.thickness));
  if (opt_.thickness_points != 1 && opt_.thickness_points != 3 && opt_.thickness_points != 5)
    throw Error("thickness_points must be 1, 3 or 5, got " + std::to_string(opt_.thickness_points));
  if (!(opt_.bending_modulus >= 0) || !std::isfinite(opt_.bending_modulus))
    throw Error("bending modulus must be finite and >= 0, got " + std::to_string(opt_.bending_modulus));
  if (!(opt_.bending_poisson >= 0 && opt_.bending_poisson <= 1))
    throw Error("bending Poisson ratio must be in [0, 1], got " + std::to_string(opt_.bending_poisson));
  if (opt_.spontaneous_curvature && !std::isfinite(*opt_.spontaneous_curvature))
    throw Error("spontaneous curvature must be finite, got " + std::to_string(*opt_.spontaneous_curvature));
  if (surface_.num_patches() == 0) throw Error(control_.source, 0, "control mesh has no triangles");
  const std::vector<ThicknessPoint> thick =
      opt_.thickness_points == 1 ? std::vector<ThicknessPoint>{{0.0, opt_.thickness}}
                                 : simpson_rule(opt_.thickness, opt_.thickness_points);
  const int ne = num_elements();
  regular_ = regular_tables(rule_);
  refs_.reserve(ne);
  for (int e = 0; e < ne; ++e) {
    const std::vector<PatchTable>* basis = &regular_;
    const meshes::TriangleRule rule = element_rule(e, rule_);
    if (surface_.patch(e).valence != 6) {
      irregular_.push_back(std::make_unique<std::vector<PatchTable>>(tables(surface_, e, rule, regular_)));
      basis = irregular_.back().get();
    }
    refs_.push_back(make_patch_ref(nodes(control_.x, e), *basis, rule, thick,
                                   BendingLaw{opt_.bending_modulus, opt_.bending_poisson, opt_.spontaneous_curvature}));
    for (const RefPoint& r : refs_.back().points)
      if (!(r.w_j > 0) || !std::isfinite(r.w_j))
        throw Error(control_.source, 0,
                    "limit surface of control triangle " + std::to_string(surface_.patch(e).triangle) +
                        " is degenerate in the reference configuration");
  }
  fe_.resize(ne);
  ee_.resize(ne);
}

meshes::TriangleRule SubdivisionShell::element_rule(int e, const meshes::TriangleRule& base) const {
  return surface_.patch(e).valence == 6 ? base : meshes::irregular_patch_rule(base, ev_levels_);
}

PatchNodes SubdivisionShell::nodes(const Points& x, int e) const {
  const auto& n = surface_.patch(e).nodes;
  PatchNodes X(n.size(), 3);
  for (std::size_t a = 0; a < n.size(); ++a) X.row(a) = x.row(n[a]);
  return X;
}

double SubdivisionShell::energy(const Points& x) const {
  const int ne = num_elements();
  with_law(opt_.material, [&](const auto& law) {
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
    for (int e = 0; e < ne; ++e) {
      const auto& n = element_nodes(e);
      ee_[e] = n.size() == 12 ? patch_energy<12>(gather_nodes<12>(x, n), refs_[e], law)
                              : patch_energy(nodes(x, e), refs_[e], law);
    }
    return 0;
  });
  return std::accumulate(ee_.begin(), ee_.end(), 0.0);
}

double SubdivisionShell::internal_force(const Points& x, Points& f) const {
  const int ne = num_elements();
  with_law(opt_.material, [&](const auto& law) {
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
    for (int e = 0; e < ne; ++e) {
      const auto& n = element_nodes(e);
      if (n.size() == 12) {
        PatchNodesN<12> F;
        ee_[e] = patch_force<12>(gather_nodes<12>(x, n), refs_[e], law, F);
        fe_[e] = F;
      } else {
        ee_[e] = patch_force(nodes(x, e), refs_[e], law, fe_[e]);
      }
    }
    return 0;
  });
  assembly_.gather(fe_, f);
  return std::accumulate(ee_.begin(), ee_.end(), 0.0);
}

const SparseMatrix& SubdivisionShell::tangent(const Points& x, Points* f, double* energy) const {
  const int ne = num_elements();
  Ke_.resize(ne);
  with_law(opt_.material, [&](const auto& law) {
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
    for (int e = 0; e < ne; ++e) {
      const auto& n = element_nodes(e);
      if (n.size() == 12) {
        PatchNodesN<12> F;
        patch_tangent<12>(gather_nodes<12>(x, n), refs_[e], law, Ke_[e], &F, &ee_[e]);
        fe_[e] = F;
      } else {
        patch_tangent(nodes(x, e), refs_[e], law, Ke_[e], &fe_[e], &ee_[e]);
      }
    }
    return 0;
  });
  assembly_.assemble(Ke_, K_);
  if (f) assembly_.gather(fe_, *f);
  if (energy) *energy = std::accumulate(ee_.begin(), ee_.end(), 0.0);
  return K_;
}

std::unique_ptr<VolumeFunctional> SubdivisionShell::make_volume() const {
  return std::make_unique<SubdivisionVolume>(*this);
}

std::vector<Resultants<double>> SubdivisionShell::element_resultants(const Points& x, int e) const {
  std::vector<Resultants<double>> out;
  const PatchNodes X = nodes(x, e);
  with_law(opt_.material, [&](const auto& law) {
    for (std::size_t k = 0; k < refs_[e].points.size(); ++k) {
      const MidSurface<double> s = mid_surface_from_q<double>(patch_q((*refs_[e].basis)[k], X));
      out.push_back(point_resultants(s, refs_[e].points[k], law, closure_eta(s, refs_[e].points[k])));
    }
    return 0;
  });
  return out;
}

Eigen::VectorXd SubdivisionShell::basis_integrals() const {
  Eigen::VectorXd I = Eigen::VectorXd::Zero(num_nodes());
  for (int e = 0; e < num_elements(); ++e)
    for (std::size_t k = 0; k < refs_[e].points.size(); ++k)
      for (std::size_t a = 0; a < element_nodes(e).size(); ++a)
        I(element_nodes(e)[a]) += refs_[e].points[k].w_j * (*refs_[e].basis)[k](0, a);
  return I;
}

// ---- enclosed volume ----

SubdivisionVolume::SubdivisionVolume(const SubdivisionShell& shell, int degree)
    : shell_(shell),
      rule_(meshes::triangle_rule(degree)),
      irregular_rule_(meshes::irregular_patch_rule(rule_, shell.ev_levels())),
      assembly_(shell.assembly()) {
  const int ne = shell.num_elements();
  const std::vector<PatchTable> regular = regular_tables(rule_);
  basis_.reserve(ne);
  for (int e = 0; e < ne; ++e) {
    rules_.push_back(shell.surface().patch(e).valence == 6 ? &rule_ : &irregular_rule_);
    basis_.push_back(tables(shell.surface(), e, *rules_.back(), regular));
  }
  ge_.resize(ne);
  ve_.resize(ne);
  ae_.resize(ne);
}

namespace {
// Element volume (1/3) int x . (a1 x a2) and optionally its gradient G (n x 3):
// d[x . v] = dx . v + da1 . (a2 x x) + da2 . (x x a1).
double element_volume(const PatchNodes& X, const std::vector<PatchTable>& basis, const meshes::TriangleRule& rule,
                      PatchNodes* G) {
  double vol = 0;
  if (G) G->setZero(X.rows(), 3);
  for (std::size_t k = 0; k < rule.points.size(); ++k) {
    const PatchTable& b = basis[k];
    const Eigen::Matrix<double, 3, 3> D = b.topRows<3>() * X;  // rows: x, a1, a2
    const Eigen::Vector3d x = D.row(0), a1 = D.row(1), a2 = D.row(2);
    const double w = rule.points[k].w / 3.0;
    const Eigen::Vector3d v = a1.cross(a2);
    vol += w * x.dot(v);
    if (G) {
      const Eigen::Vector3d g1 = a2.cross(x), g2 = x.cross(a1);
      for (Eigen::Index I = 0; I < X.rows(); ++I)
        G->row(I) += (w * (b(0, I) * v + b(1, I) * g1 + b(2, I) * g2)).transpose();
    }
  }
  return vol;
}

// Element area int |a1 x a2| and optionally its gradient G (n x 3): with n = v / |v|,
// d|v| = da1 . (a2 x n) + da2 . (n x a1).
double element_area(const PatchNodes& X, const std::vector<PatchTable>& basis, const meshes::TriangleRule& rule,
                    PatchNodes* G) {
  double area = 0;
  if (G) G->setZero(X.rows(), 3);
  for (std::size_t k = 0; k < rule.points.size(); ++k) {
    const PatchTable& b = basis[k];
    const Eigen::Matrix<double, 2, 3> D = b.middleRows<2>(1) * X;  // rows: a1, a2
    const Eigen::Vector3d a1 = D.row(0), a2 = D.row(1), v = a1.cross(a2);
    const double j = v.norm(), w = rule.points[k].w;
    area += w * j;
    if (G && j > 0) {
      const Eigen::Vector3d n = v / j, g1 = a2.cross(n), g2 = n.cross(a1);
      for (Eigen::Index I = 0; I < X.rows(); ++I) G->row(I) += (w * (b(1, I) * g1 + b(2, I) * g2)).transpose();
    }
  }
  return area;
}
}  // namespace

double SubdivisionVolume::area(const Points& x, Points* g) const {
  const int ne = shell_.num_elements();
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
  for (int e = 0; e < ne; ++e) ae_[e] = element_area(shell_.nodes(x, e), basis_[e], *rules_[e], g ? &ge_[e] : nullptr);
  if (g) assembly_.gather(ge_, *g);
  return std::accumulate(ae_.begin(), ae_.end(), 0.0);
}

double SubdivisionVolume::volume(const Points& x) const {
  const int ne = shell_.num_elements();
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
  for (int e = 0; e < ne; ++e) ve_[e] = element_volume(shell_.nodes(x, e), basis_[e], *rules_[e], nullptr);
  return std::accumulate(ve_.begin(), ve_.end(), 0.0);
}

double SubdivisionVolume::gradient(const Points& x, Points& g) const {
  const int ne = shell_.num_elements();
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
  for (int e = 0; e < ne; ++e) ve_[e] = element_volume(shell_.nodes(x, e), basis_[e], *rules_[e], &ge_[e]);
  assembly_.gather(ge_, g);
  return std::accumulate(ve_.begin(), ve_.end(), 0.0);
}

const SparseMatrix& SubdivisionVolume::hessian(const Points& x) const {
  const int ne = shell_.num_elements();
  He_.resize(ne);
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
  for (int e = 0; e < ne; ++e) {
    const PatchNodes X = shell_.nodes(x, e);
    const Eigen::Index n = X.rows();
    Eigen::MatrixXd& H = He_[e];
    H.setZero(3 * n, 3 * n);
    const meshes::TriangleRule& rule = *rules_[e];
    for (std::size_t k = 0; k < rule.points.size(); ++k) {
      const PatchTable& b = basis_[e][k];
      const Eigen::Matrix<double, 3, 3> D = b.topRows<3>() * X;
      const Eigen::Matrix3d Cx = cross_matrix(D.row(0).transpose()), C1 = cross_matrix(D.row(1).transpose()),
                            C2 = cross_matrix(D.row(2).transpose());
      const double w = rule.points[k].w / 3.0;
      for (Eigen::Index I = 0; I < n; ++I)
        for (Eigen::Index J = 0; J < n; ++J) {
          const double N = b(0, I), N1 = b(1, I), N2 = b(2, I), M = b(0, J), M1 = b(1, J), M2 = b(2, J);
          H.block<3, 3>(3 * I, 3 * J) +=
              w * ((N1 * M - N * M1) * C2 + (N * M2 - N2 * M) * C1 + (N2 * M1 - N1 * M2) * Cx);
        }
    }
  }
  assembly_.assemble(He_, H_);
  return H_;
}

}  // namespace capsflow::shell
