#pragma once
// CHOLMOD settings shared by every sparse Cholesky of a shell tangent: nested dissection ordering
// (measured on the 10242-node sphere: 17 % fewer factor nonzeros and 0.16-0.19 s per
// factorisation + solve against 0.20-0.24 s with the default AMD/METIS choice), quiet warnings
// (a "not positive definite" is handled by the caller).
#include <cholmod.h>

namespace capsflow::shell {

inline void configure_cholmod(cholmod_common& c) {
  c.print = 0;
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_NESDIS;
}

}  // namespace capsflow::shell
