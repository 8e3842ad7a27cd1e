#pragma once
// A coupled capsule run from a Scene: builds the mesh, shell, flow solver and integrator, steps to
// t_end with retries at a smaller step on failure, and writes the run directory:
//   scene.toml (as run), timeseries.csv, snapshots/*.vtu + capsule.pvd, checkpoint.bin (the last
//   good state; resume continues bit for bit), summary.json, and (optionally) plots.
#include <string>

#include <nlohmann/json.hpp>

#include "coupling/scene.hpp"
#include "meshes/surface_mesh.hpp"

namespace capsflow::coupling {

using meshes::Points;

struct RunOptions {
  std::string out = "out/shear";
  bool resume = false;
  bool progress = true;    // one refreshed progress line on stderr
  bool plots = true;
  double stop_at = -1;     // stop (with a checkpoint) at this time, for tests of resume
};

// Runs the scene; returns the summary (also written to summary.json). Throws capsflow::Error on
// bad input or an unrecoverable failure (after writing a checkpoint of the last good state).
nlohmann::json run_capsule(const Scene& scene, const RunOptions& opt);

// Marker positions stored in a checkpoint (for tests and tools).
Points checkpoint_positions(const std::string& path);

// Set by SIGINT: the run writes a checkpoint and stops.
void request_stop();

}  // namespace capsflow::coupling
