#pragma once
// fluid::Grid — the MAC (staggered) grid on [0,Lx]x[0,Ly]x[-Lz/2,Lz/2], periodic in x,y, walls at
// z = ±Lz/2. Layout (x fastest): index(i,j,k) = i + nx*(j + ny*k).
//   p, mu, psi : cell centres  ((i+1/2)hx, (j+1/2)hy, z0+(k+1/2)hz), k = 0..nz-1
//   u          : x-faces       ( i     hx, (j+1/2)hy, z0+(k+1/2)hz), k = 0..nz-1
//   v          : y-faces       ((i+1/2)hx,  j     hy, z0+(k+1/2)hz), k = 0..nz-1
//   w          : z-faces       ((i+1/2)hx, (j+1/2)hy, z0+ k     hz), k = 0..nz (k = 0, nz: walls, w = 0)
#include <array>
#include <cstddef>

namespace capsflow::fluid {

enum class Comp { U = 0, V = 1, W = 2, P = 3 };

struct Grid {
  int nx = 0, ny = 0, nz = 0;
  double lx = 1, ly = 1, lz = 1;
  double hx = 1, hy = 1, hz = 1;

  Grid() = default;
  Grid(int nx_, int ny_, int nz_, double lx_, double ly_, double lz_);

  double z0() const { return -0.5 * lz; }
  std::size_t cells() const { return std::size_t(nx) * ny * nz; }
  std::size_t plane() const { return std::size_t(nx) * ny; }
  // Number of stored values of a component (w includes its two wall planes).
  std::size_t size(Comp c) const { return c == Comp::W ? plane() * (nz + 1) : cells(); }
  std::size_t idx(int i, int j, int k) const { return std::size_t(i) + std::size_t(nx) * (j + std::size_t(ny) * k); }
  int ip(int i) const { return i + 1 == nx ? 0 : i + 1; }  // periodic neighbours
  int im(int i) const { return i == 0 ? nx - 1 : i - 1; }
  int jp(int j) const { return j + 1 == ny ? 0 : j + 1; }
  int jm(int j) const { return j == 0 ? ny - 1 : j - 1; }
  // Physical position of unknown (i,j,k) of component c (see the table above).
  std::array<double, 3> pos(Comp c, int i, int j, int k) const;
};

}  // namespace capsflow::fluid
