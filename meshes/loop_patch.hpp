#pragma once
// Loop subdivision surfaces (Loop 1987): the limit surface over one control triangle as a linear
// combination of the control points around it, with first and second parametric derivatives.
//
// Parameters of a patch: (xi1, xi2) = (v, w) on the reference triangle; its corners (A, B, C) sit
// at (0,0), (1,0), (0,1). A patch's corners are its control triangle's vertices in their own
// counter-clockwise order, rotated so that an extraordinary vertex (valence != 6), if any, is A.
//
//  * Regular triangle (all corners of valence 6): the 12 quartic box-spline basis functions of
//    Stam (1998) / Cirak, Ortiz & Schroeder (2000), control points numbered as there (1-based in
//    the papers, 0-based here):             8 --- 11
//                                          / \   / \          A = 3, B = 6, C = 7;
//                                         4 --- C --- 10       2 = across AB, 4 = across CA,
//                                        / \   / \   / \      10 = across BC
//                                       1 --- A --- B --- 9
//                                        \   / \   / \   /
//                                         0 --- 2 --- 5
//  * One extraordinary corner (A): the patch's control points are the 1-rings of A, B and C
//    (N + 6 for valence N). The patch is subdivided until the point lies in a regular sub-patch,
//    which is then evaluated exactly (the construction behind Stam's evaluation, without the
//    eigen-decomposition; exact at every point except A itself, which no quadrature rule uses).
//  * More than one extraordinary corner: rejected (subdivide the control mesh once first).
#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include "meshes/control_mesh.hpp"
#include "meshes/triangle_quadrature.hpp"

namespace capsflow::meshes {

// Rows: N, N_{,1}, N_{,2}, N_{,11}, N_{,12}, N_{,22}; one column per control point of the patch.
using PatchTable = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// The 12 regular basis functions at (v, w) (columns in the numbering above).
Eigen::Matrix<double, 6, 12> regular_patch_basis(double v, double w);

struct LoopPatch {
  int triangle = -1;            // index in the control mesh
  int rotation = 0;             // corners[k] = tris[triangle][(k + rotation) % 3]
  std::array<int, 3> corners{};
  int valence = 6;              // of corner A
  std::vector<int> nodes;       // control points (global indices), the columns of its tables
};

class LoopSurface {
public:
  // Patches over the given triangles (all if empty). Each needs closed vertex fans at its corners
  // (ghost triangles outside an open surface provide them) and at most one extraordinary corner.
  explicit LoopSurface(const ControlMesh& m, std::vector<int> triangles = {});
  int num_patches() const { return static_cast<int>(patches_.size()); }
  int num_control_points() const { return nv_; }
  const LoopPatch& patch(int k) const { return patches_[k]; }
  const std::vector<LoopPatch>& patches() const { return patches_; }
  const ControlMesh& control() const { return mesh_; }
  // Basis of patch k at (v, w) of its own parameters (v + w > 0 if A is extraordinary).
  PatchTable eval(int k, double v, double w) const;
  // Parameters of patch k of the point with barycentric weights b (over the triangle's vertices
  // in their stored order).
  Eigen::Vector2d patch_params(int k, const Eigen::Vector3d& b) const;

private:
  ControlMesh mesh_;
  int nv_ = 0;
  std::vector<LoopPatch> patches_;
  std::vector<std::vector<int>> vt_;  // triangles around each control point
};

// Quadrature for a patch with an extraordinary corner A: its surface is polynomial on each sub-patch
// of the subdivision (the three triangles away from A at each level), so the base rule is applied
// on each of them down to `levels` levels and on the remaining corner triangle (area 4^-levels of
// the patch). levels = 0 is the base rule.
TriangleRule irregular_patch_rule(const TriangleRule& base, int levels);

// The limit surface sampled as a 6-node mesh: one quadratic element per patch, vertex nodes at
// the limit points of the control vertices (same indices as the control points), mid nodes at the
// limit points of the edge midpoints. P maps control points to its nodes (x_nodes = P c).
struct LimitSampling {
  SurfaceMesh mesh;
  Eigen::SparseMatrix<double> P;
};
LimitSampling sample_limit_surface(const LoopSurface& s);

}  // namespace capsflow::meshes
