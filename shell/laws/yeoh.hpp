#pragma once
// Yeoh (1993): W = c1 (I1 - 3) + c3 (I1 - 3)^3 for an incompressible solid, I1 = t + 1/d (law.hpp).
// The cubic term is O(strain^6): small-strain modulus E = 6 c1 and Gs = E h / 3 as neo-Hookean (23);
// c3 > 0 stiffens the membrane at large strain (c3 = 0 is neo-Hookean).
#include "shell/laws/law.hpp"

namespace capsflow::shell {

struct Yeoh {
  double c1 = 0, c3 = 0;

  static LawInfo info() {
    return {"yeoh",
            "W = c1 (I1 - 3) + c3 (I1 - 3)^3 (Yeoh 1993), with E = 6 c1; Gs = E h / 3",
            1.0 / 3,
            {{"c3_ratio", 0.1, 0.0, 1e6, false,
              "c3 / c1 (0.1: within 0.3% of neo-Hookean to 10% equibiaxial stretch, 1.9x its tension "
              "at 50%; above 0.0054 the inflation pressure (70) has no maximum)", ""}}};
  }
  static Yeoh make(double E, const LawParams& p) {
    const double c1 = E / 6.0;
    return {c1, law_param(info(), p, "c3_ratio") * c1};
  }
  std::string name() const { return "yeoh"; }

  template <class T>
  StrainEnergy<T> reduced(const T& t, const T& d) const {
    const T id = 1.0 / d;
    const T x = t + id - 3.0;  // I1 - 3
    const T W1 = c1 + 3.0 * c3 * x * x;  // dW/dI1; dI1/dt = 1, dI1/dd = -1/d^2
    StrainEnergy<T> s;
    s.W = c1 * x + c3 * x * x * x;
    s.W_t = W1;
    s.W_d = -W1 * id * id;
    return s;
  }
};

}  // namespace capsflow::shell
