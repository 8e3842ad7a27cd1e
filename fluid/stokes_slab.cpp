#include "fluid/stokes_slab.hpp"

#include <algorithm>
#include <mutex>

#include <fftw3-mpi.h>
#include <mpi.h>

#include "common/error.hpp"
#include "common/profile.hpp"
#include "common/timer.hpp"
#include "fluid/fftw_lock.hpp"
#include "fluid/stokes_fft.hpp"

namespace capsflow::fluid {

namespace {
constexpr int kChunk = 2;  // planes per FFT chunk, as StokesFFT (the same plans per chunk)

void fftw_mpi_once() {
  static std::once_flag once;
  std::call_once(once, [] { fftw_mpi_init(); });
}

fftw_plan as_plan(void* p) { return static_cast<fftw_plan>(p); }
}  // namespace

StokesSlab::StokesSlab(const Grid& g, double alpha, double beta)
    : g_(g), alpha_(alpha), beta_(beta), nxh_(g.nx / 2 + 1) {
  int up = 0;
  MPI_Initialized(&up);
  if (!up) throw Error("StokesSlab: MPI is not running (start the program with mpirun)");
  int P = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &P);
  if (g.nz < 2 * P || g.ny < P)
    throw Error("flow.n: " + std::to_string(g.nz) + " planes over " + std::to_string(P) +
                " ranks leave fewer than 2 planes per rank (use fewer ranks or a larger grid)");
  if (g.plane() % 8 != 0) throw Error("flow.n: nx * ny must be a multiple of 8 in an MPI run (aligned slabs)");
  fftw_mpi_once();
  const ptrdiff_t n[2] = {g.nz, g.ny}, howmany = 2 * ptrdiff_t(nxh_);
  ptrdiff_t ln0 = 0, s0 = 0, ln1 = 0, s1 = 0;
  const ptrdiff_t alloc = fftw_mpi_local_size_many_transposed(2, n, howmany, FFTW_MPI_DEFAULT_BLOCK,
                                                              FFTW_MPI_DEFAULT_BLOCK, MPI_COMM_WORLD, &ln0, &s0, &ln1, &s1);
  if (ln0 < 2 || ln1 < 1) throw Error("flow.n: the slabs of " + std::to_string(P) + " ranks leave a rank without planes or rows");
  k0_ = int(s0), k1_ = int(s0 + ln0), m0_ = int(s1), m1_ = int(s1 + ln1);
  plane_start_.assign(P + 1, g.nz);
  std::vector<int> starts(P);
  MPI_Allgather(&k0_, 1, MPI_INT, starts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::copy(starts.begin(), starts.end(), plane_start_.begin());
  for (auto& x : slab_) x.assign(std::size_t(alloc / 2 + 1), cplx(0.0));
  for (auto& x : cols_) x.assign(std::size_t(alloc / 2 + 1), cplx(0.0));
  {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    double* a = reinterpret_cast<double*>(slab_[0].data());
    double* b = reinterpret_cast<double*>(cols_[0].data());
    // Transposed layouts on the rows' side ([k][my - m0][mx]: no local transposition), the input as
    // scratch, measured plans (a transpose only moves numbers: any plan gives the same bits).
    const unsigned flags = FFTW_MEASURE | FFTW_DESTROY_INPUT;
    fwd_ = fftw_mpi_plan_many_transpose(g.nz, g.ny, howmany, FFTW_MPI_DEFAULT_BLOCK, FFTW_MPI_DEFAULT_BLOCK, a, b,
                                        MPI_COMM_WORLD, flags | FFTW_MPI_TRANSPOSED_OUT);
    bwd_ = fftw_mpi_plan_many_transpose(g.ny, g.nz, howmany, FFTW_MPI_DEFAULT_BLOCK, FFTW_MPI_DEFAULT_BLOCK, b, a,
                                        MPI_COMM_WORLD, flags | FFTW_MPI_TRANSPOSED_IN);
  }
  if (!fwd_ || !bwd_) throw Error("StokesSlab: FFTW-MPI could not plan the transposes");
  fft_ = std::make_unique<PlaneFFT>(g, k1_ - k0_, false, false, kChunk);
  for (int m = 0; m < nxh_; ++m) kx2_.push_back(k2(m, g.nx, g.hx));
  for (int m = 0; m < g.ny; ++m) ky2_.push_back(k2(m, g.ny, g.hy));
  modes::DifferenceLanes d = modes::difference_lanes(g.nx, g.hx, g.ny, g.hy);
  dxr_ = std::move(d.dxr), dxs_ = std::move(d.dxs), gxr_ = std::move(d.gxr), gxs_ = std::move(d.gxs);
  dyr_ = std::move(d.dyr), dyi_ = std::move(d.dyi), gyr_ = std::move(d.gyr), gyi_ = std::move(d.gyi);
  modes::dz_lc_dz_bands(g.nz, g.hz, b0_, b1_, b2_);
  work_.resize(g.nz, nxh_);
}

StokesSlab::~StokesSlab() {
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  if (fwd_) fftw_destroy_plan(as_plan(fwd_));
  if (bwd_) fftw_destroy_plan(as_plan(bwd_));
}

// The rank's planes of f -> spectra by plane -> (transpose) spectra by row. A zero chunk (away
// from the bodies) has a zero transform.
void StokesSlab::transform_forward(const MacField& f) {
  const std::size_t pr = g_.plane(), ps = std::size_t(g_.ny) * nxh_;
  const int nc = fft_->chunks(), nk = k1_ - k0_;
  for (int comp = 0; comp < 3; ++comp) {
    const double* in = f[comp].data() + std::size_t(k0_) * pr;
    for (int c = 0; c < nc; ++c) {
      const std::size_t a = std::size_t(c) * kChunk, b = std::min<std::size_t>(a + kChunk, nk);
      if (all_zero(in + a * pr, in + b * pr)) std::fill(slab_[comp].begin() + a * ps, slab_[comp].begin() + b * ps, cplx(0.0));
      else fft_->forward_chunk(c, in, slab_[comp].data());
    }
  }
  const Timer t;
  for (int comp = 0; comp < 3; ++comp)
    fftw_mpi_execute_r2r(as_plan(fwd_), reinterpret_cast<double*>(slab_[comp].data()),
                         reinterpret_cast<double*>(cols_[comp].data()));
  split_.transpose += t.seconds();
}

// The rows [m0, m1), each with its whole z-column of modes: as StokesFFT's row pairs, row by row
// (the factors of row my are those of its key min(my, ny - my), as StokesFFT shares them).
void StokesSlab::solve_modes(const Walls& walls, double s) {
  const Grid& g = g_;
  const int nz = g.nz, ny = g.ny;
  const modes::Bands bands{nz,          nxh_,        1 / g.hz,    kx2_.data(), b0_.data(), b1_.data(),
                           b2_.data(),  dxr_.data(), dxs_.data(), gxr_.data(), gxs_.data()};
  const std::size_t plane = std::size_t(m1_ - m0_) * nxh_, stride = 2 * plane;  // [k][my - m0][mx] (stride in doubles)
  auto base = [&](CField& x, int my) { return reinterpret_cast<double*>(x.data() + std::size_t(my - m0_) * nxh_); };
  for (int my = m0_; my < m1_; ++my) {
    const int key = std::min(my, ny - my), first = my == 0 ? 1 : 0;
    if (my == 0)
      solve_mode0_column(g, alpha_, beta_, walls, s, {cols_[0].data(), cols_[1].data(), cols_[2].data(), cols_[3].data()},
                         nullptr, plane);
    modes::factorise(bands, alpha_, beta_, ky2_[key], s, first, work_);
    const modes::Row R{base(cols_[0], my), base(cols_[1], my), base(cols_[2], my), base(cols_[3], my), nullptr,
                       stride,             dyr_[my],           dyi_[my],           gyr_[my],           gyi_[my]};
    modes::solve_row(bands, beta_, s, work_, first, R);
  }
}

void StokesSlab::transform_backward(MacField& u, Field* p) {
  const Timer t;
  const int nf = p ? 4 : 3;
  for (int comp = 0; comp < nf; ++comp)
    fftw_mpi_execute_r2r(as_plan(bwd_), reinterpret_cast<double*>(cols_[comp].data()),
                         reinterpret_cast<double*>(slab_[comp].data()));
  split_.transpose += t.seconds();
  const std::size_t pr = g_.plane();
  for (int comp = 0; comp < nf; ++comp) {
    double* out = (comp < 3 ? u[comp].data() : p->data()) + std::size_t(k0_) * pr;
    for (int c = 0; c < fft_->chunks(); ++c) fft_->backward_chunk(c, slab_[comp].data(), out);
  }
  std::fill(u.w.begin(), u.w.begin() + pr, 0.0);  // the walls' faces (every rank: zero)
  std::fill(u.w.end() - pr, u.w.end(), 0.0);
}

void StokesSlab::solve(const MacField& f, MacField& u, Field* p, const Walls& walls) {
  const profile::Scope prof(profile::kFluid);
  if (u.u.size() != g_.size(Comp::U)) u = MacField(g_);
  if (p && p->size() != g_.cells()) p->assign(g_.cells(), 0.0);
  split_ = {};
  const Timer total;
  transform_forward(f);
  const Timer tm;
  solve_modes(walls, 1.0 / (double(g_.nx) * g_.ny));
  split_.modes = tm.seconds();
  transform_backward(u, p);
  split_.fft = total.seconds() - split_.modes - split_.transpose;
}

// Planes [a, b) of a whole-box array of planes from their owners (in place, one plane a datum).
void StokesSlab::gather_component(double* x, int a, int b) const {
  const int P = int(plane_start_.size()) - 1;
  std::vector<int> count(P), displ(P);
  for (int r = 0; r < P; ++r) {
    const int lo = std::max(a, plane_start_[r]), hi = std::min(b, plane_start_[r + 1]);
    count[r] = std::max(0, hi - lo);
    displ[r] = count[r] > 0 ? lo : 0;
  }
  MPI_Datatype plane;
  MPI_Type_contiguous(int(g_.plane()), MPI_DOUBLE, &plane);
  MPI_Type_commit(&plane);
  MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, x, count.data(), displ.data(), plane, MPI_COMM_WORLD);
  MPI_Type_free(&plane);
}

// Every rank sends each other rank the planes of its own that the other's ghost range holds.
void StokesSlab::ghosts_component(double* x, int width) const {
  const int P = int(plane_start_.size()) - 1;
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  auto overlap = [&](int owner, int reader, int& lo, int& hi) {
    const int r0 = plane_start_[reader], r1 = plane_start_[reader + 1];
    const int a = std::max(0, r0 - width), b = std::min(g_.nz, r1 + width);
    lo = std::max(a, plane_start_[owner]), hi = std::min(b, plane_start_[owner + 1]);
    if (owner == reader || hi < lo) hi = lo;
  };
  std::vector<int> sc(P), sd(P), rc(P), rd(P);
  int total = 0;
  for (int r = 0; r < P; ++r) {
    int lo, hi;
    overlap(me, r, lo, hi);
    sc[r] = hi - lo, sd[r] = total, total += hi - lo;
    overlap(r, me, lo, hi);
    rc[r] = hi - lo, rd[r] = lo;
  }
  const std::size_t pl = g_.plane();
  std::vector<double> send(std::size_t(total) * pl);
  for (int r = 0; r < P; ++r) {
    int lo, hi;
    overlap(me, r, lo, hi);
    std::copy(x + std::size_t(lo) * pl, x + std::size_t(hi) * pl, send.data() + std::size_t(sd[r]) * pl);
  }
  MPI_Datatype plane;
  MPI_Type_contiguous(int(pl), MPI_DOUBLE, &plane);
  MPI_Type_commit(&plane);
  MPI_Alltoallv(send.data(), sc.data(), sd.data(), plane, x, rc.data(), rd.data(), plane, MPI_COMM_WORLD);
  MPI_Type_free(&plane);
}

void StokesSlab::exchange_ghosts(MacField& u, int width) const {
  const profile::Scope prof(profile::kFluid);
  for (int c = 0; c < 3; ++c) ghosts_component(u[c].data(), width);  // (w: faces 0 and nz stay zero)
}

void StokesSlab::gather(MacField& u, int a, int b, Field* p) const {
  const profile::Scope prof(profile::kFluid);
  a = std::max(a, 0), b = std::min(b, g_.nz);
  if (b <= a) return;
  gather_component(u.u.data(), a, b);
  gather_component(u.v.data(), a, b);
  gather_component(u.w.data(), std::max(a, 1), std::min(b + 1, g_.nz));  // faces a..b (0, nz: walls)
  if (p) gather_component(p->data(), a, b);
}

}  // namespace capsflow::fluid
