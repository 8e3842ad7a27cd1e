#pragma once
// Quadrature rules on the reference triangle {xi1 >= 0, xi2 >= 0, xi1 + xi2 <= 1}.
// Weights sum to 1/2 (the reference area).
#include <array>
#include <vector>

namespace capsflow::meshes {

struct QuadPoint {
  double xi1, xi2, w;
};

struct TriangleRule {
  int degree = 0;                 // polynomials of total degree <= degree are integrated exactly
  std::vector<QuadPoint> points;
};

// Symmetric (Dunavant) rules with positive weights: degree 1 (1 pt), 2 (3), 4 (6), 5 (7), 6 (12).
// Other degrees fall back to the collapsed Gauss-Legendre rule of sufficient order.
TriangleRule triangle_rule(int degree);
// Collapsed (Duffy) n x n Gauss-Legendre rule, exact to degree 2n - 2 on the triangle.
TriangleRule collapsed_gauss_rule(int n);
// Gauss-Legendre nodes and weights on [0, 1].
void gauss_legendre_01(int n, std::vector<double>& x, std::vector<double>& w);

}  // namespace capsflow::meshes
