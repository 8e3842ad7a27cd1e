#include "coupling/run/ib_physics.hpp"

#include "coupling/bodies/placement.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common/atomic_write.hpp"
#include "common/comm.hpp"
#include "common/profile.hpp"
#include "common/error.hpp"
#include "coupling/ib/background_flow.hpp"
#include "coupling/ib/ib_kernel.hpp"
#include "coupling/ib/ib_model.hpp"
#include "coupling/ib/slab_stokes_flow.hpp"
#include "coupling/ib/spreading.hpp"
#include "coupling/ib/stokes_flow.hpp"
#include "coupling/ib/unsteady_flow.hpp"
#include "coupling/run/resources.hpp"
#include "coupling/time/integrator.hpp"
#include "fluid/fft.hpp"

namespace capsflow::coupling {

namespace fs = std::filesystem;

fluid::Grid scene_grid(const Scene& s) {
  const FlowSpec& f = s.flow;
  return fluid::Grid(f.cells(0), f.cells(1), f.cells(2), f.length(0), f.length(1), f.length(2));
}

namespace {

// flow.viscous_tol, or the automatic choice: an explicit step needs its velocities to a fraction of
// the time integrator's own error; the implicit update differentiates them (finite differences).
double viscous_tolerance(const Scene& s) {
  if (s.flow.viscous_tol > 0) return s.flow.viscous_tol;
  const IntegratorInfo* i = find_integrator(s.time.integrator);
  if (i && i->implicit) return 1e-9;
  return s.time.adaptive ? 1e-2 * s.time.tolerance : 1e-6;
}

class IBPhysics : public Physics {
public:
  IBPhysics(const Scene& s, BodySet& bodies, const RunContext& ctx);
  VelocityModel& model() override { return *model_; }
  void check_positions(const Points& X, const char* what) const override { check_wall_clearance(grid_, X, what, kernel_); }
  double background_speed() const override { return background_->max_speed(grid_); }
  double length_scale() const override { return std::max({grid_.lx, grid_.ly, grid_.lz}); }
  void describe(nlohmann::json& j) const override;
  std::string header() const override;
  void before_checkpoint() override;
  void cost(nlohmann::json& c) const override;
  const fluid::Grid* flow_field(const Points& X, fluid::MacField& u, fluid::Field& p) override;

private:
  void plans(const Scene& s, const RunContext& ctx);
  void make_flow(const Scene& s);
  fluid::Grid grid_;
  Kernel kernel_;
  std::unique_ptr<BackgroundFlow> background_;
  std::unique_ptr<FlowSolver> flow_;
  std::unique_ptr<IBModel> model_;
  // Flow-field output at Re = 0: a solver and model of their own, so that the run's numbers do not
  // depend on its outputs (made at the first flow snapshot)
  std::unique_ptr<FlowSolver> probe_flow_;
  std::unique_ptr<IBModel> probe_;
  BodySet& bodies_;
  bool measure_ = false;
  fs::path wisdom_;
  Scene scene_;
};

IBPhysics::IBPhysics(const Scene& s, BodySet& bodies, const RunContext& ctx)
    : grid_(scene_grid(s)), kernel_(parse_kernel(s.flow.kernel.c_str())), background_(make_background(s.flow)),
      bodies_(bodies), scene_(s) {
  int nodes = 0;
  for (int b = 0; b < bodies.size(); ++b) nodes += bodies[b].mesh().num_nodes();
  check_memory(s, nodes);
  std::vector<meshes::SurfaceMesh> surfaces;
  for (int b = 0; b < bodies.size(); ++b) surfaces.push_back(bodies[b].mesh());
  check_placement(surfaces, Box{grid_.lx, grid_.ly, grid_.lz, true}, s.source);
  for (int b = 0; b < bodies.size(); ++b) check_wall_clearance(grid_, bodies[b].mesh().x, "capsule node", kernel_);
  check_wall_clearance(grid_, bodies.initial_markers(), "capsule marker", kernel_);
  plans(s, ctx);
  make_flow(s);
  if (s.flow.contact_range > 0) {
    ContactSettings c;  // (coupling/bodies/contact.hpp)
    c.range = s.flow.contact_range * std::min({grid_.hx, grid_.hy, grid_.hz});
    c.strength = s.flow.contact_strength;
    c.lx = grid_.lx, c.ly = grid_.ly;
    c.z_limit = 0.5 * grid_.lz - kernel_reach(kernel_) * grid_.hz;
    bodies.set_contact(c);
  }
  model_ = std::make_unique<IBModel>(bodies, *flow_);
  model_->set_indicator_cutoff(s.flow.indicator_cutoff);
  model_->set_kernel(kernel_);
  model_->set_viscosity_ratio(s.flow.lambda);
  flow_->set_tolerance(viscous_tolerance(s));
}

// Each run starts from no wisdom (an estimated run's plans then depend on the sizes alone, even
// after a measured run in the same process); a resumed measured run imports the original's.
void IBPhysics::plans(const Scene& s, const RunContext& ctx) {
  measure_ = s.flow.fft_planning == "measure";
  wisdom_ = fs::path(ctx.dir) / "fftw_wisdom.txt";
  fluid::forget_fftw_wisdom();
  if (!measure_ || !ctx.resume) return;
  std::stringstream w;
  if (fs::exists(wisdom_)) w << std::ifstream(wisdom_).rdbuf();
  if (w.str().empty() || !fluid::import_fftw_wisdom(w.str()))
    std::cerr << "capsflow: " << wisdom_.string() << (w.str().empty() ? " is missing" : " is not FFTW wisdom")
              << ": the plans are measured anew (the resumed run may differ from the original by round-off)\n";
}

// What an MPI run (distributed exact Stokes solve) covers so far: Stokes flow at lambda = 1.
void check_distributed(const Scene& s) {
  auto num = [](double x) {
    std::ostringstream o;
    o << x;
    return o.str();
  };
  if (s.flow.Re > 0 && s.flow.scheme == "paper")
    throw Error(s.source, 0, "flow.scheme = \"paper\": MPI runs at flow.Re > 0 take the fast scheme only in this version");
  if (s.flow.lambda != 1.0 && s.flow.Re > 0)
    throw Error(s.source, 0, "flow.lambda = " + num(s.flow.lambda) + " with flow.Re > 0: MPI runs take a viscosity contrast in Stokes flow only in this version");
}

void IBPhysics::make_flow(const Scene& s) {
  const double mu = 1.0;  // the exterior viscosity, the unit of viscosity
  const fluid::Walls w = background_->walls(grid_), sym = fluid::Walls::shear(background_->shear_rate(), grid_);
  if (s.flow.Re > 0 && (w.u_bottom != sym.u_bottom || w.u_top != sym.u_top))
    throw Error("flow.background = \"" + background_->name() +
                "\": the time-stepping flow solvers (flow.Re > 0) take simple shear between the walls only");
  if (distributed_flow_available()) check_distributed(s);
  if (distributed_flow_available() && s.flow.Re == 0 && s.flow.lambda == 1.0) {
    flow_ = std::make_unique<SlabStokesFlow>(grid_, mu, *background_);
  } else if (distributed_flow_available() && s.flow.Re == 0) {  // a contrast: the Krylov solve's uniform solves distributed
    auto steady = std::make_unique<SteadyStokesFlow>(grid_, mu, *background_, false);
    steady->distribute();
    steady->use_warm_start(s.flow.viscous_warm);
    flow_ = std::move(steady);
  } else if (s.flow.scheme == "paper" && s.flow.Re > 0) {
    flow_ = make_paper_flow(grid_, s.flow.Re, *background_);
  } else if (s.flow.Re > 0) {
    flow_ = make_unsteady_flow(grid_, s.flow.Re, *background_);
  } else {
    auto steady = std::make_unique<SteadyStokesFlow>(grid_, mu, *background_, measure_);
    steady->use_window(s.flow.window);
    if (measure_) steady->make_plans();  // all of them before any checkpoint (and its wisdom)
    steady->use_warm_start(s.flow.viscous_warm);
    flow_ = std::move(steady);
  }
}

const fluid::Grid* IBPhysics::flow_field(const Points& X, fluid::MacField& u, fluid::Field& p) {
  if (scene_.flow.Re > 0) return flow_->field(fluid::MacField(grid_), u, p) ? &grid_ : nullptr;  // (the committed state)
  if (!probe_) {
    if (distributed_flow_available() && scene_.flow.lambda == 1.0) {
      probe_flow_ = std::make_unique<SlabStokesFlow>(grid_, 1.0, *background_);
    } else {
      auto steady = std::make_unique<SteadyStokesFlow>(grid_, 1.0, *background_, false);
      steady->use_window(false);
      if (distributed_flow_available()) steady->distribute();
      probe_flow_ = std::move(steady);
    }
    probe_ = std::make_unique<IBModel>(bodies_, *probe_flow_);
    probe_->set_indicator_cutoff(scene_.flow.indicator_cutoff);
    probe_->set_kernel(kernel_);
    probe_->set_viscosity_ratio(scene_.flow.lambda);
    probe_flow_->set_tolerance(1e-9);
  }
  return probe_->flow_field(X, u, p) ? &grid_ : nullptr;
}

void IBPhysics::before_checkpoint() {
  if (measure_) write_atomic(wisdom_.string(), fluid::fftw_wisdom());  // (before the checkpoint it serves)
}

// An MPI run adds the ranks, their planes and the split of the run's time (the largest over the ranks).
void IBPhysics::cost(nlohmann::json& c) const {
  c["uniform_solves_this_process"] = flow_->uniform_solves();
  if (const auto* steady = dynamic_cast<const SteadyStokesFlow*>(flow_.get()); steady && steady->viscous_stats().solves > 0) {
    const SteadyStokesFlow::ViscousStats& v = steady->viscous_stats();  // (this process's solves)
    c["viscous"] = {{"solves", v.solves},
                    {"iterations_per_solve", double(v.iterations) / double(v.solves)},
                    {"warm_solves", v.warm},
                    {"warm_first_residual_mean", v.warm > 0 ? v.first_residual / double(v.warm) : 0.0}};
  }
  const auto* slab = dynamic_cast<const SlabStokesFlow*>(flow_.get());
  if (!slab) return;
  nlohmann::json m;
  m["ranks"] = comm::size();
  m["planes_of_rank_0"] = {slab->planes_k0(), slab->planes_k1()};
  const profile::Totals t = profile::totals();
  for (int p = 0; p < profile::kPhases; ++p) m["max_over_ranks"][std::string(profile::name(p)) + "_s"] = comm::max(t.seconds[p]);
  const SlabStokesFlow::Cost& k = slab->cost();
  m["max_over_ranks"]["fluid_fft_s"] = comm::max(k.fft);
  m["max_over_ranks"]["fluid_transpose_s"] = comm::max(k.transpose);
  m["max_over_ranks"]["fluid_modes_s"] = comm::max(k.modes);
  m["max_over_ranks"]["fluid_gather_s"] = comm::max(k.gather);
  c["mpi"] = m;
}

void IBPhysics::describe(nlohmann::json& j) const {
  j["Re"] = scene_.flow.Re;
  j["scheme"] = scene_.flow.scheme;
  j["kernel"] = scene_.flow.kernel;
  j["background"] = background_->name();
  j["grid"] = grid_.nx;
  j["grid_cells"] = {grid_.nx, grid_.ny, grid_.nz};
  j["box"] = {grid_.lx, grid_.ly, grid_.lz};
}

std::string IBPhysics::header() const {
  std::ostringstream o;
  o << "grid " << grid_.nx;
  if (grid_.ny != grid_.nx || grid_.nz != grid_.nx) o << "x" << grid_.ny << "x" << grid_.nz;
  else o << "^3";
  if (background_->name() != "shear") o << ", background " << background_->name();
  return o.str();
}

}  // namespace

std::unique_ptr<Physics> make_ib_physics(const Scene& s, BodySet& bodies, const RunContext& ctx) {
  return std::make_unique<IBPhysics>(s, bodies, ctx);
}

}  // namespace capsflow::coupling
