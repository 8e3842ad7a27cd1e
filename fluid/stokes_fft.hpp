#pragma once
// Exact discrete (unsteady) Stokes solve for uniform viscosity on the MAC grid:
//     alpha u - beta L u + G p = f,   D u = q,   u = walls on z = ±Lz/2,
// with L the MAC Laplacian (Dirichlet ghosts at the walls). FFT in x, y; per Fourier mode the
// pressure is eliminated exactly (w formulation): one symmetric positive definite pentadiagonal
// solve for w, p from the divergence of the horizontal momentum equations, two tridiagonal solves
// for u, v. The factors are made on the fly, vectorised over mx, in the FFT's own layout (no
// repacking); modes (mx, my) and (mx, ny-my) share them. Steady Stokes: alpha = 0, beta = mu.
// Implicit Euler/CN steps: alpha = rho/dt, beta = mu or mu/2. The discrete equations hold to
// round-off (the same solution as the coupled banded LU of StokesBanded, to round-off).
#include <array>
#include <vector>

#include "fluid/fft.hpp"
#include "fluid/operators.hpp"
#include "fluid/stokes_modes.hpp"

namespace capsflow::fluid {

class StokesFFT {
public:
  StokesFFT(const Grid& g, double alpha, double beta, bool measure = true);
  // Nothing is stored per mode, so a change of (alpha, beta) costs nothing.
  void set_coefficients(double alpha, double beta);
  // p is returned with zero mean. q (optional, cell-centred) must have zero mean.
  void solve(const MacField& f, MacField& u, Field& p, const Walls& walls = {}, const Field* q = nullptr) {
    run(f, u, &p, walls, q);
  }
  // The velocity only (the pressure's inverse FFT skipped): u bit for bit as solve() gives it.
  void solve_velocity(const MacField& f, MacField& u, const Walls& walls = {}, const Field* q = nullptr) {
    run(f, u, nullptr, walls, q);
  }

  const Grid& grid() const { return g_; }
  double alpha() const { return alpha_; }
  double beta() const { return beta_; }
  // Time of the 7 FFTs of one solve alone (the floor), measured on the solver's own buffers.
  double fft_floor_seconds(int repeats = 5);
  // The same 7 FFTs reading f and writing u, p as a solve does them (distinct fields, so the
  // memory traffic of a solve's input and output is in it; the floor above reuses one real buffer).
  double fft_io_seconds(const MacField& f, MacField& u, Field& p, int repeats = 5);
  std::size_t memory_bytes() const;

private:
 void run(const MacField& f, MacField& u, Field* p, const Walls& walls, const Field* q);
 void forward_chunk(int c, const double* in, CField& out) const;
 void ensure_scratch(int T);  // one chunk of reals per thread
 void solve_mode0(const Walls& walls, double scale, bool has_q);

 Grid g_;
 double alpha_, beta_;
 PlaneFFT fft_;
 int nxh_;
 CField fu_, fv_, fw_, fp_, fq_;
 std::vector<Field> scratch_;                 // per thread: one chunk of reals for the streamed inverse FFTs
 std::vector<double> kx2_, ky2_;              // k^2 of the 3-point second difference per mx, my
 Field dxr_, dxs_, gxr_, gxs_;                // D_x, G_x per mx as (re, re), (-im, im)
 std::vector<double> dyr_, dyi_, gyr_, gyi_;  // D_y, G_y per my
 std::vector<double> b0_, b1_, b2_;           // bands of Dz^T Lc Dz on the interior w faces
 std::vector<modes::Factors> work_;           // one per thread
};

// The mode (0, 0) of the solve above on its column of planes (each array's values `plane` apart,
// in the FFT's scaling; fp may be null): shared by StokesFFT and the distributed StokesSlab.
void solve_mode0_column(const Grid& g, double alpha, double beta, const Walls& walls, double scale,
                        const std::array<cplx*, 4>& fuvwp, const cplx* fq, std::size_t plane);

}  // namespace capsflow::fluid
