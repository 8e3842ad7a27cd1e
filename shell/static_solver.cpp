#include "shell/static_solver.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

#include <Eigen/CholmodSupport>

#include "shell/cholmod_options.hpp"
#include <Eigen/UmfPackSupport>

#include "common/error.hpp"
#include "common/timer.hpp"

namespace capsflow::shell {

namespace {
using Vec = Eigen::VectorXd;
Eigen::Map<Vec> flat(Points& p) { return {p.data(), p.size()}; }
}  // namespace

struct StaticSolver::Linear {
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> llt;
  bool llt_analyzed = false;
  Eigen::UmfPackLU<SparseMatrix> lu;
  bool lu_analyzed = false;
  // LU of A with the symbolic analysis reused (the pattern never changes)
  bool factorize_lu(const SparseMatrix& A) {
    if (!lu_analyzed) {
      lu.analyzePattern(A);
      lu_analyzed = true;
    }
    lu.factorize(A);
    return lu.info() == Eigen::Success;
  }
};

std::vector<int> rigid_body_dofs(const Points& x) {
  Eigen::Index top = 0, bottom = 0, side = 0;
  x.col(2).maxCoeff(&top);
  x.col(2).minCoeff(&bottom);
  x.col(0).maxCoeff(&side);
  if (top == bottom || side == top || side == bottom)
    throw Error("rigid_body_dofs: cannot pick three distinct support nodes (degenerate geometry)");
  return {3 * int(top), 3 * int(top) + 1, 3 * int(top) + 2, 3 * int(bottom), 3 * int(bottom) + 1, 3 * int(side) + 1};
}

StaticSolver::StaticSolver(const ShellBody& model, std::vector<int> fixed_dofs)
    : model_(model), volume_(model.make_volume()), fixed_(model.num_dofs(), 0), lin_(std::make_unique<Linear>()) {
  for (int d : fixed_dofs) {
    if (d < 0 || d >= model.num_dofs()) throw Error("fixed dof " + std::to_string(d) + " out of range");
    fixed_[d] = 1;
  }
}

StaticSolver::~StaticSolver() = default;

double StaticSolver::residual(const Points& x, double pressure, Points& R) const {
  Points g;
  model_.internal_force(x, R);
  const double fscale = R.cwiseAbs().maxCoeff();
  double gscale = 0;
  if (pressure != 0) {
    volume_->gradient(x, g);
    R -= pressure * g;
    gscale = std::abs(pressure) * g.cwiseAbs().maxCoeff();
  }
  auto r = flat(R);
  for (Eigen::Index i = 0; i < r.size(); ++i)
    if (fixed_[i]) r[i] = 0;
  const double scale = std::max({fscale, gscale, 1e-300});
  return r.cwiseAbs().maxCoeff() / scale;
}

NewtonReport StaticSolver::solve(Points& x, StaticLoad& load, const NewtonOptions& opt) {
  Timer timer;
  NewtonReport rep;
  const int n = model_.num_dofs();
  const bool vol = load.control == LoadControl::Volume;
  double p = load.control == LoadControl::None ? 0.0 : load.pressure;
  Points f, g, R;
  auto log = [&](const std::string& s) {
    if (opt.log) *opt.log << s << std::endl;
  };
  // Evaluates residual, constraint and scales at (x, p).
  auto evaluate = [&](const Points& y, double q, double& rel, double& c) {
    model_.internal_force(y, f);
    double V = 0;
    if (load.control == LoadControl::None) g.setZero(y.rows(), 3);  // open surfaces: no volume
    else V = volume_->gradient(y, g);
    R = f - q * g;
    if (load.dead) R -= *load.dead;
    auto r = flat(R);
    for (int i = 0; i < n; ++i)
      if (fixed_[i]) r[i] = 0;
    const double dscale = load.dead ? load.dead->cwiseAbs().maxCoeff() : 0.0;
    const double scale = std::max({f.cwiseAbs().maxCoeff(), std::abs(q) * g.cwiseAbs().maxCoeff(), dscale, 1e-300});
    rel = r.cwiseAbs().maxCoeff() / scale;
    c = vol ? (V - load.volume) / load.volume : 0.0;
    rep.volume = V;
    return std::sqrt(r.squaredNorm() / (scale * scale) + c * c);
  };
  double rel = 0, c = 0;
  double merit = evaluate(x, p, rel, c);
  for (int it = 0;; ++it) {
    rep.history.push_back(std::max(rel, std::abs(c)));
    {
      std::ostringstream s;
      s << "  newton " << std::setw(2) << it << ": |R|/scale = " << std::scientific << std::setprecision(3) << rel;
      if (vol) s << "  |dV|/V = " << std::abs(c);
      if (load.control != LoadControl::None) s << "  p = " << std::setprecision(8) << p;
      log(s.str());
    }
    if (rel <= opt.rtol && std::abs(c) <= opt.rtol) {
      rep.converged = true;
      rep.iterations = it;
      break;
    }
    if (it == opt.max_iterations) {
      rep.iterations = it;
      rep.message = "Newton did not converge in " + std::to_string(it) + " iterations (|R|/scale = " +
                    std::to_string(rel) + ")";
      break;
    }
    // Jacobian A = K - p H with identity rows/columns on fixed dofs
    SparseMatrix A = model_.tangent(x);
    if (p != 0) A -= p * volume_->hessian(x);
    for (int col = 0; col < n; ++col)
      for (SparseMatrix::InnerIterator itr(A, col); itr; ++itr)
        if (fixed_[itr.row()] || fixed_[col]) itr.valueRef() = itr.row() == col ? 1.0 : 0.0;
    Vec gf = flat(g);
    for (int i = 0; i < n; ++i)
      if (fixed_[i]) gf[i] = 0;
    const Vec rhs = -flat(R);
    Vec dx;
    double dp = 0;
    if (!lin_->llt_analyzed) {
      configure_cholmod(lin_->llt.cholmod());  // nested dissection; quiet (not-SPD is handled below)
      lin_->llt.analyzePattern(A);
      lin_->llt_analyzed = true;
    }
    lin_->llt.factorize(A);
    const bool spd = lin_->llt.info() == Eigen::Success;
    if (spd && !vol) {
      dx = lin_->llt.solve(rhs);
    } else if (spd && vol) {  // block elimination of the bordered system
      const Vec y1 = lin_->llt.solve(rhs), y2 = lin_->llt.solve(gf);
      dp = (-c * load.volume - gf.dot(y1)) / gf.dot(y2);
      dx = y1 + dp * y2;
    } else if (lin_->factorize_lu(A)) {  // indefinite (past a limit point): LU, then as above
      if (!vol) {
        dx = lin_->lu.solve(rhs);
      } else {
        const Vec y1 = lin_->lu.solve(rhs), y2 = lin_->lu.solve(gf);
        dp = (-c * load.volume - gf.dot(y1)) / gf.dot(y2);
        dx = y1 + dp * y2;
      }
    } else if (!vol) {
      rep.iterations = it;
      rep.message = "singular tangent (a limit point under pressure control? use volume control)";
      break;
    } else {  // A singular (exactly at a limit point): LU of the bordered [A -g; -g^T 0]
      std::vector<Eigen::Triplet<double>> t;
      t.reserve(A.nonZeros() + 2 * n + 1);
      for (int col = 0; col < n; ++col)
        for (SparseMatrix::InnerIterator itr(A, col); itr; ++itr) t.emplace_back(itr.row(), col, itr.value());
      for (int i = 0; i < n; ++i)
        if (gf[i] != 0) t.emplace_back(i, n, -gf[i]), t.emplace_back(n, i, -gf[i]);
      SparseMatrix B(n + 1, n + 1);
      B.setFromTriplets(t.begin(), t.end());
      Vec b(n + 1);
      b.head(n) = rhs;
      b[n] = c * load.volume;
      Eigen::UmfPackLU<SparseMatrix> blu(B);
      if (blu.info() != Eigen::Success) {
        rep.iterations = it;
        rep.message = "singular bordered system under volume control";
        break;
      }
      const Vec sol = blu.solve(b);
      dx = sol.head(n);
      dp = sol[n];
    }
    // backtracking line search on the scaled residual norm
    double alpha = 1.0;
    Points x0 = x;
    const double p0 = p;
    double trial = 0;
    for (int bt = 0;; ++bt) {
      flat(x) = flat(x0) + alpha * dx;
      p = p0 + alpha * dp;
      trial = evaluate(x, p, rel, c);
      if (std::isfinite(trial) && (trial < (1 - 1e-4 * alpha) * merit || bt == opt.max_backtracks)) break;
      alpha *= 0.5;
    }
    if (!std::isfinite(trial)) {
      x = x0;
      p = p0;
      rep.iterations = it;
      rep.message = "Newton step produced a non-finite state (inverted element?)";
      break;
    }
    if (alpha < 1) log("    line search: step " + std::to_string(alpha));
    merit = trial;
  }
  if (load.control != LoadControl::None) load.pressure = p;
  rep.pressure = p;
  rep.residual = rel;
  rep.energy = model_.energy(x);
  rep.seconds = timer.seconds();
  return rep;
}

}  // namespace capsflow::shell
