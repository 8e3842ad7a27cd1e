#pragma once
// Exact variable-viscosity (unsteady) Stokes solve on the MAC grid:
//     alpha u - beta div(mu [grad u + grad u^T]) + G p = f,   D u = 0,   u = walls,
// by Krylov iterations preconditioned by the exact uniform-viscosity solve StokesFFT. Two methods:
//   Local (default): GMRES on the local defect. With the preconditioner M^{-1} (below), the
//     preconditioned operator is A M^{-1} = I + N M^{-1}, where the defect N = A - M vanishes
//     wherever mu equals the exterior viscosity mu_ref on a face's stencil. The Krylov vectors
//     then differ from the right-hand side only on the faces E near the capsule: GMRES runs on
//     vectors of |E| entries (its orthogonalisation costs nothing), one uniform solve per
//     iteration, and its residual is the true residual of the full system.
//     Scaling::Viscosity: M^{-1}(r, q) = (u, s pi) with A_ref u + G pi = r / s_f, D u = q,
//       s = mu / mu_ref at cells, s_f its average on a face: the momentum residual divided by the
//       viscosity and the pressure multiplied by it (the viscosity-weighted pressure Schur
//       complement of large-contrast Stokes solvers). Inside the capsule (mu = lambda) the defect
//       vanishes too (for alpha = 0), so only the interface layer is left.
//     Scaling::Uniform: M = A_ref (the uniform solve at mu_ref).
//     Warm start: e0 = -N(X_prev), the defect of the previous solution under the current viscosity
//     (at the solution e = -N(X)), so the first residual measures the change between the solves.
//     With set_extrapolation(r) the caller extrapolates the last two solutions instead,
//     X_prev = (1 + r) X_1 - r X_0 (r: the new state's step over the last one's), which cuts the
//     first residual from O(dt) to O(dt^2) along a trajectory; N is affine, so e0 is the same
//     combination of the two defects.
//   GMRES: restarted GMRES on the full (u, p) system, right-preconditioned by A_ref (full-size
//     vectors; the tests' independent check of Local).
#include <iosfwd>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "fluid/stokes_fft.hpp"
#include "fluid/stokes_window.hpp"
#include "fluid/viscosity.hpp"

namespace capsflow::fluid {

struct GmresCycle;  // gmres_cycle.hpp

struct KrylovOptions {
  enum class Method { Local, GMRES };
  enum class Scaling { Viscosity, Uniform };  // Local only
  Method method = Method::Local;
  Scaling scaling = Scaling::Viscosity;
  // GMRES: ||r|| / ||r_0||, Euclidean, all rows; Local: ||r|| / ||d||, r the full-system residual,
  // d the driving (f and the defect of the walls' Couette flow), 2-norms
  double tol = 1e-8;
  int restart = 30;     // Local: at least 100 (its vectors are small)
  int max_iter = 300;
  double mu_ref = 0;    // preconditioner viscosity; 0: GMRES sqrt(min mu * max mu), Local the
                        // exterior viscosity (mu of the first cell, on the wall z = -Lz/2)
};

struct KrylovReport {
  int iterations = 0;   // preconditioned iterations (one uniform solve each)
  int solves = 0;       // uniform solves in all (Local: iterations + 2, 1 if the first residual is
                        // small enough, + 1 per restart; GMRES: iterations + cycles, + 1 without a guess)
  double rel_residual = 0;
  double first_residual = 0;  // Local: the relative residual of the (warm) start, before the iterations
  bool converged = false;
};

class StokesSlab;

class StokesVarMu {
public:
  StokesVarMu(const Grid& g, double alpha, double beta, const KrylovOptions& opt = {}, bool measure = true);
  ~StokesVarMu();
  // An MPI run (Local method): every uniform solve by StokesSlab over the ranks, whole box, its
  // result gathered to every rank (so the iterations are the serial whole-box ones, bit for bit).
  void distribute();
  void set_coefficients(double alpha, double beta);
  void set_viscosity(const Field& mu);  // cell-centred; picks mu_ref, refactorises if it changed
  // Local: mu differs from mu_ref only on the cell planes [k0, k1) (the previous field: on its own
  // planes); only the planes of either are read (viscosity at cells and edges, the defect region).
  void set_viscosity(const Field& mu, int k0, int k1);
  // guess: warm start. GMRES starts from the given (u, p); Local from its own previous solution
  // (the given u, p are not read).
  KrylovReport solve(const MacField& f, MacField& u, Field& p, const Walls& walls = {}, bool guess = false);
  void set_tolerance(double tol) { opt_.tol = tol; }
  // Local: the next warm start extrapolates the last two solutions of the same kind,
  // (1 + r) X_1 - r X_0 (0: the last one; unused after a cold solve). Holds for one solve.
  void set_extrapolation(double r) { extrap_ = r; }
  // Hint for the next solve only: f vanishes off the planes [k0, k1) (cells; w: faces k0..k1-1).
  void set_source_planes(int k0, int k1) { src_k0_ = k0, src_k1_ = k1; }
  // Local, steady (alpha = 0): the caller reads u, p only on the cells k0 <= k < k1 (and w on the
  // faces k0..k1). Every uniform solve then runs on a window of planes (StokesWindow) holding them
  // and the defect's faces with their stencils, unless it would span most of the box.
  // (0, 0): the whole box (default). Planes outside the window are left as they were.
  void set_output_window(int k0, int k1);
  bool windowed() const { return windowed_; }
  bool row_pruned() const { return windowed_ && ey1_ > ey0_; }  // window solves' FFTs on E's rows only
  const KrylovOptions& options() const { return opt_; }
  // Local: the faces of the defect (|E|) and the warm-start state, for checkpoints.
  std::size_t local_faces() const { return E_.size(); }
  void save_warm_state(std::ostream& os) const;
  void load_warm_state(std::istream& is);
  void clear_warm_state();
  const KrylovReport& last() const { return last_; }
  double mu_ref() const { return mu_ref_; }
  StokesFFT& preconditioner() { return pre_; }
  std::size_t memory_bytes() const {
    std::size_t b = std::size_t(V_.size() + 6 * x_.size() + 3 * mu_.c.size() + tp_.size() + tq_.size()) * sizeof(double);
    for (const MacField* f : {&tu_, &tr_, &tg_, &src_, &du_, &uprev_, &uprev2_})
      b += 3 * f->u.size() * sizeof(double);
    b += (s_.size() + pi_.size() + dpi_.size() + pprev_.size() + pprev2_.size()) * sizeof(double) + E_.size() * (sizeof(Face) + 2 * sizeof(double));
    b += std::size_t(Vl_.size()) * sizeof(double);
    return b + pre_.memory_bytes();
  }

private:
  struct Face {  // a momentum unknown of the defect region
    int comp, i, j, k;
    std::size_t n;  // index in its component's field
    double sf;      // s averaged on the face (1 for Scaling::Uniform)
  };
  KrylovReport solve_local(const MacField& f, MacField& u, Field& p, const Walls& walls, bool warm);
  std::pair<int, int> solve_planes() const;                                  // planes a uniform solve writes
  Eigen::VectorXd warm_defect(const Walls& walls, bool warm) const;          // e0
  void first_solve(const MacField& f, const Eigen::VectorXd& e0, const Walls& walls, MacField& u, Field& p);  // Z
  double driving_norm2(const MacField& f, const Walls& walls);               // ||d||^2
  double local_cycle(GmresCycle& C, const Eigen::VectorXd& r, Eigen::VectorXd& res, double rn, double target,
                     Eigen::VectorXd& de, KrylovReport& rep);
  void add_correction(const Eigen::VectorXd& de, MacField& u, Field& p);    // X = Z + M^{-1} de
  void keep_solution(const MacField& u, const Field& p, bool warm);          // for the warm start
  bool covers_defect(int k0, int k1) const;  // a solution on planes [k0, k1) holds what N reads
  void build_local();                                                         // E, s from mu
  void mark_near(int lo[3], int hi[3]);
  void collect_faces(const int lo[3], const int hi[3]);
  void face_bounds();
  // M^{-1} of v on E; unless full, u and p are right only where the defect reads them (E's rows +- 1)
  void apply_minv(const Eigen::VectorXd& v, MacField& u, Field& p, bool full = false);
  void defect(const MacField& u, const Field& p, const Walls& walls, Eigen::VectorXd& out) const;  // N on E
  void scale_pressure(Field& p) const;                                       // p = s pi
  // A_ref, window or box; src vanishing off the planes [sk0, sk1) (if sk0 < sk1: see StokesWindow::solve)
  void slab_solve(const MacField& src, MacField& u, Field& p, const Walls& walls);
  void uniform_solve(const MacField& src, MacField& u, Field& p, const Walls& walls, int sk0 = 0, int sk1 = 0, bool rows = false);
  void choose_window();
  KrylovReport solve_gmres(const MacField& f, MacField& u, Field& p, const Walls& walls, bool guess);
  void gmres_residual(const MacField& f, const MacField& u, const Field& p, const Walls& walls);  // r0_
  double gmres_cycle(GmresCycle& C, double rn, double target, KrylovReport& rep);
  void apply(const double* x, double* y);    // y = A x (homogeneous walls)
  void precond(const double* r, double* z);  // z = M^{-1} r
  void unpack(const double* x, MacField& u, Field& p) const;
  void pack(const MacField& u, const Field& p, double* x) const;

  Grid g_;
  double alpha_, beta_;
  KrylovOptions opt_;
  EdgeMu mu_;
  double mu_ref_ = 1;
  StokesFFT pre_;
  bool measure_ = true;  // FFTW_MEASURE for the plans made later (window); false: reproducible across processes
  KrylovReport last_;
  MacField tu_, tr_, tg_;
  Field tp_, tq_;
  Eigen::MatrixXd V_;  // Krylov basis, (restart + 1) vectors of all unknowns
  Eigen::VectorXd r0_, x_, w_, z_, b_, res_;
  // Local
  Field mu_cells_;
  std::vector<Face> E_;
  std::vector<std::size_t> scaled_cells_;  // cells with s != 1
  std::vector<char> near_;                 // cells with mu != mu_ref within one cell
  std::vector<std::size_t> near_list_;
  Field s_;                                // s at cells (Viscosity scaling)
  MacField src_, du_, uprev_, uprev2_;     // source (zero off E), correction field, last two solutions
  Field pi_, dpi_, pprev_, pprev2_;
  bool have_prev_ = false, have_prev2_ = false;
  double extrap_ = 0;                      // the next warm start's extrapolation (set_extrapolation)
  int src_k0_ = 0, src_k1_ = 0;            // the next source's planes (set_source_planes; empty: all)
  int mu_k0_ = 0, mu_k1_ = -1;
  long mu_version_ = 0, couette_version_ = -1;  // the Couette flow's defect, cached per viscosity field
  double couette_walls_[2] = {0, 0}, couette_ref2_ = 0;  // planes where mu may differ from mu_ref (-1: the whole box)
  int out_k0_ = 0, out_k1_ = 0, ek0_ = 0, ek1_ = 0;  // requested window, planes of E
  int ey0_ = 0, ey1_ = 0;                             // rows (y) of E if they do not wrap (else ey1_ = 0)
  int prev_k0_ = 0, prev_k1_ = 0;                   // planes the previous solution is valid on
  int prev2_k0_ = 0, prev2_k1_ = 0;                 // and the one before it
  bool windowed_ = false;
  std::unique_ptr<StokesSlab> slab_;  // an MPI run's uniform solves
  std::unique_ptr<StokesWindow> win_;
  Eigen::MatrixXd Vl_;                     // local Krylov basis
};

}  // namespace capsflow::fluid
