#pragma once
// The per-mode solve of StokesWindow (equations in stokes_window.cpp) as a kernel on one spectral
// row (my fixed, all mx) of the window's planes, in place in the FFT's plane-major layout,
// vectorised over mx as the kernels of stokes_modes.hpp (per-mode coefficients stored twice, for
// the re and im lanes; AVX2 and baseline builds, chosen at run time, bitwise equal).
#include <cstddef>

#include "fluid/field.hpp"

namespace capsflow::fluid::window_modes {

// The window: nw cell planes (local j = 0..nw-1), nw + 1 face planes (l = 0..nw); faces lb..lt are
// interior (the others are walls, w = 0). Ends: ghost = the box's wall next to the window's end
// cell (odd ghost of Tc), else the exterior's condensed rows.
struct Shape {
  int nw = 0, n = 0;                 // planes, modes per row (nx/2 + 1)
  int lb = 0, lt = 0;                // interior faces
  bool ghost_lo = false, ghost_hi = false;  // k0 == 0, k1 == nz
  double ih = 0, c1 = 0, s = 0;      // 1/hz, -mu/hz^2, 1/(nx ny)
  const double *dxr, *dxs, *gxr, *gxs;  // D_x, G_x as (re, re) and (-im, im) per mx
};

// Factors of one key row (modes (mx, my) and (mx, ny - my)), made once per window; rows of 2n
// doubles (lanes duplicated).
struct KeyFactors {
  Field c0, ikap, ks;   // per mode: diagonal of Tc, 1/kappa, kappa s                (1 row each)
  Field invd, e, f;     // condensed M = L D L^T on the faces l (0 outside lb..lt)   (rows 0..nw+2)
  Field xb, xt;         // exterior faces next to the window: w_{-1} = -(xb0 w_0 + xb1 w_1),
                        // w_{nw+1} = -(xt0 w_nw + xt1 w_{nw-1})                     (2 rows each)
  Field ib, t;          // condensed Tc (eta): 1/pivot of the upward sweep, multipliers (rows 0..nw)
  void resize(int nw, int n);
  std::size_t bytes() const;
};

struct Row {
  double *u, *v, *w, *p;  // bases (plane 0, mode 0) of the row in the window's spectra
  std::size_t plane = 0;  // plane stride in doubles
  double dyr, dyi, gyr, gyi;
};

// Modes m0..n-1 of the row; on exit u, v, w, p hold the solution times s. work: (nw + 2) rows.
void solve_row(const Shape& S, const KeyFactors& F, double* work, int m0, const Row& R);

}  // namespace capsflow::fluid::window_modes
