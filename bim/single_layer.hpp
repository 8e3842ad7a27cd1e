#pragma once
// The single-layer Stokes potential on a closed surface of 6-node triangles, unbounded fluid:
//   u(x0) = 1/(8 pi mu) int_S G(x0 - y) f(y) dS_y,   G_ij(r) = delta_ij / |r| + r_i r_j / |r|^3
// (the free-space Stokeslet), for a density f interpolated from its nodal values with the P2
// basis, evaluated at the nodes. With viscosity ratio 1 this is the whole boundary-integral
// equation of a capsule: the membrane moves with u_inf + u (Pozrikidis 1992, ch. 5).
//  * far elements: one Gauss rule per element, summed over all quadrature points at once;
//  * elements containing the target node: split at the node into triangles with the node as apex,
//    each integrated with the Duffy map (its Jacobian cancels the 1/r singularity);
//  * elements near the target (centroid closer than near_factor x diameter): the Gauss rule on
//    4^L sub-triangles (L = 2, or 3 closer than one diameter).
// At points off the surface (the nodes of other bodies, velocity_at) there is no singular element:
// the near elements are split into halves recursively, each part again while its centre is closer
// to the target than near_factor x its diameter (at most max_level times), and the far rule is used
// on the parts. A target at distance d from the surface gets parts of size ~ d / near_factor, so the
// accuracy does not fall as bodies come close (down to the size of the deepest parts).
#include <array>
#include <vector>

#include "meshes/p2_basis.hpp"
#include "meshes/surface_mesh.hpp"
#include "meshes/triangle_quadrature.hpp"

namespace capsflow::bim {

using meshes::Points;

struct SingleLayerOptions {
  int far_degree = 5;        // Gauss rule on far elements (meshes::triangle_rule)
  int duffy_points = 10;     // Gauss-Legendre points per direction of a Duffy triangle
  double near_factor = 3.0;  // near: centroid distance < near_factor x element diameter
  int max_level = 10;        // off-surface targets: deepest recursive split (parts of 4^-max_level of an element)
};

class SingleLayer {
 public:
  // Quadrature points y_q and weights times density, w_q J_q f(y_q), of every element for one rule
  // (element e's points are [e * per_element, (e + 1) * per_element)).
  struct Sources {
    int per_element = 0;
    std::vector<double> y[3], g[3];
  };
  explicit SingleLayer(const meshes::SurfaceMesh& mesh, const SingleLayerOptions& opt = {});
  // u_I = 1/(8 pi mu) int G(x_I - y) f(y) dS at every node I of the surface with node positions x,
  // nodal densities f. Threaded over the targets (OpenMP); the result is independent of the
  // thread count.
  void velocity(const Points& x, const Points& f, double mu, Points& u) const;
  // u at points off the surface (rows of `targets`), e.g. the nodes of other bodies: the far rule and
  // the recursive split of near elements (see above). Threaded over the targets like velocity().
  void velocity_at(const Points& x, const Points& f, double mu, const Points& targets, Points& u) const;

 private:
  struct Rule {
    std::vector<meshes::QuadPoint> points;
    std::vector<meshes::P2Values> basis;
  };
  Rule make_rule(const std::vector<meshes::QuadPoint>& pts) const;
  // The sources of the far rule (and with near = true of the two near rules) for positions x and
  // density f, and every element's centre and diameter, into the reused buffers.
  void prepare(const Points& x, const Points& f, bool near) const;
  // int over element e of G(x0 - y) f(y) dS with rule r (no 1/(8 pi mu)); adds to u.
  void integrate(const Points& x, const Points& f, int e, const Rule& r, const Eigen::Vector3d& x0,
                 Eigen::Vector3d& u) const;

  std::vector<meshes::Tri6> elems_;
  meshes::Topology topo_;
  SingleLayerOptions opt_;
  meshes::P2Basis basis_;
  meshes::TriangleRule base_;  // the far rule's points (mapped onto the parts of a recursive split)
  Rule far_, near2_, near3_;
  std::array<Rule, 6> duffy_;                        // apex at local node 0..5
  mutable Sources far_src_, near2_src_, near3_src_;  // per call, kept to reuse the memory (not thread-safe)
  mutable std::vector<Eigen::Vector3d> centre_;
  mutable std::vector<double> diam_;
};

}  // namespace capsflow::bim
