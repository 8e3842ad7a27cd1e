#pragma once
// Thomas algorithm for tridiagonal systems (a: sub, b: diag, c: super), plain and cyclic.
#include <vector>

namespace capsflow::fluid {

// Solve in place: x holds the rhs on entry. a[0], c[n-1] unused. Work: n doubles.
template <class T>
void thomas(int n, const double* a, const double* b, const double* c, T* x, double* work) {
  double bet = b[0];
  x[0] = x[0] / bet;
  for (int i = 1; i < n; ++i) {
    work[i] = c[i - 1] / bet;
    bet = b[i] - a[i] * work[i];
    x[i] = (x[i] - a[i] * x[i - 1]) / bet;
  }
  for (int i = n - 2; i >= 0; --i) x[i] -= work[i + 1] * x[i + 1];
}

// Cyclic: a[0] couples x[0] to x[n-1], c[n-1] couples x[n-1] to x[0] (Sherman–Morrison).
// Work: 4n doubles. Requires n >= 3.
inline void thomas_cyclic(int n, const double* a, const double* b, const double* c, double* x, double* work) {
  double* bb = work;
  double* z = work + n;
  double* w2 = work + 2 * n;
  const double gam = -b[0];
  for (int i = 0; i < n; ++i) bb[i] = b[i];
  bb[0] = b[0] - gam;
  bb[n - 1] = b[n - 1] - a[0] * c[n - 1] / gam;
  // factor once (w2: modified super-diagonal, bb: pivots), apply to x and to z
  for (int i = 1; i < n; ++i) {
    w2[i] = c[i - 1] / bb[i - 1];
    bb[i] -= a[i] * w2[i];
  }
  for (int i = 0; i < n; ++i) z[i] = 0;
  z[0] = gam;
  z[n - 1] = c[n - 1];
  for (double* y : {x, z}) {
    y[0] /= bb[0];
    for (int i = 1; i < n; ++i) y[i] = (y[i] - a[i] * y[i - 1]) / bb[i];
    for (int i = n - 2; i >= 0; --i) y[i] -= w2[i + 1] * y[i + 1];
  }
  const double fact = (x[0] + a[0] * x[n - 1] / gam) / (1.0 + z[0] + a[0] * z[n - 1] / gam);
  for (int i = 0; i < n; ++i) x[i] -= fact * z[i];
}

}  // namespace capsflow::fluid
