#include "fluid/stokes_window_modes.hpp"

#include "fluid/simd_lanes.hpp"
#include "fluid/stokes_modes.hpp"

namespace capsflow::fluid::window_modes {

namespace {
using namespace lanes;

// 1. Upward over the cells j: r = s (Dx fu + Dy fv) (in the p row), eta = s (Gy fu - Gx fv) with
//    the upward sweep of the condensed Tc (in the u row); the rhs kappa s fw + Gz r of M w on the
//    faces and the forward substitution with L (in the w row).
// 2. Downward: back substitution for w, b = Dz w on the cells (work row j + 1), with the
//    exterior's faces next to the window from the condensed rows (or the walls' ghosts).
// 3. Downward over the cells: p = -(Tc b + r) / kappa, the back substitution for eta, and with
//    a = -b: u = -(Gx a + Dy eta) / kappa, v = (Dx eta - Gy a) / kappa.
CAPSFLOW_INLINE void row_kernel(const Shape& S, const KeyFactors& F, double* work, int m0, const Row& R) {
  const int nw = S.nw, n2 = 2 * S.n, i0 = 2 * m0, i4 = i0 + 4 * ((n2 - i0) / 4);
  auto modes = [&](auto&& body) CAPSFLOW_LAMBDA_INLINE {
    for (int i = i0; i < i4; i += 4) body(v4{}, i);
    if (i4 < n2) body(v2{}, i4);
  };
  const std::size_t P = R.plane;
  const double ih = S.ih, c1 = S.c1, s = S.s;
  const v4 DYS = pattern<v4>(-R.dyi, R.dyi), GYS = pattern<v4>(-R.gyi, R.gyi);
  const double *c0 = F.c0.data(), *ikap = F.ikap.data(), *ks = F.ks.data();
  auto frow = [n2](const Field& x, int k) { return x.data() + std::size_t(k) * n2; };
  const double* zero = frow(F.e, nw + 2);  // a zero factor row
  double* b = work + n2;                   // b_j at b + j n2, j = -1..nw

  // 1. upward
  auto face_up = [&](int l, const double* r, const double* rm) CAPSFLOW_LAMBDA_INLINE {
    double* y = R.w + l * P;
    if (l < S.lb || l > S.lt) {
      modes([&](auto tag, int i) CAPSFLOW_LAMBDA_INLINE { st(y + i, decltype(tag){}); });
      return;
    }
    const double* y1 = l - 1 >= S.lb ? y - P : zero;
    const double* y2 = l - 2 >= S.lb ? y - 2 * P : zero;
    const double *el = frow(F.e, l), *fl = frow(F.f, l);
    modes([&](auto tag, int i) CAPSFLOW_LAMBDA_INLINE {
      using V = decltype(tag);
      st(y + i, ld<V>(ks + i) * ld<V>(y + i) + (ld<V>(r + i) - ld<V>(rm + i)) * ih - ld<V>(el + i) * ld<V>(y1 + i) -
                    ld<V>(fl + i) * ld<V>(y2 + i));
    });
  };
  constexpr int PF = 2;  // prefetch distance in planes (the strided rows escape the hardware prefetcher)
  for (int j = 0; j < nw; ++j) {
    const std::size_t o = j * P;
    double *fu = R.u + o, *fv = R.v + o, *r = R.p + o;
    if (j + PF < nw)
      for (int i = i0; i < n2; i += 8) {
        __builtin_prefetch(fu + PF * P + i, 1);
        __builtin_prefetch(fv + PF * P + i);
        __builtin_prefetch(R.w + o + PF * P + i, 1);
        __builtin_prefetch(r + PF * P + i, 1);
      }
    const double* em = j > 0 ? fu - P : zero;
    const double* ibj = frow(F.ib, j);
    modes([&](auto tag, int i) CAPSFLOW_LAMBDA_INLINE {
      using V = decltype(tag);
      const V a = ld<V>(fu + i), c = ld<V>(fv + i);
      const V x = a * ld<V>(S.dxr + i) + swap_ri(a) * ld<V>(S.dxs + i) + c * R.dyr + swap_ri(c) * lo<V>(DYS);
      const V gya = a * R.gyr + swap_ri(a) * lo<V>(GYS), gxc = c * ld<V>(S.gxr + i) + swap_ri(c) * ld<V>(S.gxs + i);
      st(r + i, x * s);
      st(fu + i, ((gya - gxc) * s - c1 * ld<V>(em + i)) * ld<V>(ibj + i));
    });
    face_up(j, r, j > 0 ? r - P : zero);
  }
  face_up(nw, zero, R.p + (nw - 1) * P);

  // 2. downward: w, then b = Dz w
  for (int l = S.lt; l >= S.lb; --l) {
    double* w = R.w + l * P;
    const double* w1 = l + 1 <= S.lt ? w + P : zero;
    const double* w2 = l + 2 <= S.lt ? w + 2 * P : zero;
    const double *e1 = frow(F.e, l + 1), *f2 = frow(F.f, l + 2), *idl = frow(F.invd, l);
    modes([&](auto tag, int i) CAPSFLOW_LAMBDA_INLINE {
      using V = decltype(tag);
      st(w + i, ld<V>(w + i) * ld<V>(idl + i) - ld<V>(e1 + i) * ld<V>(w1 + i) - ld<V>(f2 + i) * ld<V>(w2 + i));
    });
  }
  for (int j = nw - 1; j >= 0; --j) {  // b on the window's cells; the back substitution for eta
    const double* w = R.w + j * P;
    double* bj = b + std::size_t(j) * n2;
    double* eta = R.u + j * P;
    const double* ep = j + 1 < nw ? eta + P : zero;
    const double* tj = frow(F.t, j + 1);
    modes([&](auto tag, int i) CAPSFLOW_LAMBDA_INLINE {
      using V = decltype(tag);
      st(bj + i, (ld<V>(w + P + i) - ld<V>(w + i)) * ih);
      st(eta + i, ld<V>(eta + i) - ld<V>(tj + i) * ld<V>(ep + i));
    });
  }
  {
    const double *w0 = R.w, *w1 = nw >= 1 ? R.w + P : zero, *wt = R.w + nw * P, *wt1 = R.w + (nw - 1) * P;
    const double *xb0 = frow(F.xb, 0), *xb1 = frow(F.xb, 1), *xt0 = frow(F.xt, 0), *xt1 = frow(F.xt, 1);
    double *bm = b - n2, *bt = b + std::size_t(nw) * n2;
    const double *b0 = b, *bt1 = b + std::size_t(nw - 1) * n2;
    modes([&](auto tag, int i) CAPSFLOW_LAMBDA_INLINE {
      using V = decltype(tag);
      if (S.ghost_lo)
        st(bm + i, -ld<V>(b0 + i));
      else  // (w_0 - w_{-1}) / hz
        st(bm + i, (ld<V>(w0 + i) + (ld<V>(xb0 + i) * ld<V>(w0 + i) + ld<V>(xb1 + i) * ld<V>(w1 + i))) * ih);
      if (S.ghost_hi)
        st(bt + i, -ld<V>(bt1 + i));
      else  // (w_{nw+1} - w_nw) / hz
        st(bt + i, (-(ld<V>(xt0 + i) * ld<V>(wt + i) + ld<V>(xt1 + i) * ld<V>(wt1 + i)) - ld<V>(wt + i)) * ih);
    });
  }

  // 3. over the cells
  for (int j = nw - 1; j >= 0; --j) {
    const std::size_t o = j * P;
    double *u = R.u + o, *v = R.v + o, *p = R.p + o;
    const double *bk = b + std::size_t(j) * n2, *bm = bk - n2, *bp = bk + n2;
    modes([&](auto tag, int i) CAPSFLOW_LAMBDA_INLINE {
      using V = decltype(tag);
      const V bj = ld<V>(bk + i), ik = ld<V>(ikap + i), et = ld<V>(u + i), a = -bj;
      st(p + i, -(ld<V>(c0 + i) * bj + c1 * ld<V>(bm + i) + c1 * ld<V>(bp + i) + ld<V>(p + i)) * ik);
      const V gxa = a * ld<V>(S.gxr + i) + swap_ri(a) * ld<V>(S.gxs + i), dye = et * R.dyr + swap_ri(et) * lo<V>(DYS);
      const V dxe = et * ld<V>(S.dxr + i) + swap_ri(et) * ld<V>(S.dxs + i), gya = a * R.gyr + swap_ri(a) * lo<V>(GYS);
      st(u + i, -(gxa + dye) * ik);
      st(v + i, (dxe - gya) * ik);
    });
  }
}

#ifdef CAPSFLOW_HAVE_AVX2_KERNELS
__attribute__((target("avx2"))) void solve_row_avx2(const Shape& S, const KeyFactors& F, double* work, int m0, const Row& R) {
  row_kernel(S, F, work, m0, R);
}
#endif
}  // namespace

void KeyFactors::resize(int nw, int n) {
  const std::size_t n2 = 2 * std::size_t(n);
  for (Field* x : {&c0, &ikap, &ks}) x->assign(n2, 0.0);
  for (Field* x : {&invd, &e, &f}) x->assign((nw + 3) * n2, 0.0);
  for (Field* x : {&xb, &xt}) x->assign(2 * n2, 0.0);
  for (Field* x : {&ib, &t}) x->assign((nw + 1) * n2, 0.0);
}

std::size_t KeyFactors::bytes() const {
  std::size_t b = 0;
  for (const Field* x : {&c0, &ikap, &ks, &invd, &e, &f, &xb, &xt, &ib, &t}) b += x->size() * sizeof(double);
  return b;
}

void solve_row(const Shape& S, const KeyFactors& F, double* work, int m0, const Row& R) {
#ifdef CAPSFLOW_HAVE_AVX2_KERNELS
  if (modes::avx2_kernels()) return solve_row_avx2(S, F, work, m0, R);
#endif
  row_kernel(S, F, work, m0, R);
}

}  // namespace capsflow::fluid::window_modes
