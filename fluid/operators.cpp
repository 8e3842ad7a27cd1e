#include "fluid/operators.hpp"
#include "fluid/threads.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fluid/viscosity.hpp"

namespace capsflow::fluid {

void divergence(const Grid& g, const MacField& u, Field& div) {
  div.assign(g.cells(), 0.0);
#pragma omp parallel for num_threads(threads())
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t n = g.idx(i, j, k);
        div[n] = (u.u[g.idx(g.ip(i), j, k)] - u.u[n]) / g.hx + (u.v[g.idx(i, g.jp(j), k)] - u.v[n]) / g.hy +
                 (u.w[g.idx(i, j, k + 1)] - u.w[n]) / g.hz;
      }
}

void gradient(const Grid& g, const Field& p, MacField& gp) {
  if (gp.u.size() != g.size(Comp::U)) gp = MacField(g);
#pragma omp parallel for num_threads(threads())
  for (int k = 0; k <= g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t n = g.idx(i, j, k);
        if (k < g.nz) {
          gp.u[n] = (p[n] - p[g.idx(g.im(i), j, k)]) / g.hx;
          gp.v[n] = (p[n] - p[g.idx(i, g.jm(j), k)]) / g.hy;
        }
        gp.w[n] = (k == 0 || k == g.nz) ? 0.0 : (p[n] - p[g.idx(i, j, k - 1)]) / g.hz;
      }
}

void viscous(const Grid& g, const Field* mu, double mu0, const MacField& u, const Walls& walls, MacField& out,
             ViscPart part, double scale, bool accumulate) {
  if (!mu) return viscous(g, static_cast<const EdgeMu*>(nullptr), mu0, u, walls, out, part, scale, accumulate);
  EdgeMu e;
  e.build(g, *mu);
  viscous(g, &e, mu0, u, walls, out, part, scale, accumulate);
}

void viscous(const Grid& g, const EdgeMu* mu, double mu0, const MacField& u, const Walls& walls, MacField& out,
             ViscPart part, double scale, bool accumulate) {
  if (out.u.size() != g.size(Comp::U)) out = MacField(g);
  const MuStencil m{g, mu, mu0};
  const double cg = part == ViscPart::Transpose ? 0.0 : 1.0;  // weight of the grad u part
  const double ct = part == ViscPart::Grad ? 0.0 : 1.0;       // weight of the (grad u)^T part
  const double hx2 = g.hx * g.hx, hy2 = g.hy * g.hy, hz2 = g.hz * g.hz;
  const double hxy = g.hx * g.hy, hxz = g.hx * g.hz, hyz = g.hy * g.hz;
  const int nz = g.nz;
  auto U = [&](int i, int j, int k) { return u.u[g.idx(i, j, k)]; };
  auto V = [&](int i, int j, int k) { return u.v[g.idx(i, j, k)]; };
  auto W = [&](int i, int j, int k) { return u.w[g.idx(i, j, k)]; };
  auto put = [&](Field& f, std::size_t n, double val) { f[n] = accumulate ? f[n] + scale * val : scale * val; };
#pragma omp parallel for num_threads(threads())
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const int ip = g.ip(i), im = g.im(i), jp = g.jp(j), jm = g.jm(j);
        const std::size_t n = g.idx(i, j, k);
        if (k < nz) {
          // u at (i hx, (j+1/2) hy, cell k)
          const double uc = U(i, j, k);
          const double uxx = (m.c(i, j, k) * (U(ip, j, k) - uc) - m.c(im, j, k) * (uc - U(im, j, k))) / hx2;
          const double dzt = k + 1 < nz ? (U(i, j, k + 1) - uc) / g.hz : 2 * (walls.u_top - uc) / g.hz;
          const double dzb = k > 0 ? (uc - U(i, j, k - 1)) / g.hz : 2 * (uc - walls.u_bottom) / g.hz;
          const double mxy1 = m.xy(i, jp, k), mxy0 = m.xy(i, j, k);
          const double mxz1 = m.xz(i, j, k + 1), mxz0 = m.xz(i, j, k);
          const double gu = uxx + (mxy1 * (U(i, jp, k) - uc) - mxy0 * (uc - U(i, jm, k))) / hy2 +
                            (mxz1 * dzt - mxz0 * dzb) / g.hz;
          const double tu = uxx + (mxy1 * (V(i, jp, k) - V(im, jp, k)) - mxy0 * (V(i, j, k) - V(im, j, k))) / hxy +
                            (mxz1 * (W(i, j, k + 1) - W(im, j, k + 1)) - mxz0 * (W(i, j, k) - W(im, j, k))) / hxz;
          put(out.u, n, cg * gu + ct * tu);
          // v at ((i+1/2) hx, j hy, cell k)
          const double vc = V(i, j, k);
          const double vyy = (m.c(i, j, k) * (V(i, jp, k) - vc) - m.c(i, jm, k) * (vc - V(i, jm, k))) / hy2;
          const double vzt = k + 1 < nz ? (V(i, j, k + 1) - vc) / g.hz : -2 * vc / g.hz;
          const double vzb = k > 0 ? (vc - V(i, j, k - 1)) / g.hz : 2 * vc / g.hz;
          const double nxy1 = m.xy(ip, j, k), nxy0 = m.xy(i, j, k);
          const double myz1 = m.yz(i, j, k + 1), myz0 = m.yz(i, j, k);
          const double gv = (nxy1 * (V(ip, j, k) - vc) - nxy0 * (vc - V(im, j, k))) / hx2 + vyy +
                            (myz1 * vzt - myz0 * vzb) / g.hz;
          const double tv = (nxy1 * (U(ip, j, k) - U(ip, jm, k)) - nxy0 * (U(i, j, k) - U(i, jm, k))) / hxy + vyy +
                            (myz1 * (W(i, j, k + 1) - W(i, jm, k + 1)) - myz0 * (W(i, j, k) - W(i, jm, k))) / hyz;
          put(out.v, n, cg * gv + ct * tv);
        }
        // w at ((i+1/2) hx, (j+1/2) hy, face k)
        if (k == 0 || k == nz) {
          if (!accumulate) out.w[n] = 0.0;
          continue;
        }
        const double wc = W(i, j, k);
        const double wzz = (m.c(i, j, k) * (W(i, j, k + 1) - wc) - m.c(i, j, k - 1) * (wc - W(i, j, k - 1))) / hz2;
        const double mx1 = m.xz(ip, j, k), mx0 = m.xz(i, j, k);
        const double my1 = m.yz(i, jp, k), my0 = m.yz(i, j, k);
        const double gw = (mx1 * (W(ip, j, k) - wc) - mx0 * (wc - W(im, j, k))) / hx2 +
                          (my1 * (W(i, jp, k) - wc) - my0 * (wc - W(i, jm, k))) / hy2 + wzz;
        const double tw = (mx1 * (U(ip, j, k) - U(ip, j, k - 1)) - mx0 * (U(i, j, k) - U(i, j, k - 1))) / hxz +
                          (my1 * (V(i, jp, k) - V(i, jp, k - 1)) - my0 * (V(i, j, k) - V(i, j, k - 1))) / hyz + wzz;
        put(out.w, n, cg * gw + ct * tw);
      }
}

void advection(const Grid& g, const MacField& u, MacField& out) {
  if (out.u.size() != g.size(Comp::U)) out = MacField(g);
  const int nz = g.nz;
  auto U = [&](int i, int j, int k) { return u.u[g.idx(i, j, k)]; };
  auto V = [&](int i, int j, int k) { return u.v[g.idx(i, j, k)]; };
  auto W = [&](int i, int j, int k) { return u.w[g.idx(i, j, k)]; };
#pragma omp parallel for num_threads(threads())
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const int ip = g.ip(i), im = g.im(i), jp = g.jp(j), jm = g.jm(j);
        const std::size_t n = g.idx(i, j, k);
        if (k < nz) {
          // x-momentum: d(uu)/dx + d(vu)/dy + d(wu)/dz; flux of wu is zero on walls (w = 0)
          const double ue = 0.5 * (U(i, j, k) + U(ip, j, k)), uw = 0.5 * (U(im, j, k) + U(i, j, k));
          const double fn = 0.5 * (U(i, j, k) + U(i, jp, k)) * 0.5 * (V(im, jp, k) + V(i, jp, k));
          const double fs = 0.5 * (U(i, jm, k) + U(i, j, k)) * 0.5 * (V(im, j, k) + V(i, j, k));
          const double ft = k + 1 < nz ? 0.5 * (U(i, j, k) + U(i, j, k + 1)) * 0.5 * (W(im, j, k + 1) + W(i, j, k + 1)) : 0.0;
          const double fb = k > 0 ? 0.5 * (U(i, j, k - 1) + U(i, j, k)) * 0.5 * (W(im, j, k) + W(i, j, k)) : 0.0;
          out.u[n] = (ue * ue - uw * uw) / g.hx + (fn - fs) / g.hy + (ft - fb) / g.hz;
          // y-momentum
          const double vn = 0.5 * (V(i, j, k) + V(i, jp, k)), vs = 0.5 * (V(i, jm, k) + V(i, j, k));
          const double ge = 0.5 * (V(i, j, k) + V(ip, j, k)) * 0.5 * (U(ip, jm, k) + U(ip, j, k));
          const double gw = 0.5 * (V(im, j, k) + V(i, j, k)) * 0.5 * (U(i, jm, k) + U(i, j, k));
          const double gt = k + 1 < nz ? 0.5 * (V(i, j, k) + V(i, j, k + 1)) * 0.5 * (W(i, jm, k + 1) + W(i, j, k + 1)) : 0.0;
          const double gb = k > 0 ? 0.5 * (V(i, j, k - 1) + V(i, j, k)) * 0.5 * (W(i, jm, k) + W(i, j, k)) : 0.0;
          out.v[n] = (ge - gw) / g.hx + (vn * vn - vs * vs) / g.hy + (gt - gb) / g.hz;
        }
        if (k == 0 || k == nz) {
          out.w[n] = 0.0;
          continue;
        }
        // z-momentum at face k
        const double he = 0.5 * (W(i, j, k) + W(ip, j, k)) * 0.5 * (U(ip, j, k - 1) + U(ip, j, k));
        const double hw = 0.5 * (W(im, j, k) + W(i, j, k)) * 0.5 * (U(i, j, k - 1) + U(i, j, k));
        const double hn = 0.5 * (W(i, j, k) + W(i, jp, k)) * 0.5 * (V(i, jp, k - 1) + V(i, jp, k));
        const double hs = 0.5 * (W(i, jm, k) + W(i, j, k)) * 0.5 * (V(i, j, k - 1) + V(i, j, k));
        const double wt = 0.5 * (W(i, j, k) + W(i, j, k + 1)), wb = 0.5 * (W(i, j, k - 1) + W(i, j, k));
        out.w[n] = (he - hw) / g.hx + (hn - hs) / g.hy + (wt * wt - wb * wb) / g.hz;
      }
}

double cfl_dt(const Grid& g, const MacField& u, double cfl) {
  const double um = u.max_abs();
  if (um == 0) return std::numeric_limits<double>::infinity();
  return cfl * std::min({g.hx, g.hy, g.hz}) / um;
}

}  // namespace capsflow::fluid
