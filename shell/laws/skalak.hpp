#pragma once
// Skalak, eqs. (35)-(37): W = (E/4)(I1^2/2 + I1 - I2) + (c11 E/8) I2^2 with I1 = t - 2,
// I2 = d - 1 (the g_33 terms of (36)-(37) cancel). Surface shear modulus E h / 2, area-dilation
// modulus (1 + 2 c11) E h / 2: c11 is the C of Skalak et al. (the paper's name).
#include "shell/laws/law.hpp"

namespace capsflow::shell {

struct Skalak {
  double E = 0, c11 = 1;

  static LawInfo info() {
    return {"skalak",
            "W = (E/4)(I1^2/2 + I1 - I2) + (c11 E/8) I2^2, eqs. (35)-(37); Gs = E h / 2",
            0.5,
            {{"c11", 1.0, 0.0, 1e6, true, "Skalak's C: area dilation against shear (the paper's c11)", "C"}}};
  }
  static Skalak make(double E, const LawParams& p) { return {E, law_param(info(), p, "c11")}; }
  std::string name() const { return "skalak"; }

  template <class T>
  StrainEnergy<T> reduced(const T& t, const T& d) const {
    const T I1 = t - 2.0, I2 = d - 1.0;
    StrainEnergy<T> s;
    s.W = 0.25 * E * (0.5 * I1 * I1 + I1 - I2) + 0.125 * c11 * E * I2 * I2;
    s.W_t = 0.25 * E * (I1 + 1.0);
    s.W_d = -0.25 * E + 0.25 * c11 * E * I2;
    return s;
  }
};

}  // namespace capsflow::shell
