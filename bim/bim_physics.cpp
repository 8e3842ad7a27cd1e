#include "bim/bim_physics.hpp"

#include <cmath>
#include <functional>
#include <iterator>
#include <sstream>

#include "bim/flat_membrane.hpp"
#include "coupling/bodies/placement.hpp"
#include "bim/surface_density.hpp"
#include "common/error.hpp"
#include "meshes/triangle_quadrature.hpp"

namespace capsflow::bim {

namespace {

using coupling::Points;

// z0 of u_inf: the mean of the bodies' reference heights.
double shear_origin(const coupling::BodySet& bodies) {
  double z = 0;
  for (int b = 0; b < bodies.size(); ++b) z += bodies[b].diagnostics().reference_centroid().z();
  return z / bodies.size();
}

// u_inf + the single layers of all bodies' load densities, mu = 1.
class BimModel : public coupling::VelocityModel {
public:
  BimModel(coupling::BodySet& bodies, const BimOptions& o) : bodies_(bodies), z0_(shear_origin(bodies)) {
    for (int b = 0; b < bodies.size(); ++b) {
      layers_.push_back(std::make_unique<SingleLayer>(bodies[b].surface(), o.quadrature));
      density_.push_back(std::make_unique<SurfaceDensity>(bodies[b].surface()));
    }
    X_.resize(std::size_t(bodies.size()));
    f_ = F_ = X_;
  }
  void velocity(const Points& X, double, Points& U) override {
    const int nb = bodies_.size();
    if (nb == 1) {
      bodies_[0].structure().force(X, F_[0]);
      to_density(0, X);
      layers_[0]->velocity(X, f_[0], 1.0, U);
    } else {
      U.resize(X.rows(), 3);
      for (int b = 0; b < nb; ++b) {  // each body's load and its own layer at its nodes
        X_[std::size_t(b)] = bodies_.block(X, b);
        bodies_[b].structure().force(X_[std::size_t(b)], F_[std::size_t(b)]);
        to_density(b, X_[std::size_t(b)]);
        layers_[std::size_t(b)]->velocity(X_[std::size_t(b)], f_[std::size_t(b)], 1.0, Ub_);
        bodies_.set_block(U, b, Ub_);
      }
      for (int c = 0; c < nb; ++c) {  // body c's layer at every other body's nodes
        Points targets(X.rows() - X_[std::size_t(c)].rows(), 3);
        for (int b = 0, row = 0; b < nb; ++b)
          if (b != c) targets.middleRows(row, X_[std::size_t(b)].rows()) = X_[std::size_t(b)], row += int(X_[std::size_t(b)].rows());
        layers_[std::size_t(c)]->velocity_at(X_[std::size_t(c)], f_[std::size_t(c)], 1.0, targets, Ub_);
        for (int b = 0, row = 0; b < nb; ++b)
          if (b != c) {
            const Eigen::Index n = X_[std::size_t(b)].rows();
            U.middleRows(bodies_.offset(b), n) += Ub_.middleRows(row, n);
            row += int(n);
          }
      }
    }
    U.col(0).array() += X.col(2).array() - z0_;
    ++evaluations_;
  }
  long evaluations() const override { return evaluations_; }
  double z0() const { return z0_; }

private:
  // The density of body b's loads: lumped for the flat membrane's P1 loads, the consistent mass
  // matrix for the shell's P2 loads (bim/flat_membrane.hpp, bim/surface_density.hpp).
  void to_density(int b, const Points& X) {
    const Points& F = F_[std::size_t(b)];
    Points& f = f_[std::size_t(b)];
    if (auto* flat = dynamic_cast<FlatMembrane*>(&bodies_[b].structure())) {
      const std::vector<double> A = flat->lumped_area(X);
      f.resize(F.rows(), 3);
      for (Eigen::Index i = 0; i < F.rows(); ++i) f.row(i) = F.row(i) / A[std::size_t(i)];
    } else {
      density_[std::size_t(b)]->density(X, F, f);
    }
  }
  coupling::BodySet& bodies_;
  double z0_;
  std::vector<std::unique_ptr<SingleLayer>> layers_;
  std::vector<std::unique_ptr<SurfaceDensity>> density_;
  std::vector<Points> X_, F_, f_;
  Points Ub_;
  long evaluations_ = 0;
};

class BimPhysics : public coupling::Physics {
public:
  BimPhysics(coupling::BodySet& bodies, const BimOptions& o) : opt_(o), bodies_(bodies.size()), model_(bodies, o) {}
  coupling::VelocityModel& model() override { return model_; }
  double background_speed() const override { return 0; }
  double length_scale() const override { return 10.0; }  // (2 x the speed of u_inf at 5a: the exploding-step scale)
  void describe(nlohmann::json& j) const override {
    j["solver"] = "boundary integral (single layer, lambda = 1, unbounded shear)";
    j["membrane"] = opt_.membrane;
    j["quadrature"] = {{"far_degree", meshes::triangle_rule(opt_.quadrature.far_degree).degree},
                       {"duffy_points", opt_.quadrature.duffy_points},
                       {"near_factor", opt_.quadrature.near_factor}};
    j["shear_origin_z"] = model_.z0();
  }
  std::string header() const override {
    return "unbounded shear, boundary integrals" + (bodies_ > 1 ? ", " + std::to_string(bodies_) + " bodies" : std::string());
  }

private:
  BimOptions opt_;
  int bodies_;
  BimModel model_;
};

}  // namespace

void check_bim_scene(const coupling::Scene& s, const BimOptions& o) {
  if (std::abs(s.flow.lambda - 1.0) > 1e-12)
    throw Error(s.source + ": flow.lambda = " + std::to_string(s.flow.lambda) +
                ": the boundary-integral solver has the single layer only (viscosity ratio 1)");
  if (o.membrane != "shell" && o.membrane != "flat") throw Error("--membrane: expected shell or flat, got '" + o.membrane + "'");
  for (int i = 0; i < s.num_bodies(); ++i) {
    const coupling::BodySpec& b = s.body(i);
    const std::string key = s.num_bodies() > 1 ? "capsule[" + std::to_string(i) + "].shell." : "shell.";
    if (b.shell.element != "p2") throw Error(s.source + ": " + key + "element: the boundary-integral solver needs \"p2\"");
    if (o.membrane == "flat") {
      if (b.shell.law.name != "neo-hookean") throw Error(s.source + ": --membrane flat is neo-Hookean only (" + key + "law)");
    } else if (b.shell.force != "nodal") {
      throw Error(s.source + ": " + key + "force = \"" + b.shell.force +
                  "\": the boundary-integral solver needs the nodal forces -dE/dx (\"nodal\")");
    }
  }
}

void use_flat_membranes(const coupling::Scene& s, coupling::BodySet& bodies, const BimOptions& o) {
  if (o.membrane != "flat") return;
  for (int b = 0; b < bodies.size(); ++b)  // the independent membrane: 2D neo-Hookean, Es = E h = 1 / G (72)
    bodies[b].replace_structure(std::make_unique<FlatMembrane>(bodies[b].surface(), 1.0 / s.body(b).shell.G));
}

std::unique_ptr<coupling::Physics> make_bim_physics(const coupling::Scene& s, coupling::BodySet& bodies, const BimOptions& o) {
  check_bim_scene(s, o);
  std::vector<meshes::SurfaceMesh> surfaces;  // no box: overlaps only
  for (int b = 0; b < bodies.size(); ++b) surfaces.push_back(bodies[b].mesh());
  coupling::Box unbounded;
  unbounded.bounded = false;
  coupling::check_placement(surfaces, unbounded, s.source);
  use_flat_membranes(s, bodies, o);
  return std::make_unique<BimPhysics>(bodies, o);
}

nlohmann::json run_bim(coupling::Scene scene, const coupling::RunOptions& ro, const BimOptions& o, double dt) {
  check_bim_scene(scene, o);
  if (!(dt > 0) || !std::isfinite(dt)) throw Error("--dt must be positive");
  scene.time.integrator = "rk2";  // explicit at a fixed step
  scene.time.adaptive = false;
  scene.time.dt = dt;
  scene.time.vtk_every = 0;
  scene.checks.compression = true;
  for (auto it = scene.origin.begin(); it != scene.origin.end();)  // [time] is the run's own but for these
    it = it->first.rfind("time.", 0) == 0 && it->first != "time.t_end" && it->first != "time.output_every" ? scene.origin.erase(it)
                                                                                                             : std::next(it);
  scene.time.stress = true;  // every body's stresslet and the suspension's viscosity at every output
  coupling::RunOptions r = ro;
  std::ostringstream id;
  id << "bim membrane=" << o.membrane << " far=" << o.quadrature.far_degree << " duffy=" << o.quadrature.duffy_points
     << " near=" << o.quadrature.near_factor;
  r.identity = id.str();
  const auto physics = [&](const coupling::Scene& s, coupling::BodySet& b, const coupling::RunContext&) {
    return make_bim_physics(s, b, o);
  };
  return coupling::Simulation(scene, r, physics).run();
}

}  // namespace capsflow::bim
