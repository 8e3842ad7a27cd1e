#include "coupling/bodies/body_set.hpp"

#include <exception>
#include <vector>

#include "common/comm.hpp"
#include "common/error.hpp"
#include "common/profile.hpp"

namespace capsflow::coupling {

BodySet::BodySet(const Scene& s) {
  for (int b = 0; b < s.num_bodies(); ++b) bodies_.push_back(std::make_unique<Body>(s, b));
  index();
}

BodySet::BodySet(std::vector<std::unique_ptr<Body>> bodies) : bodies_(std::move(bodies)) { index(); }

// Offsets of the markers and the combined surface (node and element numbers shifted per body).
void BodySet::index() {
  if (bodies_.empty()) throw Error("a run needs at least one body");
  offsets_ = {0};
  for (const auto& b : bodies_) offsets_.push_back(offsets_.back() + b->num_markers());
  if (bodies_.size() == 1) {
    surface_ = bodies_[0]->surface();
    return;
  }
  Eigen::Index nodes = 0;
  for (const auto& b : bodies_) nodes += b->surface().num_nodes();
  surface_.x.resize(nodes, 3);
  surface_.elems.clear();
  Eigen::Index n0 = 0;
  for (const auto& b : bodies_) {
    const meshes::SurfaceMesh& m = b->surface();
    surface_.x.middleRows(n0, m.num_nodes()) = m.x;
    for (auto e : m.elems) {
      for (auto& v : e) v += static_cast<int>(n0);
      surface_.elems.push_back(e);
    }
    n0 += m.num_nodes();
  }
  surface_.source = "the bodies' surfaces";
}

Points BodySet::initial_markers() const {
  if (bodies_.size() == 1) return bodies_[0]->markers0();
  Points X(num_markers(), 3);
  for (int b = 0; b < size(); ++b) X.middleRows(offset(b), (*this)[b].num_markers()) = (*this)[b].markers0();
  return X;
}

Points BodySet::block(const Points& X, int b) const { return X.middleRows(offset(b), (*this)[b].num_markers()); }

void BodySet::set_block(Points& X, int b, const Points& Xb) const { X.middleRows(offset(b), Xb.rows()) = Xb; }

void BodySet::force(const Points& X, Points& F) {
  if (bodies_.size() == 1) {
    bodies_[0]->structure().force(X, F);
  } else if (comm::size() > 1) {
    distributed_force(X, F);
  } else {  // the bodies on the threads, each its own rows (the same numbers on any thread count)
    F.resize(X.rows(), 3);
    const int n = size();
    std::vector<std::exception_ptr> failed(static_cast<std::size_t>(n));
    const profile::Scope prof(profile::kShell);  // (the loop's wall time, not the threads' sum)
#pragma omp parallel for schedule(dynamic, 1)
    for (int b = 0; b < n; ++b) {
      const profile::Within within(profile::kShell);
      try {
        Points Fb;
        (*this)[b].structure().force(block(X, b), Fb);
        F.middleRows(offset(b), Fb.rows()) = Fb;
      } catch (...) {  // (no exception may leave a parallel region: the first body's is rethrown below)
        failed[static_cast<std::size_t>(b)] = std::current_exception();
      }
    }
    for (const std::exception_ptr& e : failed)
      if (e) std::rethrow_exception(e);
  }
  if (contact_) contact_->add_forces(X, F);
}

// An MPI run: body b on rank b mod P (its force and energy), the others' rows zero; the sum over
// the ranks gives every rank every row exactly (one value plus zeros).
void BodySet::distributed_force(const Points& X, Points& F) {
  const profile::Scope prof(profile::kShell);
  const int n = size(), P = comm::size(), me = comm::rank();
  F.setZero(X.rows(), 3);
  energies_.assign(std::size_t(n), 0.0);
  for (int b = me; b < n; b += P) {
    Points Fb;
    (*this)[b].structure().force(block(X, b), Fb);
    F.middleRows(offset(b), Fb.rows()) = Fb;
    energies_[std::size_t(b)] = (*this)[b].structure().last_energy();
  }
  comm::sum_in_place(F.data(), long(F.size()));
  comm::sum_in_place(energies_.data(), long(n));
}

const Eigen::SparseMatrix<double>* BodySet::stiffness(const Points& X) {
  if (bodies_.size() == 1) return bodies_[0]->structure().stiffness(X);
  std::vector<Eigen::Triplet<double>> t;
  for (int b = 0; b < size(); ++b) {
    const Eigen::SparseMatrix<double>* K = (*this)[b].structure().stiffness(block(X, b));
    if (!K) return nullptr;
    const Eigen::Index o = 3 * offset(b);
    for (int c = 0; c < K->outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(*K, c); it; ++it)
        t.emplace_back(static_cast<int>(it.row() + o), static_cast<int>(it.col() + o), it.value());
  }
  K_.resize(3 * num_markers(), 3 * num_markers());
  K_.setFromTriplets(t.begin(), t.end());
  return &K_;
}

void BodySet::surface_positions(const Points& X, Points& P) const {
  if (bodies_.size() == 1) return bodies_[0]->structure().surface_positions(X, P);
  P.resize(surface_.num_nodes(), 3);
  Eigen::Index n0 = 0;
  for (int b = 0; b < size(); ++b) {
    const Points Pb = (*this)[b].surface_positions(block(X, b));
    P.middleRows(n0, Pb.rows()) = Pb;
    n0 += Pb.rows();
  }
}

bool BodySet::element_tensions(const Points& X, std::vector<ElementTension>& out) const {
  if (bodies_.size() == 1) return bodies_[0]->structure().element_tensions(X, out);
  out.clear();
  std::vector<ElementTension> b;
  for (int k = 0; k < size(); ++k) {
    if (!(*this)[k].structure().element_tensions(block(X, k), b)) return false;
    out.insert(out.end(), b.begin(), b.end());
  }
  return true;
}

double BodySet::last_energy() const {
  double e = 0;
  if (!energies_.empty() && comm::size() > 1) {
    for (double x : energies_) e += x;
    return e;
  }
  for (const auto& b : bodies_) e += b->structure().last_energy();
  return e;
}

}  // namespace capsflow::coupling
