#pragma once
// The particle stress of a body (Batchelor 1970): its stresslet
//   S = -int (Delta f) x dS  -  mu (1 - lambda) int (u n + n u) dS
// symmetrised, with Delta f the force the membrane exerts on the fluid (the immersed boundary's
// force density; the traction jump across the membrane is -Delta f) and x measured from the body's
// centroid (the load is force-free). With the nodal forces F_I the first integral is the sum
// -sum_I F_I (x_I - c)^T. A suspension's particle stress is the sum of its bodies' stresslets over
// the box's volume: its effective viscosity mu (1 + Sigma^p_xz / (mu gammadot)), the normal-stress
// differences N1 = Sigma^p_xx - Sigma^p_zz, N2 = Sigma^p_zz - Sigma^p_yy (flow x, gradient z,
// vorticity y). For one capsule S_xz / (mu gammadot V) is its intrinsic viscosity, 5/2 for a rigid
// sphere (Einstein).
#include <Eigen/Dense>

#include "meshes/surface_mesh.hpp"

namespace capsflow::coupling {

using meshes::Points;

// The first part, from the markers' positions X and forces F (the force on the fluid), about c.
Eigen::Matrix3d force_stresslet(const Points& X, const Points& F, const Eigen::Vector3d& c);
// The viscosity-contrast part -mu (1 - lambda) int (u n + n u) dS, from the velocity U and the
// weighted outward normals n dS at points of the surface (a quadrature: indicator.hpp).
Eigen::Matrix3d contrast_stresslet(const Points& U, const Points& n_area, double mu, double lambda);

}  // namespace capsflow::coupling
