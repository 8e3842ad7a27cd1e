#pragma once
// Indicator function Psi (58)-(59) of the capsule interior on the cell centres, for the viscosity
// mu = mu_e [1 + (lambda - 1) Psi] (3) when lambda != 1.
//   G = -int_Gamma n delta(x - x(xi)) dGamma       (59), n the outward normal of the mesh
// (a_1 x a_2 points out, meshes/surface_mesh.hpp; the minus makes Psi = 1 inside: grad H = -n delta),
// discretised by the quadrature points of the curved 6-node elements, G_q = -n_q |a_1 x a_2| w_q,
// spread with the run's transfer kernel (the same as for the forces) onto the MAC u/v/w positions (spreading.hpp), so that
// D^MAC G lives at the cell centres. Then fluid::indicator solves lap Psi = D^MAC G (58) with
// Neumann walls, fixes the constant so that Psi averages 0 on the two wall-adjacent cell layers,
// and clamps to [0, 1] (hard clamp, no smoothing: the kernel already smears the jump over ~3 h).
#include "coupling/ib/ib_kernel.hpp"
#include "coupling/ib/spreading.hpp"
#include "fluid/poisson.hpp"
#include "meshes/surface_mesh.hpp"

namespace capsflow::coupling {

using meshes::Points;

// Quadrature points of the surface at positions x (topology from mesh.elems) and their weighted
// outward normals n dGamma = (a_1 x a_2) w_q (Lagrange P2 map, triangle rule of `degree`).
struct SurfaceQuadrature {
  Points x;       // points
  Points n_area;  // n dGamma, sums to zero over a closed surface
};
SurfaceQuadrature surface_quadrature(const meshes::SurfaceMesh& mesh, const Points& x, int degree = 4);

// G of eq. (59) on the MAC faces (overwritten). Throws if the surface reaches a wall's band.
void indicator_gradient(const fluid::Grid& g, const meshes::SurfaceMesh& mesh, const Points& x,
                        fluid::MacField& G, int degree = 4, Kernel kernel = Kernel::Roma3);

// The same with the caller's stencil (rebuilt here, its storage kept) and G's support: only the
// planes and rows an earlier call may have left nonzero are cleared (spreading.hpp).
void indicator_gradient(const fluid::Grid& g, const meshes::SurfaceMesh& mesh, const Points& x,
                        fluid::MacField& G, int degree, Kernel kernel, Stencil& st, ForceSupport& nonzero);

// Psi at the cell centres (58): G, Poisson solve, constant, clamp. `poisson` must be built on g
// (the projection's solver can be shared). G_out, if given, receives G.
void indicator_function(const fluid::Grid& g, fluid::PoissonFFT& poisson, const meshes::SurfaceMesh& mesh,
                        const Points& x, fluid::Field& psi, fluid::MacField* G_out = nullptr, int degree = 4,
                        double cutoff = 0.0, Kernel kernel = Kernel::Roma3);

// hx hy hz sum Psi: the volume Psi encloses (compare with the capsule's volume).
double indicator_volume(const fluid::Grid& g, const fluid::Field& psi);

}  // namespace capsflow::coupling
