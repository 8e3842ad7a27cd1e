#pragma once
// Shape maps of §4.2.2: unit-sphere meshes mapped to an oblate spheroid or a biconcave disc, both
// scaled to the volume of the unit sphere (a = 1 is the equal-volume radius), and a rotation by
// the initial inclination theta0 about the vorticity (y) axis. Every node, vertex or mid-edge, is
// mapped by the same map, so mid-edge nodes stay on the exact surface.
#include <string>

#include <Eigen/Core>

#include "meshes/sphere.hpp"
#include "meshes/surface_mesh.hpp"

namespace capsflow::meshes {

enum class Shape { Sphere, Spheroid, Biconcave };
Shape parse_shape(const std::string& name);  // "sphere" | "spheroid" | "biconcave" (throws)
std::string shape_name(Shape s);

// Eq. (74) coefficients (Evans & Fung's red-cell profile).
struct BiconcaveCoeffs {
  double C0 = 0.2072, C1 = 2.0026, C2 = -1.1228;
};

// Oblate spheroid x = R x0, y = R y0, z = (b/a) R z0 with R = (a/b)^(1/3) (volume 4 pi / 3).
double spheroid_radius(double ratio);
// Enclosed volume of eq. (74) with R = 1: pi (2 C0/3 + 4 C1/15 + 16 C2/105) (exact).
double biconcave_unit_volume(const BiconcaveCoeffs& c = {});
// R of eq. (74) giving the volume 4 pi / 3.
double biconcave_radius(const BiconcaveCoeffs& c = {});

// Point maps; p is a point of the unit sphere (normalised first).
Eigen::Vector3d spheroid_point(const Eigen::Vector3d& p, double ratio);
Eigen::Vector3d biconcave_point(const Eigen::Vector3d& p, const BiconcaveCoeffs& c = {});
// Rotation by theta0 about y that tilts the x axis towards +z: e_x -> (cos, 0, sin).
Eigen::Matrix3d rotation_about_y(double theta0);

// In-place maps of a mesh whose nodes lie on the unit sphere.
void map_to_spheroid(SurfaceMesh& m, double ratio);
void map_to_biconcave(SurfaceMesh& m, const BiconcaveCoeffs& c = {});
void rotate_about_y(SurfaceMesh& m, double theta0);

// Closest point of the exact surface of the shape (axisymmetric about z) to p: a search along the
// meridian profile of the map. Used to put gmsh's nodes on the exact surface.
Eigen::Vector3d project_to_shape(const Eigen::Vector3d& p, Shape s, double ratio = 1.0,
                                 const BiconcaveCoeffs& c = {});
void project_to_shape(SurfaceMesh& m, Shape s, double ratio = 1.0, const BiconcaveCoeffs& c = {});

// Exact area of the oblate spheroid with equatorial radius A and polar semi-axis c <= A.
double oblate_spheroid_area(double A, double c);

// A generated capsule mesh: subdivided sphere, shape map, rotation.
struct ShapeSpec {
  Shape shape = Shape::Sphere;
  double ratio = 1.0;  // b/a, spheroid only, 0 < ratio <= 1
  SphereBase base = SphereBase::Icosahedron;
  int refine = 3;
  double theta0 = 0.0;
};
SurfaceMesh make_shape(const ShapeSpec& spec);

}  // namespace capsflow::meshes
