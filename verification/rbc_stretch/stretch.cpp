#include "verification/rbc_stretch/stretch.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/timer.hpp"
#include "meshes/control_mesh.hpp"
#include "meshes/shapes.hpp"
#include "shell/material.hpp"
#include "shell/shell_model.hpp"
#include "shell/subdivision_shell.hpp"

namespace capsflow::verification {

using shell::Points;

StretchElement parse_stretch_element(const std::string& s) {
  if (s == "p2") return StretchElement::P2;
  if (s == "subdivision") return StretchElement::Subdivision;
  throw Error("--element: expected p2 or subdivision, got '" + s + "'");
}

std::string to_string(StretchElement e) { return e == StretchElement::P2 ? "p2" : "subdivision"; }

double stretch_thickness(const StretchOptions& o) {
  const double f = shell::law_info(o.law).shear_modulus;  // Gs = f E h
  return 3.0 * std::sqrt(f * o.kappa);                      // (S11): kappa = E h^3 / 9 = h^2 Gs / (9 f)
}

double shell_thickness(const StretchOptions& o) { return o.direct ? 1.0 : stretch_thickness(o); }

bool StretchResult::converged() const {
  return points.size() == options.forces.size() + 1 && std::all_of(points.begin(), points.end(), [](const StretchPoint& p) {
           return p.converged;
         });
}

meshes::SurfaceMesh stretch_reference_mesh(int refine) {
  meshes::ShapeSpec spec;
  spec.shape = meshes::Shape::Biconcave;
  spec.base = meshes::SphereBase::Octahedron;  // nodes on the three axes; mirror symmetric in x, y, z
  spec.refine = refine;
  meshes::SurfaceMesh m = meshes::make_shape(spec);
  m.x /= meshes::biconcave_radius();  // eq. (74) with R = 1: the cell radius is the length unit
  return m;
}

namespace {

int nearest_node(const Points& P, const Eigen::RowVector3d& q) {
  int best = 0;
  for (int i = 1; i < P.rows(); ++i)
    if ((P.row(i) - q).squaredNorm() < (P.row(best) - q).squaredNorm()) best = i;
  return best;
}

// Lumped nodal areas: a third of each linear sub-triangle of the 6-node elements (vertex/mid nodes).
Eigen::VectorXd nodal_areas(const meshes::SurfaceMesh& m, const Points& P) {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(P.rows());
  for (const meshes::Tri6& e : m.elems)
    for (const auto& t : {std::array<int, 3>{e[0], e[3], e[5]}, {e[3], e[1], e[4]}, {e[5], e[4], e[2]}, {e[3], e[4], e[5]}}) {
      const double A = 0.5 * (P.row(t[1]) - P.row(t[0])).cross(P.row(t[2]) - P.row(t[0])).norm();
      for (int i : t) a(i) += A / 3.0;
    }
  return a;
}

shell::ShellOptions shell_options(const StretchOptions& o) {
  shell::ShellOptions so;
  so.thickness = shell_thickness(o);
  so.thickness_points = o.direct ? 1 : o.layers;
  if (o.direct) so.bending_modulus = o.kappa, so.bending_poisson = o.bending_poisson;  // energies in Gs R0^2
  shell::LawParams p;
  if (o.law == "skalak") p["c11"] = o.C;
  so.material = shell::make_material(o.law, 1.0 / (shell::law_info(o.law).shear_modulus * so.thickness), p);  // Gs = 1
  return so;
}

}  // namespace

StretchCell::StretchCell(const StretchOptions& o) : o_(o), mesh_(stretch_reference_mesh(o.refine)) {
  const shell::ShellOptions so = shell_options(o);
  if (o.element == StretchElement::P2) {
    body_ = std::make_unique<shell::ShellModel>(mesh_, so);
  } else {  // control points = the 6-node mesh's nodes, interpolated by the limit surface
    meshes::ControlMesh c = meshes::control_mesh_from(mesh_, true);
    L_ = meshes::limit_point_matrix(c);
    c.x = meshes::interpolating_control_points(c, mesh_.x);
    body_ = std::make_unique<shell::SubdivisionShell>(c, so);
  }
  x_ = body_->reference_positions();
  volume_ = body_->make_volume();
  V0_ = volume_->volume(x_);
  // Supports: y, z of the two loaded ends, x and z of the end of the y diameter: the six rigid
  // motions and nothing else (the load and the mesh are symmetric, these dofs stay put).
  const Points P = surface(x_);
  end_plus_ = nearest_node(P, {1, 0, 0});
  end_minus_ = nearest_node(P, {-1, 0, 0});
  const int side = nearest_node(P, {0, 1, 0});
  fixed_ = {3 * end_plus_ + 1, 3 * end_plus_ + 2, 3 * end_minus_ + 1, 3 * end_minus_ + 2, 3 * side, 3 * side + 2};
  solver_ = std::make_unique<shell::StaticSolver>(*body_, fixed_);
  build_load();
}

StretchCell::~StretchCell() = default;

Points StretchCell::surface(const Points& x) const {
  if (o_.element == StretchElement::P2) return x;
  return L_ * x;
}

// Unit total force +-e_x on each patch (the nodes within patch_radius of an end), shared in
// proportion to the lumped nodal areas (a uniform traction); on control points by L^T (virtual work).
void StretchCell::build_load() {
  const Points P = surface(body_->reference_positions());
  const Eigen::VectorXd a = nodal_areas(mesh_, P);
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(P.rows(), 3);
  for (int sgn : {1, -1}) {
    const Eigen::RowVector3d end = P.row(sgn > 0 ? end_plus_ : end_minus_);
    double area = 0;
    int count = 0;
    for (int i = 0; i < P.rows(); ++i)
      if ((P.row(i) - end).norm() <= o_.patch_radius) area += a(i), ++count;
    for (int i = 0; i < P.rows(); ++i)
      if ((P.row(i) - end).norm() <= o_.patch_radius) u(i, 0) = sgn * a(i) / area;
    patch_nodes_ = count;
    patch_area_ = area;
  }
  if (patch_nodes_ < 1) throw Error("--patch-um: the contact patch holds no node");
  unit_ = o_.element == StretchElement::P2 ? u : Eigen::MatrixXd(L_.transpose() * u);
}

shell::NewtonReport StretchCell::newton(double force) {
  F_ = force * unit_;
  shell::StaticLoad load;
  load.control = o_.keep_volume ? shell::LoadControl::Volume : shell::LoadControl::None;
  load.volume = V0_;
  load.pressure = pressure_;
  load.dead = &F_;
  shell::NewtonOptions n;
  n.rtol = o_.rtol;
  n.max_iterations = o_.max_iterations;
  n.log = o_.log;
  const shell::NewtonReport r = solver_->solve(x_, load, n);
  if (r.converged) pressure_ = load.pressure;
  return r;
}

// From the current equilibrium at force_ to `force` in adaptive increments: an increment that
// converged in few iterations is doubled for the next, a failed one is halved (the state restored).
StretchPoint StretchCell::solve(double force) {
  int halvings = 0, solves = 0;
  shell::NewtonReport r;
  r.converged = force == force_;  // the current equilibrium (at first the stress-free rest state)
  if (!(dF_ > 0)) dF_ = o_.first_increment;
  while (force_ < force) {
    const double target = std::min(force_ + dF_, force);
    const Points x0 = x_;
    const double p0 = pressure_;
    r = newton(target);
    ++solves;
    if (r.converged) {
      force_ = target;
      if (r.iterations <= o_.easy_iterations) dF_ *= 2;
      continue;
    }
    x_ = x0, pressure_ = p0;
    dF_ /= 2;
    if (++halvings > o_.max_halvings) break;
  }
  StretchPoint p = measure(force_);
  p.converged = force_ == force && r.converged;
  p.iterations = r.iterations;
  p.history = r.history;
  p.halvings = halvings;
  p.solves = solves;
  p.message = p.converged ? "" : r.message;
  return p;
}

StretchPoint StretchCell::measure(double force) const {
  StretchPoint p;
  p.force = force;
  const Points P = surface(x_), P0 = surface(body_->reference_positions());
  const Eigen::RowVector3d lo = P.colwise().minCoeff(), hi = P.colwise().maxCoeff();
  p.axial = hi(0) - lo(0);
  p.thickness = hi(2) - lo(2);
  p.transverse = std::max(hi(1) - lo(1), p.thickness);
  p.u_plus = P(end_plus_, 0) - P0(end_plus_, 0);
  p.u_minus = P0(end_minus_, 0) - P(end_minus_, 0);
  Points f, g;
  body_->internal_force(x_, f);
  p.volume = volume_->gradient(x_, g);
  p.pressure = o_.keep_volume ? pressure_ : 0.0;
  const Points R = f - p.pressure * g - force * unit_;  // the support reactions are -R at the fixed dofs
  for (int d : fixed_) p.reaction = std::max(p.reaction, std::abs(R(d / 3, d % 3)));
  if (force > 0) p.reaction /= force;
  p.converged = true;
  return p;
}

meshes::SurfaceMesh StretchCell::shape() const {
  meshes::SurfaceMesh m = mesh_;
  m.x = surface(x_);
  return m;
}

StretchResult run_stretch(const StretchOptions& o) {
  Timer timer;
  StretchResult res;
  res.options = o;
  StretchCell cell(o);
  res.thickness = shell_thickness(o);
  res.E = 1.0 / (shell::law_info(o.law).shear_modulus * res.thickness);
  res.V0 = cell.volume0();
  res.nodes = cell.body().num_nodes();
  res.elements = stretch_reference_mesh(o.refine).num_elements();
  res.patch_nodes = cell.patch_nodes();
  res.patch_area = cell.patch_area();
  res.points.push_back(cell.solve(0.0));
  for (double F : o.forces) {
    res.points.push_back(cell.solve(F));
    if (!res.points.back().converged) break;
  }
  res.final_shape = cell.shape();
  res.seconds = timer.seconds();
  return res;
}

}  // namespace capsflow::verification
