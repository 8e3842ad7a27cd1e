#include "fluid/stokes_modes.hpp"

#include <algorithm>

namespace capsflow::fluid::modes {

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define CAPSFLOW_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CAPSFLOW_CLONES
#endif

// The helpers pass vectors by value; they are internal and inlined, so the ABI note GCC gives
// for 32-byte vectors without -mavx does not apply.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace {
// (re, im) of two modes / of one mode; unaligned, may alias the double arrays
using v4 = double __attribute__((vector_size(32), aligned(8), may_alias));
using v2 = double __attribute__((vector_size(16), aligned(8), may_alias));
using v4i = long long __attribute__((vector_size(32)));
using v2i = long long __attribute__((vector_size(16)));

#define CAPSFLOW_INLINE inline __attribute__((always_inline))
CAPSFLOW_INLINE v4 swap_ri(v4 x) {
#if defined(__clang__)
  return __builtin_shufflevector(x, x, 1, 0, 3, 2);
#else
  return __builtin_shuffle(x, v4i{1, 0, 3, 2});
#endif
}
CAPSFLOW_INLINE v2 swap_ri(v2 x) {
#if defined(__clang__)
  return __builtin_shufflevector(x, x, 1, 0);
#else
  return __builtin_shuffle(x, v2i{1, 0});
#endif
}
template <class V>
CAPSFLOW_INLINE V ld(const double* p) {
  return *reinterpret_cast<const V*>(p);
}
template <class V>
CAPSFLOW_INLINE void st(double* p, V x) {
  *reinterpret_cast<V*>(p) = x;
}
template <class V>
CAPSFLOW_INLINE V pattern(double a, double b);  // (a, b, a, b)
template <>
CAPSFLOW_INLINE v4 pattern<v4>(double a, double b) {
  return v4{a, b, a, b};
}
template <>
CAPSFLOW_INLINE v2 pattern<v2>(double a, double b) {
  return v2{a, b};
}

// 1. r = s (Dx fu + Dy fv - Tc q) on the cells (in the p row); the rhs kappa s fw + Gz r of M w on
//    the faces and the forward substitution with L (in the w row; plane 0, the wall, set to 0).
// 2. back substitution for w (top down) and b = Dz w; one cell behind it p = -(Tc b + r) / kappa
//    and the bottom-up elimination of Tc u = s fu - Gx p (and v) in the u, v rows.
// 3. back substitution of the u, v tridiagonal solves (top down).
// Modes [i0/2, i1/2); ghosts of Tc odd at the walls: the neighbour term -c1 x_k.
template <class V>
CAPSFLOW_INLINE void row_kernel(const Bands& B, double beta, double s, Factors& F, const Row& R, int i0, int i1) {
  constexpr int L = sizeof(V) / sizeof(double), PF = 2;
  const int nz = B.nz, n2 = 2 * B.n;
  const std::size_t P = R.plane;
  const double ih = B.ih, c1 = -beta * ih * ih;
  const V DYS = pattern<V>(-R.dyi, R.dyi), GYS = pattern<V>(-R.gyi, R.gyi);
  const double *c0 = F.c0.data(), *ikap = F.ikap.data(), *ks = F.ks.data();
  auto frow = [n2](const Field& x, int k) { return x.data() + std::size_t(k) * n2; };
  double* bz = F.bz.data();
  const double* zero = frow(F.e, 0);  // factor row 0 is zero

  for (int i = i0; i < i1; i += L) st<V>(R.w + i, V{});
  for (int k = 0; k < nz; ++k) {
    const std::size_t o = k * P;
    const double *fu = R.u + o, *fv = R.v + o;
    double* r = R.p + o;
    if (k + PF < nz)  // rows PF planes ahead: the strided rows escape the hardware prefetcher
      for (int i = i0; i < i1; i += 8) {
        __builtin_prefetch(fu + PF * P + i);
        __builtin_prefetch(fv + PF * P + i);
        __builtin_prefetch(R.w + o + PF * P + i);
        __builtin_prefetch(r + PF * P + i, 1);
        if (R.q) __builtin_prefetch(R.q + o + PF * P + i);
      }
    for (int i = i0; i < i1; i += L) {
      const V a = ld<V>(fu + i), b = ld<V>(fv + i);
      V x = a * ld<V>(B.dxr + i) + swap_ri(a) * ld<V>(B.dxs + i) + b * R.dyr + swap_ri(b) * DYS;
      if (R.q) {
        const double* q = R.q + o;
        const double* qm = k > 0 ? q - P : q;
        const double* qp = k + 1 < nz ? q + P : q;
        const double sm = k > 0 ? c1 : -c1, sp = k + 1 < nz ? c1 : -c1;
        x -= ld<V>(c0 + i) * ld<V>(q + i) + sm * ld<V>(qm + i) + sp * ld<V>(qp + i);
      }
      st<V>(r + i, x * s);
    }
    if (k == 0) continue;
    double* y = R.w + o;
    const double *rm = r - P, *y1 = y - P, *y2 = k >= 2 ? y - 2 * P : zero;
    const double *ek = frow(F.e, k), *fk = frow(F.f, k);
    for (int i = i0; i < i1; i += L)
      st<V>(y + i, ld<V>(ks + i) * ld<V>(y + i) + (ld<V>(r + i) - ld<V>(rm + i)) * ih - ld<V>(ek + i) * ld<V>(y1 + i) -
                       ld<V>(fk + i) * ld<V>(y2 + i));
  }

  auto cell = [&](int k) {
    const double* bk = bz + std::size_t(k) * n2;
    const double* bm = k > 0 ? bk - n2 : bk;
    const double* bp = k + 1 < nz ? bk + n2 : bk;
    const double sm = k > 0 ? c1 : -c1, sp = k + 1 < nz ? c1 : -c1;
    const std::size_t o = k * P;
    double *p = R.p + o, *fu = R.u + o, *fv = R.v + o;
    const double* zu1 = k + 1 < nz ? fu + P : zero;
    const double* zv1 = k + 1 < nz ? fv + P : zero;
    const double* ibk = frow(F.ib, k);
    for (int i = i0; i < i1; i += L) {
      const V x = -(ld<V>(c0 + i) * ld<V>(bk + i) + sm * ld<V>(bm + i) + sp * ld<V>(bp + i) + ld<V>(p + i)) *
                  ld<V>(ikap + i);
      st<V>(p + i, x);
      const V gx = x * ld<V>(B.gxr + i) + swap_ri(x) * ld<V>(B.gxs + i), gy = x * R.gyr + swap_ri(x) * GYS;
      st<V>(fu + i, (s * ld<V>(fu + i) - gx - c1 * ld<V>(zu1 + i)) * ld<V>(ibk + i));
      st<V>(fv + i, (s * ld<V>(fv + i) - gy - c1 * ld<V>(zv1 + i)) * ld<V>(ibk + i));
    }
  };
  for (int j = nz - 1; j >= 1; --j) {
    double* w = R.w + j * P;
    const double* w1 = j + 1 < nz ? w + P : zero;
    const double* w2 = j + 2 < nz ? w + 2 * P : zero;
    const double *e1 = frow(F.e, j + 1), *f2 = frow(F.f, j + 2), *idj = frow(F.invd, j);
    double* b = bz + std::size_t(j) * n2;
    for (int i = i0; i < i1; i += L) {
      const V x1 = ld<V>(w1 + i), x = ld<V>(w + i) * ld<V>(idj + i) - ld<V>(e1 + i) * x1 - ld<V>(f2 + i) * ld<V>(w2 + i);
      st<V>(w + i, x);
      st<V>(b + i, (x1 - x) * ih);
    }
    if (j + 1 < nz) cell(j + 1);
  }
  for (int i = i0; i < i1; i += L) st<V>(bz + i, ld<V>(R.w + P + i) * ih);
  cell(1);
  cell(0);

  for (int k = 1; k < nz; ++k) {
    const std::size_t o = k * P;
    double *fu = R.u + o, *fv = R.v + o;
    const double* tk = frow(F.t, k);
    for (int i = i0; i < i1; i += L) {
      st<V>(fu + i, ld<V>(fu + i) - ld<V>(tk + i) * ld<V>(fu - P + i));
      st<V>(fv + i, ld<V>(fv + i) - ld<V>(tk + i) * ld<V>(fv - P + i));
    }
  }
}
}  // namespace

void Factors::resize(int nz, int n) {
  const std::size_t n2 = 2 * std::size_t(n);
  for (Field* x : {&c0, &ikap, &ks}) x->assign(n2, 0.0);
  for (Field* x : {&invd, &e, &f}) x->assign((nz + 2) * n2, 0.0);
  for (Field* x : {&ib, &t}) x->assign((nz + 1) * n2, 0.0);
  bz.assign(nz * n2, 0.0);
}

std::size_t Factors::bytes() const {
  std::size_t b = 0;
  for (const Field* x : {&c0, &ikap, &ks, &invd, &e, &f, &ib, &t, &bz}) b += x->size() * sizeof(double);
  return b;
}

// M = kappa sigma I + (alpha + 2 beta kappa) Lf + beta Dz^T Lc Dz = L D L^T, L unit lower with
// L(j,j-1) = e_j, L(j,j-2) = f_j. With m1_j = M(j,j+1), m2_j = M(j,j+2):
//   f_j = m2_{j-2} / d_{j-2},  e_j = (m1_{j-1} - m2_{j-2} e_{j-1}) / d_{j-1},
//   d_j = M(j,j) - e_j (m1_{j-1} - m2_{j-2} e_{j-1}) - f_j m2_{j-2}.
// Tc (diagonal c0, minus c1 on each wall row for the odd ghost) eliminated from the bottom:
//   beta_k = d_k - c1 t_{k+1},  t_k = c1 / beta_k.
CAPSFLOW_CLONES void factorise(const Bands& B, double al, double be, double ky2, double s, int m0, Factors& F) {
  const int nz = B.nz, n = B.n, n2 = 2 * n;
  const double ih2 = B.ih * B.ih, c1 = -be * ih2;
  std::vector<double> kap(n), d1(n), d2(n), e1(n);  // kappa; 1/d_{j-1}, 1/d_{j-2}, e_{j-1}
  for (int m = m0; m < n; ++m) {
    kap[m] = B.kx2[m] + ky2;
    F.c0[2 * m] = F.c0[2 * m + 1] = al + be * kap[m] + 2 * be * ih2;
    F.ikap[2 * m] = F.ikap[2 * m + 1] = 1 / kap[m];
    F.ks[2 * m] = F.ks[2 * m + 1] = kap[m] * s;
  }
  for (int j = 1; j < nz; ++j) {
    const double lf1 = j >= 2 ? -ih2 : 0.0;  // Lf(j-1, j)
    const double B0 = B.b0[j], B1 = B.b1[j - 1], B2 = j >= 2 ? B.b2[j - 2] : 0.0;
    double* __restrict ej = F.e.data() + j * n2;
    double* __restrict fj = F.f.data() + j * n2;
    double* __restrict idj = F.invd.data() + j * n2;
    for (int m = m0; m < n; ++m) {
      const double a1 = al + 2 * be * kap[m];
      const double mm0 = kap[m] * (al + be * kap[m]) + 2 * a1 * ih2 + be * B0;
      const double m1 = a1 * lf1 + be * B1, m2 = be * B2;
      const double ff = m2 * d2[m], g1 = m1 - m2 * e1[m], ee = g1 * d1[m];
      const double id = 1 / (mm0 - ee * g1 - ff * m2);
      ej[2 * m] = ej[2 * m + 1] = ee;
      fj[2 * m] = fj[2 * m + 1] = ff;
      idj[2 * m] = idj[2 * m + 1] = id;
      d2[m] = d1[m];
      d1[m] = id;
      e1[m] = ee;
    }
  }
  std::fill(d1.begin(), d1.end(), 0.0);  // now t_{k+1}
  for (int k = nz - 1; k >= 0; --k) {
    const double dc = -c1 * ((k == 0) + (k == nz - 1));
    double* __restrict ibk = F.ib.data() + k * n2;
    double* __restrict tk = F.t.data() + k * n2;
    for (int m = m0; m < n; ++m) {
      const double ibm = 1 / (F.c0[2 * m] + dc - c1 * d1[m]);
      ibk[2 * m] = ibk[2 * m + 1] = ibm;
      tk[2 * m] = tk[2 * m + 1] = d1[m] = c1 * ibm;
    }
  }
}

CAPSFLOW_CLONES void solve_row(const Bands& B, double beta, double s, Factors& F, int m0, const Row& R) {
  const int i0 = 2 * m0, i1 = 2 * B.n, i4 = i0 + 4 * ((i1 - i0) / 4);
  row_kernel<v4>(B, beta, s, F, R, i0, i4);
  if (i4 < i1) row_kernel<v2>(B, beta, s, F, R, i4, i1);
}

}  // namespace capsflow::fluid::modes
