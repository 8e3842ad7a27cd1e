#pragma once
// The bodies of a run as one Structure for the flow: their markers stacked in body order (body b
// owns rows [offset(b), offset(b) + markers(b))), forces and stiffness block by block (plus the
// contact forces, which the stiffness leaves out), one surface made of every body's surface (the
// indicator of a union of disjoint closed surfaces is the sum of theirs). With one body every call
// goes straight to it.
#include <memory>
#include <vector>

#include "coupling/bodies/body.hpp"
#include "coupling/bodies/contact.hpp"

namespace capsflow::coupling {

class BodySet : public Structure {
public:
  explicit BodySet(const Scene& s);
  // From bodies made by the caller (a replaced structure, a given mesh).
  explicit BodySet(std::vector<std::unique_ptr<Body>> bodies);
  int size() const { return static_cast<int>(bodies_.size()); }
  Body& operator[](int b) { return *bodies_[std::size_t(b)]; }
  const Body& operator[](int b) const { return *bodies_[std::size_t(b)]; }
  Eigen::Index offset(int b) const { return offsets_[std::size_t(b)]; }
  Points initial_markers() const;
  Points block(const Points& X, int b) const;  // body b's rows of X
  void set_block(Points& X, int b, const Points& Xb) const;
  // Contact between the bodies and with the walls (contact.hpp): its forces join the bodies' own.
  void set_contact(const ContactSettings& s) { contact_ = std::make_unique<Contact>(s, offsets_); }
  const Contact* contact() const { return contact_.get(); }

  // Structure, over all bodies
  int num_markers() const override { return static_cast<int>(offsets_.back()); }
  void force(const Points& X, Points& F) override;
  const Eigen::SparseMatrix<double>* stiffness(const Points& X) override;
  const meshes::SurfaceMesh& surface() const override { return surface_; }
  void surface_positions(const Points& X, Points& P) const override;
  double last_energy() const override;
  bool element_tensions(const Points& X, std::vector<ElementTension>& out) const override;

private:
  void index();
  void distributed_force(const Points& X, Points& F);
  std::vector<double> energies_;  // per body at the last force (an MPI run's, summed over the ranks)
  std::vector<std::unique_ptr<Body>> bodies_;
  std::vector<Eigen::Index> offsets_;  // size() + 1 entries
  meshes::SurfaceMesh surface_;
  Eigen::SparseMatrix<double> K_;      // block-diagonal stiffness (several bodies)
  std::unique_ptr<Contact> contact_;
};

}  // namespace capsflow::coupling
