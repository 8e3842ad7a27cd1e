#pragma once
// The exact Stokes solve of StokesFFT distributed over the ranks of an MPI job in slabs of
// z-planes. Each rank owns the cell planes [k0, k1) (and the w faces k0 .. k1 - 1; the walls' faces
// are zero on every rank): it transforms them in x and y, FFTW-MPI transposes the spectra so that
// it owns whole z-columns of the rows my in [m0, m1) (stored [k][my - m0][mx]), solves those modes (the same kernels and
// factors as StokesFFT) and transposes back. The slabs are FFTW's default blocks (ceil(nz / P)).
// Fields are whole-box arrays on every rank (memory as in the serial run): a solve reads f on the
// rank's own planes and writes u there; gather() copies planes from their owners to every rank.
// Nothing is summed across ranks, so the velocity is bitwise the same for any number of ranks,
// and bitwise StokesFFT's where the plane chunks coincide (tested).
#include <memory>
#include <vector>

#include "fluid/fft.hpp"
#include "fluid/operators.hpp"
#include "fluid/stokes_modes.hpp"

namespace capsflow::fluid {

class StokesSlab {
public:
  StokesSlab(const Grid& g, double alpha, double beta);  // every rank of MPI_COMM_WORLD; throws without MPI
  ~StokesSlab();
  StokesSlab(const StokesSlab&) = delete;
  StokesSlab& operator=(const StokesSlab&) = delete;

  void set_coefficients(double alpha, double beta) { alpha_ = alpha, beta_ = beta; }  // (nothing stored per mode)
  int k0() const { return k0_; }  // this rank's cell planes [k0, k1)
  int k1() const { return k1_; }
  int m0() const { return m0_; }  // this rank's spectral rows [m0, m1)
  int m1() const { return m1_; }
  const Grid& grid() const { return g_; }
  // u on this rank's planes (p too, if given) for f on them; the other planes are not touched.
  void solve(const MacField& f, MacField& u, Field* p, const Walls& walls = {});
  // Cell planes [a, b) of u, v (and p) and the w faces a .. b from their owners to every rank.
  void gather(MacField& u, int a, int b, Field* p = nullptr) const;
  // The `width` planes (cells of u, v; faces of w) on either side of this rank's from their owners.
  void exchange_ghosts(MacField& u, int width) const;
  // Seconds in the last solve: plane FFTs, transposes, mode solves (this rank).
  struct Split {
    double fft = 0, transpose = 0, modes = 0;
  };
  const Split& last_split() const { return split_; }

private:
  void transform_forward(const MacField& f);
  void solve_modes(const Walls& walls, double s);
  void transform_backward(MacField& u, Field* p);
  void gather_component(double* x, int a, int b) const;
  void ghosts_component(double* x, int width) const;

  Grid g_;
  double alpha_, beta_;
  int nxh_ = 0, k0_ = 0, k1_ = 0, m0_ = 0, m1_ = 0;
  std::unique_ptr<PlaneFFT> fft_;  // the rank's planes, chunks of 2 as StokesFFT
  CField slab_[4], cols_[4];       // spectra of u, v, w, p: the planes' [k - k0][my][mx], the rows' [k][my - m0][mx]
  void* fwd_ = nullptr;            // FFTW-MPI transposes: planes -> rows, rows -> planes
  void* bwd_ = nullptr;
  std::vector<double> kx2_, ky2_, b0_, b1_, b2_, dyr_, dyi_, gyr_, gyi_;
  Field dxr_, dxs_, gxr_, gxs_;
  modes::Factors work_;
  std::vector<int> plane_start_;  // cell planes of every rank: [plane_start_[r], plane_start_[r + 1])
  Split split_;
};

}  // namespace capsflow::fluid
