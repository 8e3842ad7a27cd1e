#pragma once
// Banded LU with partial pivoting (LAPACK dgbtrf/dgbtrs) for many small systems of one shape.
#include <algorithm>
#include <utility>
#include <vector>

namespace capsflow::fluid {

class BandedLU {
public:
  BandedLU() = default;
  BandedLU(int n, int kl, int ku) : n_(n), kl_(kl), ku_(ku), ld_(2 * kl + ku + 1), ab_(std::size_t(ld_) * n), piv_(n) {}
  void clear();
  void add(int r, int c, double v) { ab_[std::size_t(kl_ + ku_ + r - c) + std::size_t(c) * ld_] += v; }
  void factorise();                       // throws capsflow::Error if singular
  void solve(double* b, int nrhs) const;  // b: n x nrhs column-major, overwritten by the solution
  // Same solve (dgbtrs algorithm on the dgbtrf factors), inlined for one real or complex rhs.
  template <class T>
  void solve1(T* b) const {
    const int kb = kl_ + ku_;
    for (int j = 0; j + 1 < n_; ++j) {  // L: row interchanges and unit lower multipliers
      const int l = piv_[j] - 1;
      if (l != j) std::swap(b[l], b[j]);
      const int lm = std::min(kl_, n_ - j - 1);
      const double* col = &ab_[std::size_t(j) * ld_ + kb + 1];
      const T bj = b[j];
      for (int i = 0; i < lm; ++i) b[j + 1 + i] -= col[i] * bj;
    }
    for (int j = n_ - 1; j >= 0; --j) {  // U: kl+ku super-diagonals
      const double* col = &ab_[std::size_t(j) * ld_];
      b[j] *= inv_[j];
      const T bj = b[j];
      const int i0 = std::max(0, j - kb);
      for (int i = i0; i < j; ++i) b[i] -= col[kb + i - j] * bj;
    }
  }
  int n() const { return n_; }

private:
  int n_ = 0, kl_ = 0, ku_ = 0, ld_ = 0;
  std::vector<double> ab_;
  std::vector<int> piv_;
  std::vector<double> inv_;  // reciprocal pivots of U
};

}  // namespace capsflow::fluid
