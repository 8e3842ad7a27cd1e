#include "coupling/bodies/body.hpp"

#include <cmath>

#include "coupling/binary_io.hpp"
#include "coupling/bodies/element_family.hpp"
#include "meshes/checks.hpp"
#include "meshes/gmsh_io.hpp"
#include "meshes/shapes.hpp"
#include "shell/material.hpp"

namespace capsflow::coupling {

bool direct_bending(const ShellSpec& s) {
  return s.bending == "direct" || (s.bending == "auto" && s.element == "subdivision" && s.bending_modulus > 0);
}

double body_thickness(const ShellSpec& s) {
  return !direct_bending(s) && s.bending_modulus > 0 ? 3.0 * std::sqrt(s.bending_modulus) : s.thickness;
}

meshes::SurfaceMesh body_mesh(const Scene& s, int b) {
  const BodySpec& c = s.body(b);
  meshes::SurfaceMesh m;
  if (!c.mesh_file.empty()) {
    m = meshes::read_msh(c.mesh_file);
    meshes::check_mesh(m);
    if (c.theta0 != 0) meshes::rotate_about_y(m, c.theta0);
  } else {
    meshes::ShapeSpec spec;
    spec.shape = meshes::parse_shape(c.shape);
    spec.ratio = c.ratio;
    spec.base = meshes::parse_sphere_base(c.base);
    spec.refine = c.refine;
    spec.theta0 = c.theta0;
    m = meshes::make_shape(spec);
  }
  if (c.radius != 1.0) m.x *= c.radius;
  const Vec3 p = s.center(b);
  m.x.rowwise() += Eigen::RowVector3d(p[0], p[1], p[2]);  // (the box centre by default; walls at z = -+lz/2)
  return m;
}

shell::ShellOptions body_shell_options(const ShellSpec& s) {
  shell::ShellOptions o;
  o.thickness = body_thickness(s);
  o.thickness_points = s.layers;
  const double E = 1.0 / (s.G * o.thickness);  // G = mu gammadot a / (E h), eq. (72)
  if (direct_bending(s)) {  // a pure membrane plus the direct term (B1), K_b in units of E h a^2 = a^2 / G
    o.thickness_points = 1;
    o.bending_modulus = s.bending_modulus / s.G;
    o.bending_poisson = s.bending_poisson;
    o.spontaneous_curvature = s.spontaneous_curvature;  // in 1/a, the run's length unit
  }
  shell::LawParams p;  // the law's own parameters (others have no effect: the scene warns of them)
  for (const shell::LawParameter& q : shell::law_info(s.law.name).params)
    if (s.law.params.count(q.key)) p[q.key] = s.law.params.at(q.key);
  o.material = shell::make_material(s.law.name, E, p);
  return o;
}

Body::Body(const Scene& s, int index) : index_(index), spec_(s.body(index)), mesh_(body_mesh(s, index)) { build(s); }

Body::Body(const Scene& s, int index, const meshes::SurfaceMesh& mesh) : index_(index), spec_(s.body(index)), mesh_(mesh) {
  build(s);
}

void Body::build(const Scene& s) {
  const shell::ShellOptions opt = body_shell_options(spec_.shell);
  BodyStructure b = element_family(spec_.shell.element).make(spec_, mesh_, opt);
  structure_ = std::move(b.structure);
  markers0_ = std::move(b.markers0);
  surface_ = std::move(b.surface);
  Gs_ = shell::shear_modulus_factor(opt.material) / spec_.shell.G;  // Gs = factor x E h, E h = 1 / G
  diag_ = std::make_unique<CapsuleDiagnostics>(surface_);
  neighbours_.assign(std::size_t(surface_.num_elements()), {});
  for (const meshes::Edge& e : meshes::build_topology(surface_).edges)
    if (e.elems.size() == 2) {
      neighbours_[std::size_t(e.elems[0])].push_back(e.elems[1]);
      neighbours_[std::size_t(e.elems[1])].push_back(e.elems[0]);
    }
  if (s.time.volume_correction) vcorr_ = std::make_unique<VolumeCorrection>(surface_);  // V0 = the initial volume
}

Points Body::surface_positions(const Points& X) const {
  Points P;
  structure_->surface_positions(X, P);
  return P;
}

void Body::compression(const Points& X, double& t_min, double& fraction) const {
  std::vector<Structure::ElementTension> ten;
  t_min = fraction = NAN;
  if (!structure_->element_tensions(X, ten) || ten.empty()) return;
  double a_tot = 0, a_comp = 0;
  t_min = INFINITY;
  for (const auto& t : ten) {
    t_min = std::min(t_min, t.t2 / Gs_);
    a_tot += t.area;
    if (t.t2 < -0.05 * Gs_) a_comp += t.area;
  }
  fraction = a_tot > 0 ? a_comp / a_tot : NAN;
}

double Body::tension_noise(const Points& X) const {
  std::vector<Structure::ElementTension> ten;
  if (!structure_->element_tensions(X, ten) || ten.size() != neighbours_.size() || ten.empty()) return NAN;
  double dev2 = 0, s2 = 0;
  for (std::size_t e = 0; e < ten.size(); ++e) {
    const double s = ten[e].t1 + ten[e].t2;
    s2 += s * s;
    if (neighbours_[e].empty()) continue;
    double m = 0;
    for (const int n : neighbours_[e]) m += ten[std::size_t(n)].t1 + ten[std::size_t(n)].t2;
    m /= double(neighbours_[e].size());
    dev2 += (s - m) * (s - m);
  }
  // an unstrained membrane (rms tension below 1e-3 Gs: the rest state's round-off) has no noise to speak of
  return std::sqrt(s2 / double(ten.size())) > 1e-3 * Gs_ ? std::sqrt(dev2 / s2) : 0.0;
}

double Body::correct_volume(Points& X) {
  const double e = vcorr_->apply(X);
  volume_corrected_ += e;
  return e;
}

std::string Body::save() const {
  const PhaseTracker::State& p = phase_.state();
  ByteWriter w;
  w(p.started)(p.theta_started)(p.alpha0)(p.theta0)(p.alpha)(p.theta)(volume_corrected_);
  const AxisTracker::State& a = axis_.state();
  w(a.started)(a.n[0])(a.n[1])(a.n[2])(a.angle);
  return w.bytes();
}

void Body::load(const std::string& bytes, const std::string& name) {
  PhaseTracker::State p;
  ByteReader r(bytes, name);
  r(p.started)(p.theta_started)(p.alpha0)(p.theta0)(p.alpha)(p.theta)(volume_corrected_);
  AxisTracker::State a;  // (absent from checkpoints of runs without axis tracking: it starts again)
  const std::string more = r.rest();
  if (!more.empty()) {
    ByteReader ra(more, name);
    ra(a.started)(a.n[0])(a.n[1])(a.n[2])(a.angle);
    ra.expect_end();
  }
  phase_ = PhaseTracker(p);
  axis_ = AxisTracker(a);
}

}  // namespace capsflow::coupling
