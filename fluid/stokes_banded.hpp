#pragma once
// Reference implementation of the exact uniform-viscosity Stokes solve (the one StokesFFT replaced):
//     alpha u - beta L u + G p = f,   D u = q,   u = walls on z = ±Lz/2,
// FFT in x, y; per Fourier mode one real banded LU with partial pivoting of the coupled
// (pressure, w) system (2nz-1 unknowns, bandwidth 3), factorised once per distinct k^2, then two
// tridiagonal solves for u, v. Kept to check StokesFFT against (tests, `capsflow bench fluid
// --scheme stokes-banded`); same interface as StokesFFT.
#include <memory>
#include <vector>

#include "fluid/banded.hpp"
#include "fluid/fft.hpp"
#include "fluid/operators.hpp"

namespace capsflow::fluid {

class StokesBanded {
public:
  StokesBanded(const Grid& g, double alpha, double beta, bool measure = true);
  // Refactorises only if (alpha, beta) changed.
  void set_coefficients(double alpha, double beta);
  // p is returned with zero mean. q (optional, cell-centred) must have zero mean.
  void solve(const MacField& f, MacField& u, Field& p, const Walls& walls = {}, const Field* q = nullptr);

  const Grid& grid() const { return g_; }
  double alpha() const { return alpha_; }
  double beta() const { return beta_; }
  // Time of the 7 FFTs of one solve alone (the floor), measured on the solver's own buffers.
  double fft_floor_seconds(int repeats = 5);
  std::size_t memory_bytes() const;

private:
  void factorise();
  // one mode on contiguous z-columns (cq may be null)
  void solve_mode(int mx, int my, cplx* cu, cplx* cv, cplx* cw, const cplx* cq, cplx* cp, std::vector<double>& work);
  void solve_mode0(const Walls& walls);

  Grid g_;
  double alpha_, beta_;
  PlaneFFT fft_;
  int nxh_;
  std::vector<BandedLU> lu_;  // one per distinct k^2: key mx + nxh*min(my, ny-my)
  CField fu_, fv_, fw_, fp_, fq_;
  std::vector<cplx> ex_, ey_;  // exp(i theta) per mode index
  bool have_q_ = false;
};

}  // namespace capsflow::fluid
