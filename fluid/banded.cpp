#include "fluid/banded.hpp"

#include <algorithm>

#include "common/error.hpp"

extern "C" {
void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab, int* ipiv, int* info);
void dgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs, const double* ab,
             const int* ldab, const int* ipiv, double* b, const int* ldb, int* info);
}

namespace capsflow::fluid {

void BandedLU::clear() { std::fill(ab_.begin(), ab_.end(), 0.0); }

void BandedLU::factorise() {
  int info = 0;
  dgbtrf_(&n_, &n_, &kl_, &ku_, ab_.data(), &ld_, piv_.data(), &info);
  if (info != 0) throw Error("fluid::BandedLU: singular banded matrix (dgbtrf info " + std::to_string(info) + ")");
  inv_.resize(n_);
  for (int j = 0; j < n_; ++j) inv_[j] = 1.0 / ab_[std::size_t(kl_ + ku_) + std::size_t(j) * ld_];
}

void BandedLU::solve(double* b, int nrhs) const {
  int info = 0;
  const char t = 'N';
  dgbtrs_(&t, &n_, &kl_, &ku_, &nrhs, ab_.data(), &ld_, piv_.data(), b, &n_, &info);
}

}  // namespace capsflow::fluid
