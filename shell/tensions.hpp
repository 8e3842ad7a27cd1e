#pragma once
// Membrane (Cauchy) tensions of the shell, for either element family, from the stress resultants
// (45): with dE = int n^a . da_a dAbar and dA = (j / jbar) dAbar, the tension tensor (force per
// current length) is T = (jbar / j) n^a (x) a_a = eta n^a (x) a_a; its principal values in the
// tangent plane (symmetric part) are t1 >= t2 (t2 < 0: compression, where wrinkles and buckles
// form; a shell resists it only through bending).
//   principal_tensions: 6-node elements, averaged over each element (deformed-area weights)
//   patch_tensions:     any patch (subdivision or 6-node) at its quadrature points
#include <vector>

#include "shell/patch_kernel.hpp"
#include "shell/shell_model.hpp"

namespace capsflow::shell {

struct ElementTensions {
  double t1 = 0, t2 = 0;  // principal tensions, t1 >= t2
  double area = 0;        // deformed area of the element
};

std::vector<ElementTensions> principal_tensions(const ShellModel& model, const Points& x);
struct PointTension {
  Eigen::Vector3d x;  // position
  double t1 = 0, t2 = 0;
  double area = 0;    // current area of the point's quadrature weight
};

template <class Law>
void patch_tensions(const PatchNodes& X, const PatchRef& ref, const Law& law, const meshes::TriangleRule& rule,
                    std::vector<PointTension>& out) {
  for (std::size_t k = 0; k < ref.points.size(); ++k) {
    const RefPoint& r = ref.points[k];
    const PatchTable& b = (*ref.basis)[k];
    const MidSurface<double> s = mid_surface_from_q<double>(patch_q(b, X));
    const Resultants<double> R = point_resultants(s, r, law, closure_eta(s, r));
    const Eigen::Matrix3d T = (std::sqrt(r.det_a) / s.j) * (R.n[0] * s.a[0].transpose() + R.n[1] * s.a[1].transpose());
    const Eigen::Vector3d e1 = s.a[0].normalized(), e2 = s.a3.cross(e1);
    Eigen::Matrix2d T2;
    T2 << e1.dot(T * e1), e1.dot(T * e2), e2.dot(T * e1), e2.dot(T * e2);
    const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(0.5 * (T2 + T2.transpose())).eigenvalues();
    PointTension p;
    p.x = (b.row(0) * X).transpose();
    p.t1 = ev(1);
    p.t2 = ev(0);
    p.area = rule.points[k].w * s.j;
    out.push_back(p);
  }
}

}  // namespace capsflow::shell
