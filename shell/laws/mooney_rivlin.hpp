#pragma once
// Mooney-Rivlin, eq. (22): W = c1 (I1 - 3) + c2 (I2 - 3); small-strain modulus E = 6 (c1 + c2).
#include "shell/laws/law.hpp"

namespace capsflow::shell {

struct MooneyRivlin {
  double c1 = 0, c2 = 0;
  static MooneyRivlin neo_hookean(double E) { return {E / 6.0, 0.0}; }

  static LawInfo info() {
    return {"mooney-rivlin",
            "W = c1 (I1 - 3) + c2 (I2 - 3), eq. (22), with E = 6 (c1 + c2); Gs = E h / 3",
            1.0 / 3,
            {{"c2_ratio", 0.0, 0.0, 1e6, false, "c2 / c1 (the paper's Fig. 1: 0.5)", ""}}};
  }
  static MooneyRivlin make(double E, const LawParams& p) {
    const double r = law_param(info(), p, "c2_ratio");
    const double c1 = E / (6.0 * (1.0 + r));  // the same small-strain modulus E = 6 (c1 + c2)
    return {c1, r * c1};
  }
  std::string name() const { return c2 == 0.0 ? "neo-hookean" : "mooney-rivlin"; }

  template <class T>
  StrainEnergy<T> reduced(const T& t, const T& d) const {
    const T id = 1.0 / d;
    StrainEnergy<T> s;
    s.W = c1 * (t + id - 3.0) + c2 * (d + t * id - 3.0);
    s.W_t = c1 + c2 * id;
    s.W_d = -(c1 + c2 * t) * id * id + c2;
    return s;
  }
};

}  // namespace capsflow::shell
