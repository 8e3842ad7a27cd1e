#pragma once
// ADI for the implicit viscous part of (52): approximately solves (I - s A) d = r, A = div(mu grad .)
// per velocity component, as (I - s A_x)(I - s A_y)(I - s A_z) d = r (Douglas–Peaceman–Rachford
// approximate factorisation applied to the increment d = u* - u^n: "delta form", so a steady state
// of the scheme is the exact discrete steady state). Periodic x, y lines use the cyclic Thomas
// algorithm, z lines the plain one with homogeneous Dirichlet walls (d = 0 there). y and z sweeps
// run batched over the contiguous x (and y) index. The mu stencil is the one of viscous()
// (ViscPart::Grad), so A_x + A_y + A_z is exactly that operator.
#include <vector>

#include "fluid/viscosity.hpp"

namespace capsflow::fluid {

// In place: d holds r on entry, the ADI solution on exit. mu == nullptr: uniform mu0.
// work: scratch kept by the caller between calls (no allocation per step).
void adi_solve(const Grid& g, const EdgeMu* mu, double mu0, double s, MacField& d, std::vector<double>& work);

}  // namespace capsflow::fluid
