#pragma once
// The boundary-integral physics of a run (capsflow bim): capsules with viscosity ratio 1 in
// unbounded simple shear u_inf = (gammadot (z - z0), 0, 0), z0 the mean of the bodies' reference
// heights (one body: its own); every marker moves with u_inf + the sum over all bodies of the single
// layer of that body's load density (bim/single_layer.hpp, the density by bim/surface_density.hpp):
// a body's own layer at its nodes with the singular and near rules, every other body's layer with
// the recursive split of its elements near the target (SingleLayer::velocity_at). O(N^2) in the
// total number of nodes. Stepped by the same driver as the immersed-boundary runs
// (coupling/run/simulation.hpp). [flow] is ignored except lambda, which must be 1 (no walls, no box,
// no grid).
#include <memory>
#include <string>

#include "bim/single_layer.hpp"
#include "coupling/run/physics.hpp"
#include "coupling/run/simulation.hpp"

namespace capsflow::bim {

struct BimOptions {
  SingleLayerOptions quadrature;
  std::string membrane = "shell";  // shell (the scene's shell, shell/) | flat (bim/flat_membrane.hpp, neo-Hookean)
};

// Checks the scene (lambda = 1, the 6-node element with nodal forces on every body; the flat
// membrane neo-Hookean) and makes the physics; with membrane = "flat" every body's structure becomes
// the independent flat membrane.
std::unique_ptr<coupling::Physics> make_bim_physics(const coupling::Scene& s, coupling::BodySet& bodies, const BimOptions& o);
// The checks alone (before a run directory is made).
void check_bim_scene(const coupling::Scene& s, const BimOptions& o);
// With membrane = "flat": every body's structure replaced by the flat membrane, Es = E h = 1 / G (72).
void use_flat_membranes(const coupling::Scene& s, coupling::BodySet& bodies, const BimOptions& o);
// A run of the scene by boundary integrals (capsflow bim): the explicit midpoint rule at the fixed
// step dt, the membrane's compression tracked at every output, no snapshots; the particle stress at
// every output (time.stress: the time series' S columns, suspension.csv). Returns the summary.
nlohmann::json run_bim(coupling::Scene scene, const coupling::RunOptions& ro, const BimOptions& o, double dt);

}  // namespace capsflow::bim
