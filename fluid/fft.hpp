#pragma once
// Batched 2D real-to-complex FFTs over the z-planes of a grid field (FFTW; plans made once).
// Spectral layout: index (k*ny + my)*(nx/2+1) + mx (plane-major), or with zfast
// ((my*(nx/2+1) + mx)*planes + k: each mode's z-column contiguous; measured slower overall for
// the Stokes solve — 1.2x at 64^3, 2.5x at 128^3 for the FFTs — so StokesFFT uses plane-major).
// Transforms are unnormalised (FFTW).
#include <complex>
#include <cstddef>
#include <vector>

#include "fluid/field.hpp"
#include "fluid/threads.hpp"

namespace capsflow::fluid {

using cplx = std::complex<double>;
using CField = std::vector<cplx, AlignedAllocator<cplx>>;


class PlaneFFT {
public:
  PlaneFFT(const Grid& g, int planes, bool measure = true, bool zfast = false);
  ~PlaneFFT();
  PlaneFFT(const PlaneFFT&) = delete;
  PlaneFFT& operator=(const PlaneFFT&) = delete;

  int nxh() const { return nxh_; }
  std::size_t spectral_size() const { return std::size_t(planes_) * ny_ * nxh_; }
  void forward(const double* in, cplx* out) const;  // planes*nx*ny reals -> spectrum
  void backward(cplx* in, double* out) const;       // spectrum (destroyed) -> reals, times nx*ny

private:
  int nx_, ny_, nxh_, planes_;
  void* fwd_ = nullptr;
  void* bwd_ = nullptr;
};

// Wave number squared of the 3-point second difference: 4 sin^2(pi m / n) / h^2.
double k2(int m, int n, double h);

}  // namespace capsflow::fluid
