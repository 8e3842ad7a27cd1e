#pragma once
// Kinematics of the shell middle surface at one point of a 6-node element, templated on the
// scalar (double, or an automatic-differentiation type for the tangent).
#include <Eigen/Dense>

#include "meshes/p2_basis.hpp"

namespace capsflow::shell {

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

template <class T>
struct MidSurface {
  Vec3<T> x;          // position phi
  Vec3<T> a[2];       // a_alpha = phi_{,alpha}                     eq. (9)
  Vec3<T> a_ab[3];    // a_{1,1}, a_{1,2} = a_{2,1}, a_{2,2}  (constant on a quadratic element)
  Vec3<T> v;          // a_1 x a_2
  T j;                // |a_1 x a_2|
  Vec3<T> a3;         // unit normal                               eq. (10)
  Vec3<T> v_b[2];     // (a_1 x a_2)_{,beta}
  Vec3<T> a3_b[2];    // a_{3,beta}                                eq. (20)
  T m11, m12, m22;    // metric a_{alpha beta}
};

// Normal, its derivatives and the metric from a_alpha and a_{alpha,beta}.
template <class T>
void complete_mid_surface(MidSurface<T>& s) {
  s.v = s.a[0].cross(s.a[1]);
  s.j = s.v.norm();
  s.a3 = s.v / s.j;
  s.v_b[0] = s.a_ab[0].cross(s.a[1]) + s.a[0].cross(s.a_ab[1]);
  s.v_b[1] = s.a_ab[1].cross(s.a[1]) + s.a[0].cross(s.a_ab[2]);
  for (int b = 0; b < 2; ++b) s.a3_b[b] = (s.v_b[b] - s.a3 * s.a3.dot(s.v_b[b])) / s.j;  // eq. (20)
  s.m11 = s.a[0].dot(s.a[0]);
  s.m12 = s.a[0].dot(s.a[1]);
  s.m22 = s.a[1].dot(s.a[1]);
}

// X: the element's 6 nodal positions (rows), B: basis values at the point.
template <class T, class Nodes>
MidSurface<T> mid_surface(const Nodes& X, const meshes::P2Values& B) {
  MidSurface<T> s;
  s.x.setZero();
  for (auto& v : s.a) v.setZero();
  for (auto& v : s.a_ab) v.setZero();
  for (int I = 0; I < 6; ++I) {
    const Vec3<T> XI = X.row(I).transpose();
    s.x += B.N[I] * XI;
    s.a[0] += B.dN[0][I] * XI;
    s.a[1] += B.dN[1][I] * XI;
    for (int k = 0; k < 3; ++k) s.a_ab[k] += B.d2N[k][I] * XI;
  }
  complete_mid_surface(s);
  return s;
}

}  // namespace capsflow::shell

namespace capsflow::shell {

// The same kinematics from the 15 surface quantities q = (a_1, a_2, a_{1,1}, a_{1,2}, a_{2,2})
// (each a 3-vector), for differentiating with respect to q rather than to the nodes.
template <class T, class Q>
MidSurface<T> mid_surface_from_q(const Q& q) {
  MidSurface<T> s;
  s.x.setZero();  // not needed by the stress kernel
  for (int k = 0; k < 2; ++k) s.a[k] = q.template segment<3>(3 * k);
  for (int k = 0; k < 3; ++k) s.a_ab[k] = q.template segment<3>(6 + 3 * k);
  complete_mid_surface(s);
  return s;
}

}  // namespace capsflow::shell
