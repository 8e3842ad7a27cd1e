#pragma once
// Hyperelastic laws of the shell, evaluated at one point through the thickness.
//
// With g_{a3} = 0 and the incompressibility closure g_33 = det(gbar)/det(g_{ab}) (eq. 33), every
// law of the paper is a function of two in-plane invariants of C:
//   t = gbar^{ab} g_{ab}   (trace of the in-plane part),   d = det(g_{ab}) / det(gbar_{ab}).
// In these, I1^C = t + 1/d and I2^C = d + t/d (since g_33 = 1/d), and the plane-stress Kirchhoff
// stress (26)+(31) is exactly   tau^{ab} = 2 (W_t gbar^{ab} + W_d d g^{ab})   (see docs/theory.md).
// A law provides reduced(t, d) -> {W, W_t, W_d}; it is templated on the scalar so that the
// element kernel can be differentiated automatically.
#include <string>
#include <variant>

namespace capsflow::shell {

template <class T>
struct StrainEnergy {
  T W, W_t, W_d;  // energy per unit undeformed volume and its partial derivatives
};

// Mooney-Rivlin, eq. (22): W = c1 (I1 - 3) + c2 (I2 - 3). Neo-Hookean (23): c1 = E/6, c2 = 0.
struct MooneyRivlin {
  double c1 = 0, c2 = 0;
  static MooneyRivlin neo_hookean(double E) { return {E / 6.0, 0.0}; }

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

// Skalak, eqs. (35)-(37): W = (E/4)(I1^2/2 + I1 - I2) + (c11 E/8) I2^2 with I1 = t - 2,
// I2 = d - 1 (the g_33 terms of (36)-(37) cancel). Surface shear modulus E h / 2 (NOTES.md).
struct Skalak {
  double E = 0, c11 = 1;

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

using Material = std::variant<MooneyRivlin, Skalak>;

// "mooney-rivlin", "neo-hookean", "skalak" (for messages and output).
std::string material_name(const Material& m);

}  // namespace capsflow::shell
