#include "coupling/ib/slab_stokes_flow.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>

#include "common/comm.hpp"
#include "common/error.hpp"
#include "common/profile.hpp"
#include "common/timer.hpp"
#include "fluid/stokes_slab.hpp"

namespace capsflow::coupling {

bool distributed_flow_available() { return comm::active(); }  // (never without MPI: comm starts none)

SlabStokesFlow::SlabStokesFlow(const fluid::Grid& g, double viscosity, const BackgroundFlow& background)
    : g_(g), bg_(background), slab_(std::make_unique<fluid::StokesSlab>(g, 0.0, viscosity)) {
  if (!(viscosity > 0)) throw Error("viscosity must be positive");
  planes_[0] = slab_->k0(), planes_[1] = slab_->k1();
}
SlabStokesFlow::~SlabStokesFlow() = default;
int SlabStokesFlow::planes_k0() const { return slab_->k0(); }
int SlabStokesFlow::planes_k1() const { return slab_->k1(); }

// The planes a rank reads beyond its own: the markers it owns (the first plane of their u stencil
// is its) have stencils of up to 4 planes, the w stencil one plane lower at most.
constexpr int kGhostPlanes = 5;

// a < 0: this rank's planes and their ghosts (what its markers read); else the planes [a, b) on every rank.
void SlabStokesFlow::run(const fluid::MacField& f, fluid::MacField& u, fluid::Field* p, bool background, int a, int b) {
  const profile::Scope prof(profile::kFluid);
  ++solves_;
  if (u.u.size() != g_.size(fluid::Comp::U)) u = fluid::MacField(g_);
  slab_->solve(f, u, p, background ? bg_.walls(g_) : fluid::Walls{});
  if (background && bg_.driven()) {  // the driven part of the background (beyond the walls' profile)
    for (int k = slab_->k0(); k < slab_->k1(); ++k) {
      const double uk = bg_.u_at_plane(k, g_) - bg_.walls_profile(k, g_);
      for (std::size_t n = std::size_t(k) * g_.plane(), e = n + g_.plane(); n < e; ++n) u.u[n] += uk;
    }
  }
  const auto& sp = slab_->last_split();
  cost_.fft += sp.fft, cost_.transpose += sp.transpose, cost_.modes += sp.modes;
  const Timer t;
  if (a < 0) slab_->exchange_ghosts(u, kGhostPlanes);
  else slab_->gather(u, a, b, p);
  cost_.gather += t.seconds();
}

void SlabStokesFlow::solve(const fluid::MacField& f, double, fluid::MacField& u) {
  run(f, u, nullptr, true, -1, -1);
}

void SlabStokesFlow::solve_disturbance(const fluid::MacField& f, fluid::MacField& u) {
  run(f, u, nullptr, false, -1, -1);
}

bool SlabStokesFlow::field(const fluid::MacField& f, fluid::MacField& u, fluid::Field& p) {
  u = fluid::MacField(g_);
  p.assign(g_.cells(), 0.0);
  run(f, u, &p, true, 0, g_.nz);
  return true;
}

// The same bytes as SteadyStokesFlow without a window or a warm state.
void SlabStokesFlow::save_state(std::ostream& os) const {
  const int k[3] = {0, 0, -1};
  os.write(reinterpret_cast<const char*>(k), sizeof k);
}

void SlabStokesFlow::load_state(std::istream& is) {
  int k[3] = {0, 0, -1};
  is.read(reinterpret_cast<char*>(k), sizeof k);
  if (!is || k[0] < 0 || k[1] > g_.nz || (k[1] > 0 && k[1] <= k[0])) throw Error("corrupt checkpoint (flow window)");
  if (k[2] != -1) throw Error("checkpoint holds a variable-viscosity state: not an MPI run's (lambda = 1 only)");
}


}  // namespace capsflow::coupling
