#include "coupling/capsule_run.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/timer.hpp"
#include "coupling/diagnostics.hpp"
#include "coupling/integrators.hpp"
#include "coupling/shell_structure.hpp"
#include "coupling/stokes_flow.hpp"
#include "coupling/unsteady_flow.hpp"
#include "coupling/volume_correction.hpp"
#include "shell/tensions.hpp"
#include "meshes/checks.hpp"
#include "meshes/gmsh_io.hpp"
#include "meshes/shapes.hpp"
#include "meshes/vtk.hpp"

namespace capsflow::coupling {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop{false};

meshes::SurfaceMesh build_mesh(const Scene& s) {
  meshes::SurfaceMesh m;
  if (!s.mesh_file.empty()) {
    m = meshes::read_msh(s.mesh_file);
    meshes::check_mesh(m);
    if (s.theta0 != 0) meshes::rotate_about_y(m, s.theta0);
  } else {
    meshes::ShapeSpec spec;
    spec.shape = meshes::parse_shape(s.shape);
    spec.ratio = s.ratio;
    spec.base = meshes::parse_sphere_base(s.base);
    spec.refine = s.refine;
    spec.theta0 = s.theta0;
    m = meshes::make_shape(spec);
  }
  const Eigen::RowVector3d centre(0.5 * s.box, 0.5 * s.box, 0.0);  // box centre; walls at z = +-box/2
  m.x.rowwise() += centre;
  return m;
}

shell::ShellOptions shell_options(const Scene& s) {
  shell::ShellOptions o;
  o.thickness = s.thickness;
  o.thickness_points = s.layers;
  const double E = 1.0 / (s.G * s.thickness);  // G = mu gammadot a / (E h), eq. (72)
  if (s.law == "neo-hookean") o.material = shell::MooneyRivlin::neo_hookean(E);
  else if (s.law == "skalak") o.material = shell::Skalak{E, s.c11};
  else {
    const double c1 = E / (6.0 * (1.0 + s.c2_ratio));  // same small-strain modulus E = 6 (c1 + c2)
    o.material = shell::MooneyRivlin{c1, s.c2_ratio * c1};
  }
  return o;
}

// ---- checkpoint (binary, written atomically) ----
struct Checkpoint {
  long step = 0;
  double t = 0, dt = 0, dt_prev = 0;
  int good_steps = 0;
  Points x, x_prev;
  PhaseTracker::State phase;
  Integrator::State integ;
  long fluid_solves = 0, newton = 0, krylov = 0, retries = 0;
  double wall = 0;
  long next_output = 0, next_vtk = 0;
  double volume_corrected = 0;  // sum of the relative volume errors removed by the correction
  long rejected = 0;            // adaptive steps rejected for their error estimate
};

// One field list for writing and reading (the same order both ways, by construction).
template <class C, class Scalar, class Pts>
void checkpoint_fields(C& c, Scalar&& f, Pts&& fp) {
  f(c.step); f(c.t); f(c.dt); f(c.dt_prev); f(c.good_steps);
  fp(c.x); fp(c.x_prev);
  f(c.phase.started); f(c.phase.theta_started); f(c.phase.alpha0); f(c.phase.theta0); f(c.phase.alpha); f(c.phase.theta);
  f(c.integ.m0); f(c.integ.last_dt); f(c.integ.steps_since_refresh);
  f(c.integ.last_krylov_per_newton); f(c.integ.base_krylov_per_newton); f(c.integ.has_factor);
  fp(c.integ.x_factor);
  f(c.fluid_solves); f(c.newton); f(c.krylov); f(c.retries); f(c.wall);
  f(c.next_output); f(c.next_vtk); f(c.volume_corrected); f(c.rejected);
}

const char kMagic[9] = "CAPSCKP2";

void write_checkpoint(const std::string& path, const Checkpoint& c, const FlowSolver& flow) {
  write_atomic(path, [&](std::ostream& o) {
    o.write(kMagic, 8);
    const auto put = [&](const auto& v) { o.write(reinterpret_cast<const char*>(&v), sizeof v); };
    checkpoint_fields(c, put, [&](const Points& p) {
      put(static_cast<long>(p.rows()));
      o.write(reinterpret_cast<const char*>(p.data()), static_cast<std::streamsize>(sizeof(double) * p.size()));
    });
    flow.save_state(o);
  });
}

Checkpoint read_checkpoint(const std::string& path, FlowSolver* flow = nullptr) {
  std::ifstream i(path, std::ios::binary);
  if (!i) throw Error(path, 0, "cannot open checkpoint (nothing to resume)");
  char magic[8];
  i.read(magic, 8);
  if (!i || std::string(magic, 8) != std::string(kMagic, 8)) throw Error(path, 0, "not a capsflow checkpoint");
  Checkpoint c;
  const auto take = [&](auto& v) { i.read(reinterpret_cast<char*>(&v), sizeof v); };
  checkpoint_fields(c, take, [&](Points& p) {
    long n = 0;
    take(n);
    if (n < 0 || n > 100000000) throw Error(path, 0, "corrupt checkpoint (point count)");
    p.resize(n, 3);
    i.read(reinterpret_cast<char*>(p.data()), static_cast<std::streamsize>(sizeof(double) * p.size()));
  });
  if (!i) throw Error(path, 0, "truncated checkpoint");
  if (flow) flow->load_state(i);
  return c;
}

// flow.viscous_tol, or the automatic choice: an explicit step needs its velocities to a fraction of
// the time integrator's own error; the implicit update differentiates them (finite differences).
double viscous_tolerance(const Scene& s) {
  if (s.viscous_tol > 0) return s.viscous_tol;
  if (s.integrator == "jfnk" || s.integrator == "preconditioned") return 1e-9;
  return s.adaptive ? 1e-2 * s.tolerance : 1e-6;
}

std::string fmt_time(double s) {
  std::ostringstream o;
  if (s >= 3600) o << int(s / 3600) << "h" << std::setw(2) << std::setfill('0') << int(std::fmod(s, 3600) / 60) << "m";
  else if (s >= 60) o << int(s / 60) << "m" << std::setw(2) << std::setfill('0') << int(std::fmod(s, 60)) << "s";
  else o << std::fixed << std::setprecision(1) << s << "s";
  return o.str();
}

}  // namespace

void request_stop() { g_stop = true; }

Points checkpoint_positions(const std::string& path) { return read_checkpoint(path).x; }

nlohmann::json run_capsule(const Scene& scene, const RunOptions& opt) {
  validate(scene);
  g_stop = false;
  const fs::path dir(opt.out);
  fs::create_directories(dir / "snapshots");
  const std::string ckpt_path = (dir / "checkpoint.bin").string();

  const meshes::SurfaceMesh mesh = build_mesh(scene);
  const fluid::Grid grid(scene.n, scene.n, scene.n, scene.box, scene.box, scene.box);
  const Kernel kernel = parse_kernel(scene.kernel.c_str());
  check_wall_clearance(grid, mesh.x, "capsule node", kernel);
  ShellStructure body(mesh, shell_options(scene),
                      scene.force == "paper" ? shell::IBForceMethod::Paper : shell::IBForceMethod::Nodal);
  std::unique_ptr<FlowSolver> flow_ptr;
  if (scene.scheme == "paper") flow_ptr = make_paper_flow(grid, scene.Re, 1.0);
  else if (scene.Re > 0) flow_ptr = make_unsteady_flow(grid, scene.Re, 1.0);
  else {
    auto steady = std::make_unique<SteadyStokesFlow>(grid, 1.0, 1.0);
    steady->use_window(scene.window);
    steady->use_warm_start(scene.viscous_warm);
    flow_ptr = std::move(steady);
  }
  FlowSolver& flow = *flow_ptr;
  IBSystem sys(body, flow);
  sys.set_indicator_cutoff(scene.indicator_cutoff);
  sys.set_kernel(kernel);
  sys.set_viscosity_ratio(scene.lambda);
  flow.set_tolerance(viscous_tolerance(scene));
  // surface shear modulus of the law (neo-Hookean, Mooney-Rivlin: E h / 3; Skalak (35): E h / 2)
  const double Gs = (scene.law == "skalak" ? 0.5 : 1.0 / 3.0) / scene.G;
  IntegratorOptions io;
  io.kind = parse_integrator(scene.integrator);
  io.newton_tol = scene.newton_tol;
  io.krylov_rtol = scene.krylov_rtol;
  io.refresh_every = scene.refresh_every;
  Integrator integ(sys, io);
  const CapsuleDiagnostics diag(mesh);
  std::unique_ptr<VolumeCorrection> vcorr;
  if (scene.volume_correction) vcorr = std::make_unique<VolumeCorrection>(mesh);  // V0 = the initial volume

  Checkpoint st;
  st.x = mesh.x;
  st.x_prev = mesh.x;
  st.dt = st.dt_prev = scene.dt;
  std::vector<std::string> rows;  // timeseries lines (rewritten atomically at each output)
  const std::string header =
      "t,D_xz,theta,alpha,delta,volume_change,area_change,centroid_drift,newton,krylov,fluid_solves,dt,wall_seconds,"
      "volume_corrected,residual,error_estimate,min_angle_deg,max_aspect_ratio";
  meshes::PvdCollection pvd((dir / "capsule.pvd").string(), opt.resume);
  if (opt.resume) {
    st = read_checkpoint(ckpt_path, &flow);
    if (st.x.rows() != mesh.num_nodes()) throw Error(ckpt_path, 0, "checkpoint does not match the scene's mesh");
    integ.restore(st.integ);
    std::ifstream in(dir / "timeseries.csv");
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      if (std::stod(line.substr(0, line.find(','))) <= st.t + 1e-12) rows.push_back(line);
    }
  }
  write_atomic((dir / "scene.toml").string(), scene_to_toml(scene));
  PhaseTracker phase(st.phase);
  Timer wall;
  const double wall0 = st.wall;
  long step_newton = 0, step_krylov = 0, step_solves = 0;
  double last_residual = 0, last_error = -1;

  auto output = [&](bool vtk) {
    const CapsuleReport r = diag.measure(st.x, true);  // with the mesh quality (a run's validity over time)
    const PhaseTracker::Angles a = phase.update(r.alpha, r.theta, r.D_xz > 1e-9);
    std::ostringstream o;
    o << std::setprecision(10) << st.t << ',' << r.D_xz << ',' << a.theta << ',' << a.alpha << ',' << a.delta << ','
      << r.volume_change << ',' << r.area_change << ',' << r.centroid_drift.norm() << ',' << step_newton << ','
      << step_krylov << ',' << step_solves << ',' << st.dt << ',' << wall0 + wall.seconds() << ','
      << st.volume_corrected << ',' << last_residual << ',' << last_error << ',' << r.quality.min_angle_deg << ','
      << r.quality.max_aspect_ratio;
    rows.push_back(o.str());
    write_atomic((dir / "timeseries.csv").string(), [&](std::ostream& os) {
      os << header << '\n';
      for (const auto& l : rows) os << l << '\n';
    });
    if (vtk) {
      std::ostringstream name;
      name << "snapshots/capsule_" << std::setw(5) << std::setfill('0') << st.next_vtk << ".vtu";
      meshes::SurfaceMesh cur = mesh;
      cur.x = st.x;
      Points F;
      body.force(st.x, F);
      meshes::VtkData data;
      data.add_point("force", F);
      data.add_point("displacement", st.x - mesh.x);
      const auto ten = shell::principal_tensions(body.model(), st.x);
      Eigen::MatrixXd T1(static_cast<Eigen::Index>(ten.size()), 1), T2(T1.rows(), 1);
      for (std::size_t e = 0; e < ten.size(); ++e) T1(Eigen::Index(e), 0) = ten[e].t1 / Gs, T2(Eigen::Index(e), 0) = ten[e].t2 / Gs;
      data.add_cell("tension_max_over_Gs", T1);  // principal tensions in units of the surface shear modulus
      data.add_cell("tension_min_over_Gs", T2);
      meshes::write_vtu((dir / name.str()).string(), cur, data);
      pvd.add(st.t, name.str());
      pvd.write();
      ++st.next_vtk;
    }
    return r;
  };
  auto checkpoint = [&] {
    st.phase = phase.state();
    st.integ = integ.state();
    st.wall = wall0 + wall.seconds();
    write_checkpoint(ckpt_path, st, flow);
  };

  if (!opt.resume) {
    output(scene.vtk_every > 0);
    st.next_output = 1;
  }
  const double t_stop = opt.stop_at > 0 ? std::min(opt.stop_at, scene.t_end) : scene.t_end;
  const double eps_t = 1e-9 * scene.dt;
  const bool tty = isatty(fileno(stderr));
  long last_tenth = -1;
  const auto too_inaccurate = [&](const StepReport& r) { return scene.adaptive && r.converged && r.error > scene.tolerance; };
  // error control: dt_new = dt * 0.9 (tol / err)^(1/2) (the estimates are O(dt^2)), within [0.2, 2] x dt
  const auto step_factor = [&](double err) { return err > 0 ? std::clamp(0.9 * std::sqrt(scene.tolerance / err), 0.2, 2.0) : 2.0; };
  while (st.t < t_stop - eps_t) {
    if (g_stop) {
      checkpoint();
      throw Error("interrupted at t = " + std::to_string(st.t) + ": checkpoint written to " + ckpt_path +
                  " (continue with --resume)");
    }
    // do not step past the next output time
    const double t_out = st.next_output * scene.output_every;
    double dt = std::min(st.dt, t_out - st.t);
    if (dt < 1e-6 * scene.dt) dt = st.dt;
    // x^{n-1} rescaled to this step's size for the extrapolated initial guess
    Points x_prev = st.x - (dt / st.dt_prev) * (st.x - st.x_prev);
    Points x = st.x;
    StepReport rep = integ.step(x, x_prev, dt);
    while (!rep.converged || too_inaccurate(rep)) {
      double smaller;
      if (rep.converged) {  // adaptive: the error estimate exceeds the tolerance
        ++st.rejected;
        smaller = dt * step_factor(rep.error);
        rep.message = "error estimate " + std::to_string(rep.error) + " above time.tolerance";
      } else {
        ++st.retries;
        smaller = 0.5 * dt;
        std::cerr << "\ncapsflow: step at t = " << st.t << " with dt = " << dt << " failed (" << rep.message
                  << "); retrying with dt = " << smaller << "\n";
      }
      if (smaller < scene.dt * scene.dt_min_factor - 1e-15) {
        checkpoint();
        if (rep.converged)  // only the error control failed
          throw Error("time.tolerance = " + std::to_string(scene.tolerance) + " cannot be met at t = " +
                      std::to_string(st.t) + ": error estimate " + std::to_string(rep.error) + " with dt = " +
                      std::to_string(dt) + " (smallest allowed: time.dt * time.dt_min_factor); last good state in " +
                      ckpt_path);
        throw Error("the run went unstable at t = " + std::to_string(st.t) + " (" + rep.message +
                    ") even with dt = " + std::to_string(dt) + "; last good state in " + ckpt_path);
      }
      dt = smaller;
      st.dt = dt;
      st.good_steps = 0;
      x = st.x;
      x_prev = st.x - (dt / st.dt_prev) * (st.x - st.x_prev);
      rep = integ.step(x, x_prev, dt);
    }
    flow.commit();  // the last solve of an accepted step is at its final state
    if (vcorr) st.volume_corrected += vcorr->apply(x);
    st.x_prev = st.x;
    st.x = x;
    st.dt_prev = dt;
    st.t += dt;
    ++st.step;
    st.fluid_solves += rep.fluid_solves;
    st.newton += rep.newton;
    st.krylov += rep.krylov;
    step_newton = rep.newton;
    step_krylov = rep.krylov;
    step_solves = rep.fluid_solves;
    last_residual = rep.residual;
    last_error = rep.error;
    if (scene.adaptive) {
      // a step cut short to land on an output time does not shrink the controller's step
      if (rep.error >= 0) {
        const double f = step_factor(rep.error);
        const bool clipped = dt < st.dt * (1 - 1e-9);
        if (!(clipped && f >= 1)) st.dt = std::clamp(dt * f, scene.dt * scene.dt_min_factor, scene.dt_max);
      }
    } else if (++st.good_steps >= 10 && st.dt < scene.dt) {  // recover the nominal step after a retry
      st.dt = std::min(scene.dt, 2 * st.dt);
      st.good_steps = 0;
    }
    check_wall_clearance(grid, st.x, "capsule node", kernel);
    const bool at_output = std::abs(st.t - t_out) < 1e-9 * scene.dt + 1e-12 || st.t > t_out;
    if (at_output) {
      const double vtk_every = scene.vtk_every;
      const bool vtk = vtk_every > 0 &&
                       std::abs(st.t / vtk_every - std::round(st.t / vtk_every)) < 1e-6 * scene.output_every / vtk_every;
      const CapsuleReport r = output(vtk);
      ++st.next_output;
      // a refreshed line on a terminal; in a log, one line per tenth of the run
      const long tenth = std::lround(10.0 * st.t / t_stop);
      if (opt.progress && (tty || tenth != last_tenth)) {
        last_tenth = tenth;
        const double el = wall.seconds();
        const double done = (st.t - (opt.resume ? 0 : 0)) / t_stop;
        std::fprintf(stderr, tty ? "\r  t = %7.3f / %g" : "  t = %7.3f / %g   D = %.4f  theta/pi = %.4f  dV/V = %+.1e  newton %ld krylov %ld  solves/step %.1f  ETA %s   ",
                     st.t, t_stop, r.D_xz, phase.state().theta / M_PI, r.volume_change, step_newton, step_krylov,
                     double(st.fluid_solves) / double(std::max(1L, st.step)),
                     fmt_time(done > 0 ? el / done * (1 - done) : 0).c_str());
        if (!tty) std::fputc('\n', stderr);
        std::fflush(stderr);
      }
    }
    if (st.step % scene.checkpoint_every == 0) checkpoint();
  }
  checkpoint();
  if (opt.progress && tty) std::fprintf(stderr, "\n");

  // ---- summary ----
  const CapsuleReport fin = diag.measure(st.x, true);
  // compression of the membrane at the end: the smallest principal tension and the area below -0.05 Gs
  double tmin = 0, acomp = 0, atot = 0;
  for (const auto& t : shell::principal_tensions(body.model(), st.x)) {
    tmin = std::min(tmin, t.t2 / Gs);
    atot += t.area;
    if (t.t2 < -0.05 * Gs) acomp += t.area;
  }
  double Dsum = 0, thsum = 0, maxdv = 0;
  int cnt = 0;
  for (const auto& l : rows) {
    std::stringstream ss(l);
    std::string tok;
    std::vector<double> v;
    while (std::getline(ss, tok, ',')) v.push_back(std::stod(tok));
    maxdv = std::max(maxdv, std::abs(v[5]));
    if (v[0] >= 0.8 * st.t) Dsum += v[1], thsum += v[2], ++cnt;
  }
  nlohmann::json s;
  s["scene"] = scene.source;
  s["shape"] = scene.shape;
  s["law"] = scene.law;
  s["G"] = scene.G;
  s["lambda"] = scene.lambda;
  s["Re"] = scene.Re;
  s["scheme"] = scene.scheme;
  s["kernel"] = scene.kernel;
  s["grid"] = scene.n;
  s["nodes"] = mesh.num_nodes();
  s["elements"] = mesh.num_elements();
  s["integrator"] = scene.integrator;
  s["dt"] = scene.dt;
  s["t"] = st.t;
  s["steps"] = st.step;
  s["retries"] = st.retries;
  s["adaptive"] = scene.adaptive;
  s["rejected"] = st.rejected;
  s["mean_dt"] = st.step > 0 ? st.t / double(st.step) : 0.0;
  s["final"] = {{"D_xz", fin.D_xz}, {"theta", phase.state().theta}, {"volume_change", fin.volume_change},
                {"area_change", fin.area_change}, {"min_angle_deg", fin.quality.min_angle_deg},
                {"max_aspect_ratio", fin.quality.max_aspect_ratio},
                {"min_principal_tension_over_Gs", tmin}, {"compressed_area_fraction", atot > 0 ? acomp / atot : 0.0}};
  s["steady"] = {{"D_xz", cnt ? Dsum / cnt : fin.D_xz}, {"theta", cnt ? thsum / cnt : phase.state().theta},
                 {"window", "mean over the last 20% of the run"}};
  s["max_abs_volume_change"] = maxdv;
  s["volume_correction"] = scene.volume_correction;
  s["volume_corrected"] = st.volume_corrected;  // the leak the correction removed (relative, summed)
  s["cost"] = {{"wall_seconds", wall0 + wall.seconds()},
               {"fluid_solves", st.fluid_solves},
               {"uniform_solves_this_process", flow.uniform_solves()},
               {"fluid_solves_per_step", double(st.fluid_solves) / double(std::max(1L, st.step))},
               {"newton_per_step", double(st.newton) / double(std::max(1L, st.step))},
               {"krylov_per_step", double(st.krylov) / double(std::max(1L, st.step))},
               {"self_mobility", integ.self_mobility()},
               {"last_residual", last_residual}};
  write_atomic((dir / "summary.json").string(), s.dump(2) + "\n");
  return s;
}

}  // namespace capsflow::coupling
