#include "fluid/field.hpp"

#include <algorithm>
#include <cmath>

namespace capsflow::fluid {

void MacField::fill(double x) {
  for (int c = 0; c < 3; ++c) std::fill((*this)[c].begin(), (*this)[c].end(), x);
}

void MacField::axpy(double a, const MacField& x) {
  for (int c = 0; c < 3; ++c) {
    Field& y = (*this)[c];
    const Field& xc = x[c];
    for (std::size_t n = 0; n < y.size(); ++n) y[n] += a * xc[n];
  }
}

double max_abs(const Field& f) {
  double m = 0;
  for (double x : f) m = std::max(m, std::abs(x));
  return m;
}

double MacField::max_abs() const { return std::max({fluid::max_abs(u), fluid::max_abs(v), fluid::max_abs(w)}); }

double max_abs_diff(const Field& a, const Field& b) {
  double m = 0;
  for (std::size_t n = 0; n < a.size(); ++n) m = std::max(m, std::abs(a[n] - b[n]));
  return m;
}

double max_abs_diff(const MacField& a, const MacField& b) {
  return std::max({max_abs_diff(a.u, b.u), max_abs_diff(a.v, b.v), max_abs_diff(a.w, b.w)});
}

}  // namespace capsflow::fluid
