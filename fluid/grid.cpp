#include "fluid/grid.hpp"

#include "common/error.hpp"

namespace capsflow::fluid {

Grid::Grid(int nx_, int ny_, int nz_, double lx_, double ly_, double lz_)
    : nx(nx_), ny(ny_), nz(nz_), lx(lx_), ly(ly_), lz(lz_) {
  if (nx < 2 || ny < 2 || nz < 2 || nx % 2 || ny % 2)
    throw Error("fluid::Grid: need even nx, ny >= 2 and nz >= 2");
  if (!(lx > 0 && ly > 0 && lz > 0)) throw Error("fluid::Grid: box lengths must be positive");
  hx = lx / nx;
  hy = ly / ny;
  hz = lz / nz;
}

std::array<double, 3> Grid::pos(Comp c, int i, int j, int k) const {
  const double xi = (i + (c == Comp::U ? 0.0 : 0.5)) * hx;
  const double yj = (j + (c == Comp::V ? 0.0 : 0.5)) * hy;
  const double zk = z0() + (k + (c == Comp::W ? 0.0 : 0.5)) * hz;
  return {xi, yj, zk};
}

}  // namespace capsflow::fluid
