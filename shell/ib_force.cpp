#include "shell/ib_force.hpp"
#include "shell/parallel.hpp"

#include <cmath>

#include "common/error.hpp"

namespace capsflow::shell {

IBForceMethod parse_ib_force_method(const std::string& s) {
  if (s == "nodal") return IBForceMethod::Nodal;
  if (s == "paper") return IBForceMethod::Paper;
  throw Error("force method: expected nodal or paper, got '" + s + "'");
}

IBForceEvaluator::IBForceEvaluator(const ShellModel& model) : model_(model), rule_(meshes::triangle_rule(4)) {
  const meshes::P2Basis b;
  for (const auto& q : rule_.points) basis_.push_back(b.eval(q.xi1, q.xi2));
}

void IBForceEvaluator::element_areas(const Points& x, std::vector<double>& S) const {
  const auto& elems = model_.reference().elems;
  const int ne = static_cast<int>(elems.size());
  S.resize(ne);
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
  for (int e = 0; e < ne; ++e) {
    double s = 0;
    for (std::size_t k = 0; k < rule_.points.size(); ++k) {
      Eigen::Vector3d a1 = Eigen::Vector3d::Zero(), a2 = Eigen::Vector3d::Zero();
      for (int I = 0; I < 6; ++I) {
        a1 += basis_[k].dN[0][I] * x.row(elems[e][I]).transpose();
        a2 += basis_[k].dN[1][I] * x.row(elems[e][I]).transpose();
      }
      s += rule_.points[k].w * a1.cross(a2).norm();
    }
    S[e] = s;
  }
}

void IBForceEvaluator::evaluate(const Points& x, IBForceMethod method, IBForce& out) const {
  const auto& elems = model_.reference().elems;
  const int nn = model_.num_nodes(), ne = static_cast<int>(elems.size());
  out.energy = model_.internal_force(x, fint_);
  element_areas(x, S_);
  out.area.assign(nn, 0.0);
  for (int e = 0; e < ne; ++e)
    for (int a = 0; a < 6; ++a) out.area[elems[e][a]] += S_[e] / 6.0;
  out.force.resize(nn, 3);
  out.density.resize(nn, 3);
  if (method == IBForceMethod::Nodal) {
    out.force = -fint_;
    for (int i = 0; i < nn; ++i) out.density.row(i) = out.force.row(i) / out.area[i];
    return;
  }
  // eq. (66): S_I = total area of the elements containing node I (6 x lumped area)
  out.density.setZero();
  std::vector<double> wsum(nn, 0.0);
  for (int e = 0; e < ne; ++e) {
    Eigen::RowVector3d fE = Eigen::RowVector3d::Zero();
    for (int a = 0; a < 6; ++a) fE -= fint_.row(elems[e][a]) * S_[e] / (6.0 * out.area[elems[e][a]]);
    const Eigen::RowVector3d dens = fE / S_[e];
    // angle weights: interior angle of the vertex triangle at vertex nodes, pi at mid-edge nodes
    for (int a = 0; a < 6; ++a) {
      double theta = M_PI;
      if (a < 3) {
        const Eigen::Vector3d p = x.row(elems[e][a]), q = x.row(elems[e][(a + 1) % 3]), r = x.row(elems[e][(a + 2) % 3]);
        theta = std::acos(std::clamp((q - p).normalized().dot((r - p).normalized()), -1.0, 1.0));
      }
      out.density.row(elems[e][a]) += theta * dens;
      wsum[elems[e][a]] += theta;
    }
  }
  for (int i = 0; i < nn; ++i) {
    out.density.row(i) /= wsum[i];
    out.force.row(i) = out.density.row(i) * out.area[i];
  }
}

}  // namespace capsflow::shell
