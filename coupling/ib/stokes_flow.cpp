#include "coupling/ib/stokes_flow.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>

#include "common/error.hpp"
#include "common/profile.hpp"
#include "fluid/threads.hpp"

namespace capsflow::coupling {

SteadyStokesFlow::SteadyStokesFlow(const fluid::Grid& g, double viscosity, const BackgroundFlow& background, bool measure)
    : g_(g), mu_(viscosity), bg_(background), measure_(measure), fft_(g, 0.0, viscosity, measure), p_(g.cells()) {
  if (!(viscosity > 0)) throw Error("viscosity must be positive");
}

bool SteadyStokesFlow::set_viscosity(const fluid::Field* mu) {
  varmu_on_ = mu != nullptr;
  if (!mu) return true;
  if (!varmu_) {
    fluid::KrylovOptions ko;
    ko.tol = rtol_;
    varmu_ = std::make_unique<fluid::StokesVarMu>(g_, 0.0, 1.0, ko, false);
    if (distributed_) varmu_->distribute();
  }
  varmu_->set_output_window(wk0_, wk1_);
  if (mk1_ > mk0_) varmu_->set_viscosity(*mu, mk0_, mk1_);
  else varmu_->set_viscosity(*mu);
  mk0_ = 0;
  mk1_ = -1;
  return true;
}

// Cell planes the caller needs (the variable-viscosity solve widens its own window to the reach of
// the viscosity); a new window only when the need leaves the current one, then with 2 planes to
// spare; none when it would span most of the box.
void SteadyStokesFlow::set_region(double zmin, double zmax, double ymin, double ymax) {
  if (!use_window_) return;
  set_rows(ymin, ymax);
  if (!(std::isfinite(zmin) && std::isfinite(zmax))) return;  // a blown-up run: its checks stop it
  const double z0 = g_.z0(), hz = g_.hz;
  const int k0 = int(std::floor((zmin - z0) / hz)) - 1, k1 = int(std::ceil((zmax - z0) / hz)) + 1;
  if (wk1_ > 0 && k0 >= wk0_ && k1 <= wk1_) return;
  const int n0 = std::max(0, k0 - 2), n1 = std::min(g_.nz, k1 + 2);
  if (n1 - n0 > (3 * g_.nz) / 5) {
    wk0_ = wk1_ = 0;
  } else {
    wk0_ = n0;
    wk1_ = n1;
  }
  apply_window();
}

// Rows j (cell centres at (j + 1/2) hy, v faces at j hy) that a kernel reaching ymin..ymax touches,
// one spare row either side, rounded out to multiples of 4 (a function of the markers only, so a
// resumed run takes the same band); none (all rows) beyond 3/5 of the box.
void SteadyStokesFlow::set_rows(double ymin, double ymax) {
  const int ny = g_.ny;
  if (!(std::isfinite(ymin) && std::isfinite(ymax) && ymax - ymin < g_.ly) || g_.nx % 2 != 0) {  // (NaN: a blow-up)
    ry0_ = ry1_ = 0;
    return;
  }
  int j0 = int(std::floor(ymin / g_.hy - 0.5)) - 1, j1 = int(std::floor(ymax / g_.hy)) + 2;
  j0 = 4 * int(std::floor(j0 / 4.0));
  j1 = 4 * int(std::ceil(j1 / 4.0));
  if (5 * (j1 - j0) > 3 * ny) {
    ry0_ = ry1_ = 0;
    return;
  }
  ry0_ = ((j0 % ny) + ny) % ny;
  ry1_ = ry0_ + (j1 - j0);
}

void SteadyStokesFlow::make_plans() {
  if (use_window_ && !win_) win_ = std::make_unique<fluid::StokesWindow>(g_, mu_, measure_);
}

void SteadyStokesFlow::apply_window() {
  if (varmu_) varmu_->set_output_window(wk0_, wk1_);
  if (wk1_ > 0) {
    if (!win_) win_ = std::make_unique<fluid::StokesWindow>(g_, mu_, measure_);
    win_->set_window(wk0_, wk1_);
  }
}

void SteadyStokesFlow::set_tolerance(double rtol) {
  rtol_ = rtol;
  if (varmu_) varmu_->set_tolerance(rtol);
}

void SteadyStokesFlow::solve(const fluid::MacField& f, double, fluid::MacField& u) { run(f, u, true); }

void SteadyStokesFlow::solve_disturbance(const fluid::MacField& f, fluid::MacField& u) { run(f, u, false); }

void SteadyStokesFlow::run(const fluid::MacField& f, fluid::MacField& u, bool background) {
  const profile::Scope prof(profile::kFluid);  // (window, variable-viscosity and full solves alike)
  ++solves_;
  const fluid::Walls walls = background ? bg_.walls(g_) : fluid::Walls{};
  if (u.u.size() != g_.size(fluid::Comp::U)) u = fluid::MacField(g_);
  if (varmu_on_) {
    if (fk1_ > fk0_ && !(background && bg_.driven())) varmu_->set_source_planes(fk0_, fk1_);
    const bool warm = use_warm_ && warm_ == int(background);
    const fluid::KrylovReport r = varmu_->solve(background ? driving(f) : f, u, p_, walls, warm);
    warm_ = int(background);
    last_krylov_ = r.iterations;
    uniform_solves_ += r.solves;
    ++vstats_.solves;
    vstats_.iterations += r.iterations;
    if (warm) ++vstats_.warm, vstats_.first_residual += r.first_residual;
    if (!r.converged) throw Error("variable-viscosity Stokes solve did not converge (" + std::to_string(r.iterations) +
                                  " iterations, residual " + std::to_string(r.rel_residual) + ")");
  } else if (wk1_ > 0) {
    ++uniform_solves_;
    const bool rows = ry1_ > ry0_;
    if (rows) win_->set_rows(ry0_, ry1_, ry0_, ry1_);  // (no planning: the row plans exist)
    win_->solve_velocity(f, u, fk0_, fk1_, rows);  // the coupling needs no pressure
    if (background) {  // + the background flow (the exact solution for f = 0)
      const int ny = g_.ny, j0 = rows ? ry0_ : 0, j1 = rows ? ry1_ : ny;
      const std::size_t nx = g_.nx;
#pragma omp parallel for num_threads(fluid::threads()) schedule(static)
      for (int k = wk0_; k < wk1_; ++k) {
        const double uk = bg_.u_at_plane(k, g_);
        for (int jj = j0; jj < j1; ++jj) {
          const std::size_t b = (std::size_t(k) * ny + std::size_t(jj % ny)) * nx;
          for (std::size_t n = b; n < b + nx; ++n) u.u[n] += uk;
        }
      }
    }
  } else {
    ++uniform_solves_;
    fft_.solve_velocity(f, u, walls);
    if (background) add_driven(u, 0, g_.nz, 0, g_.ny);
  }
  fk0_ = fk1_ = 0;  // the hint holds for one solve
}

// For output only: the whole box, no window; a variable-viscosity solve leaves the warm state of
// the run's solves as it was (so that the run's numbers do not depend on its outputs).
bool SteadyStokesFlow::field(const fluid::MacField& f, fluid::MacField& u, fluid::Field& p) {
  const fluid::Walls walls = bg_.walls(g_);
  u = fluid::MacField(g_);
  p.assign(g_.cells(), 0.0);
  if (!varmu_on_) {
    fft_.solve(f, u, p, walls);
    add_driven(u, 0, g_.nz, 0, g_.ny);  // (its pressure gradient is the body force: p is the disturbance's)
    return true;
  }
  std::stringstream warm;
  varmu_->save_warm_state(warm);
  varmu_->set_output_window(0, 0);
  const fluid::KrylovReport r = varmu_->solve(driving(f), u, p, walls, false);
  varmu_->set_output_window(wk0_, wk1_);
  varmu_->load_warm_state(warm);
  return r.converged;
}

// f plus the body force that drives the background flow (a copy only when there is one).
const fluid::MacField& SteadyStokesFlow::driving(const fluid::MacField& f) {
  if (!bg_.driven()) return f;
  fb_ = f;
  for (int k = 0; k < g_.nz; ++k) {
    const double b = bg_.body_force(k, g_);
    for (std::size_t n = std::size_t(k) * g_.plane(); n < std::size_t(k + 1) * g_.plane(); ++n) fb_.u[n] += b;
  }
  return fb_;
}

// + the driven part of the background (beyond what the walls impose) on planes [k0, k1), rows [j0, j1).
void SteadyStokesFlow::add_driven(fluid::MacField& u, int k0, int k1, int j0, int j1) const {
  if (!bg_.driven()) return;
  const std::size_t nx = g_.nx;
  for (int k = k0; k < k1; ++k) {
    const double uk = bg_.u_at_plane(k, g_) - bg_.walls_profile(k, g_);
    for (int jj = j0; jj < j1; ++jj)
      for (std::size_t n = (std::size_t(k) * g_.ny + std::size_t(jj % g_.ny)) * nx, e = n + nx; n < e; ++n) u.u[n] += uk;
  }
}

void SteadyStokesFlow::save_state(std::ostream& os) const {
  const int k[2] = {wk0_, wk1_};
  os.write(reinterpret_cast<const char*>(k), sizeof k);
  const int w = varmu_ ? warm_ : -1;
  os.write(reinterpret_cast<const char*>(&w), sizeof w);
  if (w >= 0) varmu_->save_warm_state(os);
}

// A rollback resumes with a cold solve: the warm start (two solutions on the window's planes, the
// bulk of the state) is not copied at every step for the rare failed one.
void SteadyStokesFlow::save_rollback_state(std::ostream& os) const {
  const int k[2] = {wk0_, wk1_}, w = -1;
  os.write(reinterpret_cast<const char*>(k), sizeof k);
  os.write(reinterpret_cast<const char*>(&w), sizeof w);
}

void SteadyStokesFlow::load_state(std::istream& is) {
  int k[2] = {0, 0};
  is.read(reinterpret_cast<char*>(k), sizeof k);
  if (!is || k[0] < 0 || k[1] > g_.nz || (k[1] > 0 && k[1] <= k[0])) throw Error("corrupt checkpoint (flow window)");
  wk0_ = k[0];
  wk1_ = k[1];
  apply_window();
  int w = -1;
  is.read(reinterpret_cast<char*>(&w), sizeof w);
  if (!is || w < -1 || w > 1) throw Error("corrupt checkpoint (flow state)");
  warm_ = -1;
  if (w < 0) return;
  if (!varmu_) throw Error("checkpoint holds a variable-viscosity state but the scene has lambda = 1");
  varmu_->load_warm_state(is);
  warm_ = w;
}

}  // namespace capsflow::coupling
