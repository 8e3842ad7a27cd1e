#pragma once
// Grid fields: an aligned double array (FFTW-friendly), the MAC velocity triple and helpers.
#include <cstddef>
#include <new>
#include <vector>

#include "fluid/grid.hpp"

namespace capsflow::fluid {

template <class T>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64))); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
  template <class U>
  bool operator==(const AlignedAllocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const AlignedAllocator<U>&) const { return false; }
};

using Field = std::vector<double, AlignedAllocator<double>>;  // one scalar per unknown, Grid::idx layout

struct MacField {
  Field u, v, w;  // sizes grid.size(U|V|W); w wall planes k = 0, nz are kept zero
  MacField() = default;
  explicit MacField(const Grid& g) : u(g.size(Comp::U)), v(g.size(Comp::V)), w(g.size(Comp::W)) {}
  Field& operator[](int c) { return c == 0 ? u : (c == 1 ? v : w); }
  const Field& operator[](int c) const { return c == 0 ? u : (c == 1 ? v : w); }
  void fill(double x);
  void axpy(double a, const MacField& x);  // this += a*x
  double max_abs() const;
};

double max_abs(const Field& f);
double max_abs_diff(const Field& a, const Field& b);
double max_abs_diff(const MacField& a, const MacField& b);

}  // namespace capsflow::fluid
