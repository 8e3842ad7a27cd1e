#include "coupling/ib/indicator.hpp"

#include <Eigen/Geometry>

#include "common/error.hpp"
#include "coupling/ib/spreading.hpp"
#include "meshes/p2_basis.hpp"
#include "meshes/triangle_quadrature.hpp"

namespace capsflow::coupling {

SurfaceQuadrature surface_quadrature(const meshes::SurfaceMesh& mesh, const Points& x, int degree) {
  if (x.rows() != mesh.num_nodes())
    throw Error("surface_quadrature: " + std::to_string(x.rows()) + " positions for a mesh of " +
                std::to_string(mesh.num_nodes()) + " nodes");
  const meshes::TriangleRule rule = meshes::triangle_rule(degree);
  const meshes::P2Basis basis;
  std::vector<meshes::P2Values> v;
  for (const auto& q : rule.points) v.push_back(basis.eval(q.xi1, q.xi2));
  const int nq = static_cast<int>(v.size());
  SurfaceQuadrature s;
  s.x.resize(Eigen::Index(mesh.num_elements()) * nq, 3);
  s.n_area.resize(s.x.rows(), 3);
  for (int e = 0; e < mesh.num_elements(); ++e)
    for (int q = 0; q < nq; ++q) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero(), a1 = p, a2 = p;
      for (int I = 0; I < 6; ++I) {
        const Eigen::Vector3d xi = x.row(mesh.elems[e][I]).transpose();
        p += v[q].N[I] * xi;
        a1 += v[q].dN[0][I] * xi;
        a2 += v[q].dN[1][I] * xi;
      }
      const Eigen::Index r = Eigen::Index(e) * nq + q;
      s.x.row(r) = p.transpose();
      s.n_area.row(r) = (rule.points[q].w * a1.cross(a2)).transpose();  // n dGamma
    }
  return s;
}

void indicator_gradient(const fluid::Grid& g, const meshes::SurfaceMesh& mesh, const Points& x,
                        fluid::MacField& G, int degree, Kernel kernel) {
  const SurfaceQuadrature s = surface_quadrature(mesh, x, degree);
  const Stencil st(g, s.x, "surface quadrature point", kernel);
  const Points minus_n = -s.n_area;  // eq. (59), grad Psi = -n delta for Psi = 1 inside
  spread(st, minus_n, G, false);
}

void indicator_gradient(const fluid::Grid& g, const meshes::SurfaceMesh& mesh, const Points& x,
                        fluid::MacField& G, int degree, Kernel kernel, Stencil& st, ForceSupport& nonzero) {
  const SurfaceQuadrature s = surface_quadrature(mesh, x, degree);
  st.build(g, s.x, "surface quadrature point", kernel);
  spread(st, -s.n_area, G, nonzero);  // eq. (59)
}

void indicator_function(const fluid::Grid& g, fluid::PoissonFFT& poisson, const meshes::SurfaceMesh& mesh,
                        const Points& x, fluid::Field& psi, fluid::MacField* G_out, int degree, double cutoff,
                        Kernel kernel) {
  fluid::MacField local;
  fluid::MacField& G = G_out ? *G_out : local;
  indicator_gradient(g, mesh, x, G, degree, kernel);
  fluid::indicator(g, poisson, G, psi, cutoff);  // eq. (58), constant from the walls, clamp to [0, 1]
}

double indicator_volume(const fluid::Grid& g, const fluid::Field& psi) {
  double s = 0;
  for (double p : psi) s += p;
  return s * g.hx * g.hy * g.hz;
}

}  // namespace capsflow::coupling
