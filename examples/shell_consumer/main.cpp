// Inflates a neo-Hookean sphere to twice its radius with the installed capsflow shell library
// and prints the pressure against the closed form (70). Exit 0 if they agree to 1e-3.
#include <cmath>
#include <cstdio>

#include "meshes/sphere.hpp"
#include "shell/enclosed_volume.hpp"
#include "shell/shell_model.hpp"

int main() {
  using namespace capsflow;
  const meshes::SurfaceMesh mesh = meshes::make_sphere(meshes::SphereBase::Icosahedron, 3);
  shell::ShellOptions opt;
  opt.thickness = 0.01;
  opt.material = shell::MooneyRivlin::neo_hookean(3.0);
  const shell::ShellModel model(mesh, opt);
  const double gamma = 2.0;
  const meshes::Points x = gamma * mesh.x;
  meshes::Points f;
  model.internal_force(x, f);
  const double p = f.cwiseProduct(x).sum() / (3.0 * shell::EnclosedVolume(mesh).volume(x));  // dE/dV
  const double c1 = 0.5, exact = 4 * opt.thickness * c1 * (std::pow(gamma, 6) - 1) / std::pow(gamma, 7);
  std::printf("p = %.8f, closed form (71) = %.8f, rel. difference %.2e\n", p, exact, std::abs(p / exact - 1));
  return std::abs(p / exact - 1) < 1e-3 ? 0 : 1;
}
