#pragma once
// The optical-tweezers stretching test of a red cell (Dao et al. 2003, Mills et al. 2004), static,
// in the solver's dimensionless set (lengths over the cell radius R0, tensions over the shear
// modulus Gs, forces over Gs R0; common/units.hpp converts). The cell: the Evans-Fung biconcave
// disc (eq. 74) of radius 1, taken as the stress-free reference, axis z; two opposite forces +-F e_x
// on the contact patches at the ends of the x diameter; the enclosed volume kept at the reference
// volume (the pressure is an unknown) or free. Load-controlled Newton with the consistent tangent
// (shell::StaticSolver) from the last equilibrium, in adaptive load increments (doubled after an
// easy solve, halved after a failed one).
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Sparse>

#include "meshes/surface_mesh.hpp"
#include "shell/shell_body.hpp"
#include "shell/static_solver.hpp"

namespace capsflow::verification {

enum class StretchElement { P2, Subdivision };
StretchElement parse_stretch_element(const std::string& s);  // "p2" | "subdivision" (throws)
std::string to_string(StretchElement e);

struct StretchOptions {
  StretchElement element = StretchElement::Subdivision;  // C1: the 6-node element folds at rest
  int refine = 3;                  // octahedral sphere 8 * 4^refine triangles, mapped to the disc
  std::string law = "skalak";      // skalak | neo-hookean (any law of the registry)
  double C = 100;                  // Skalak's C (area dilation against shear); skalak only
  double kappa = 2.4683e-3;        // bending modulus / (Gs R0^2): the thickness h = 3 sqrt(f kappa), or direct
  int layers = 3;                  // through-thickness points (1: membrane only, no bending); thickness path
  bool direct = false;             // a pure membrane plus the direct bending energy (B1) of modulus kappa
  double bending_poisson = 0.5;    // nu_b of (B1), direct bending only
  double patch_radius = 0.2558;    // contact patch: reference nodes within this distance of the end
  std::vector<double> forces;      // total force on each bead / (Gs R0), increasing, first > 0
  bool keep_volume = true;
  double rtol = 1e-8;              // Newton: |R|_inf / force scale (round-off floor ~1e-10 at the smallest loads)
  int max_iterations = 25;
  double first_increment = 0.01;   // the first load increment (adaptive after that)
  int easy_iterations = 8;         // an increment that converged in at most this many is doubled
  int max_halvings = 12;           // failed increments (each halved) allowed on the way to one load
  std::ostream* log = nullptr;     // Newton iterations
};

// h of the shell whose thickness gives the bending modulus kappa for Gs = 1 (S11: K_b = E h^3 / 9,
// Gs = f E h): the thickness path's (the direct path's membrane does not depend on h).
double stretch_thickness(const StretchOptions& o);
// The thickness the shell is built with: stretch_thickness(o), or 1 for the direct path (one point
// through the thickness: the membrane energy h W(E = 1 / (f h)) is independent of h).
double shell_thickness(const StretchOptions& o);

struct StretchPoint {
  double force = 0;                // on each bead, / (Gs R0)
  double axial = 0;                // extent of the surface along x (the load)
  double transverse = 0;           // largest extent perpendicular to x: max(y extent, z extent)
  double thickness = 0;            // z extent (along the disc's axis)
  double u_plus = 0, u_minus = 0;  // outward x displacement of the two loaded ends
  double pressure = 0, volume = 0;
  double reaction = 0;             // largest support reaction / force (0 at zero force)
  int iterations = 0, halvings = 0, solves = 0;  // of the last solve; failed and all increments
  std::vector<double> history;     // Newton residuals of the last solve reaching this load
  bool converged = false;
  std::string message;
};

struct StretchResult {
  StretchOptions options;
  double thickness = 0, E = 0, V0 = 0;
  int nodes = 0, elements = 0, patch_nodes = 0;
  double patch_area = 0;           // reference area of one patch (lumped)
  std::vector<StretchPoint> points;  // the rest state first, then one per requested force
  meshes::SurfaceMesh final_shape;   // reference mesh with the last converged positions (6-node)
  double seconds = 0;
  bool converged() const;
};

// The rest mesh: the biconcave disc of radius 1 (eq. 74) on the octahedral sphere of 8 * 4^refine elements.
meshes::SurfaceMesh stretch_reference_mesh(int refine);

// The cell, its loads and supports; solve() moves it to a load from the current state.
class StretchCell {
public:
  explicit StretchCell(const StretchOptions& o);
  ~StretchCell();
  StretchPoint solve(double force);
  StretchPoint measure(double force) const;   // diameters at the current state
  const shell::ShellBody& body() const { return *body_; }
  const Eigen::MatrixXd& unit_load() const { return unit_; }  // nodal forces of F = 1 (x component)
  int patch_nodes() const { return patch_nodes_; }
  double patch_area() const { return patch_area_; }
  double volume0() const { return V0_; }
  const shell::Points& state() const { return x_; }
  shell::Points surface_points() const { return surface(x_); }  // on the surface, one per mesh node
  meshes::SurfaceMesh shape() const;          // the 6-node mesh at the current surface points

private:
  shell::Points surface(const shell::Points& x) const;  // nodes (6-node) or limit points (subdivision)
  void build_load();
  shell::NewtonReport newton(double force);

  StretchOptions o_;
  meshes::SurfaceMesh mesh_;
  std::unique_ptr<shell::ShellBody> body_;
  std::unique_ptr<shell::VolumeFunctional> volume_;
  std::unique_ptr<shell::StaticSolver> solver_;
  Eigen::SparseMatrix<double> L_;   // limit points = L x (subdivision)
  std::vector<int> fixed_;
  int end_plus_ = 0, end_minus_ = 0, patch_nodes_ = 0;
  double patch_area_ = 0, V0_ = 0, pressure_ = 0, force_ = 0, dF_ = 0;
  Eigen::MatrixXd unit_;
  shell::Points x_, F_;
};

// The rest state, then every force of o.forces in turn. Never throws on a failed solve: the
// points stop at the first load not reached (see StretchResult::converged).
StretchResult run_stretch(const StretchOptions& o);

}  // namespace capsflow::verification
