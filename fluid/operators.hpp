#pragma once
// MAC-grid difference operators (second order, Kim & Moin staggering; layout in grid.hpp).
#include <cstddef>

#include "fluid/field.hpp"

namespace capsflow::fluid {

// Tangential wall velocities (u at z = -Lz/2 and z = +Lz/2); v = w = 0 on both walls.
struct Walls {
  double u_bottom = 0, u_top = 0;
  static Walls shear(double shear_rate, const Grid& g) { return {-0.5 * shear_rate * g.lz, 0.5 * shear_rate * g.lz}; }
};

// Cell-centred D^MAC u.
void divergence(const Grid& g, const MacField& u, Field& div);
// G^MAC p on the faces (w wall planes set to zero).
void gradient(const Grid& g, const Field& p, MacField& gp);

// Which part of div(mu [grad u + grad u^T]) to apply.
enum class ViscPart { Full, Grad, Transpose };
// out (+)= scale * div(mu [grad u + (grad u)^T]) (or one part). mu == nullptr: uniform mu0.
// Wall ghost values follow from `walls` (pass Walls{} for the homogeneous operator).
void viscous(const Grid& g, const Field* mu, double mu0, const MacField& u, const Walls& walls, MacField& out,
             ViscPart part = ViscPart::Full, double scale = 1.0, bool accumulate = false);
// Same with the edge viscosities precomputed (mu == nullptr: uniform mu0): the fast form.
struct EdgeMu;
void viscous(const Grid& g, const EdgeMu* mu, double mu0, const MacField& u, const Walls& walls, MacField& out,
             ViscPart part = ViscPart::Full, double scale = 1.0, bool accumulate = false);
inline void viscous(const Grid& g, std::nullptr_t, double mu0, const MacField& u, const Walls& walls, MacField& out,
                    ViscPart part = ViscPart::Full, double scale = 1.0, bool accumulate = false) {
  viscous(g, static_cast<const EdgeMu*>(nullptr), mu0, u, walls, out, part, scale, accumulate);
}

// Advection in divergence form, N = div(u u), second-order central on the MAC grid (w = 0 at walls).
void advection(const Grid& g, const MacField& u, MacField& n);

// Largest stable dt for explicit advection: cfl * min(h) / max|u| (infinite for u = 0).
double cfl_dt(const Grid& g, const MacField& u, double cfl);

}  // namespace capsflow::fluid
