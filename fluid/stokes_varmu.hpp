#pragma once
// Exact variable-viscosity (unsteady) Stokes solve on the MAC grid:
//     alpha u - beta div(mu [grad u + grad u^T]) + G p = f,   D u = 0,   u = walls,
// by restarted GMRES on the full (u, p) system, right-preconditioned by the exact uniform-viscosity
// solve StokesFFT(alpha, beta mu_ref). The initial guess is the preconditioned rhs (it carries the
// wall velocities); the Krylov correction has homogeneous walls.
#include <memory>

#include <Eigen/Dense>

#include "fluid/stokes_fft.hpp"
#include "fluid/viscosity.hpp"

namespace capsflow::fluid {

struct KrylovOptions {
  enum class Method { CG, GMRES };
  // CG: preconditioned conjugate gradients on the divergence-free subspace (the uniform solve maps
  // any residual to a divergence-free field and is symmetric positive definite there; A_mu is SPD
  // there too), short recurrences. GMRES: restarted, on the full (u, p) system.
  Method method = Method::CG;
  double tol = 1e-8;    // CG: on sqrt(r.M r / r0.M r0); GMRES: ||r|| / ||r_0||, Euclidean, all rows
  int restart = 30;
  int max_iter = 300;
  double mu_ref = 0;    // preconditioner viscosity; 0: sqrt(min mu * max mu)
};

struct KrylovReport {
  int iterations = 0;
  double rel_residual = 0;
  bool converged = false;
};

class StokesVarMu {
public:
  StokesVarMu(const Grid& g, double alpha, double beta, const KrylovOptions& opt = {}, bool measure = true);
  void set_coefficients(double alpha, double beta);
  void set_viscosity(const Field& mu);  // cell-centred; picks mu_ref, refactorises if it changed
  // guess: start from the given (u, p) (e.g. the previous time step) instead of the uniform solve.
  KrylovReport solve(const MacField& f, MacField& u, Field& p, const Walls& walls = {}, bool guess = false);
  const KrylovReport& last() const { return last_; }
  double mu_ref() const { return mu_ref_; }
  StokesFFT& preconditioner() { return pre_; }
  std::size_t memory_bytes() const {
    std::size_t b = std::size_t(V_.size() + 6 * x_.size() + 3 * mu_.c.size() + tp_.size() + tq_.size()) * sizeof(double);
    for (const MacField* f : {&tu_, &tr_, &tg_, &cr_, &cz_, &cd_, &cq_, &best_}) b += 3 * f->u.size() * sizeof(double);
    return b + pre_.memory_bytes();
  }

private:
  KrylovReport solve_gmres(const MacField& f, MacField& u, Field& p, const Walls& walls, bool guess);
  KrylovReport solve_cg(const MacField& f, MacField& u, Field& p, const Walls& walls, bool guess);
  void apply_velocity(const MacField& x, const Walls& walls, MacField& y);  // y = alpha x - beta S_mu x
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
  KrylovReport last_;
  MacField tu_, tr_, tg_, cr_, cz_, cd_, cq_, best_;
  Field tp_, tq_;
  Eigen::MatrixXd V_;  // Krylov basis, (restart + 1) vectors of all unknowns
  Eigen::VectorXd r0_, x_, w_, z_, b_, res_;
};

}  // namespace capsflow::fluid
