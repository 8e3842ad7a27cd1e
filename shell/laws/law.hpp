#pragma once
// What every membrane law provides (shell/laws/*.hpp), and the description the scene, the key
// reference and `capsflow inflate` read from it.
//
// With g_{a3} = 0 and the incompressibility closure g_33 = det(gbar)/det(g_{ab}) (eq. 33), every
// law is a function of two in-plane invariants of C:
//   t = gbar^{ab} g_{ab}   (trace of the in-plane part),   d = det(g_{ab}) / det(gbar_{ab}).
// In these, I1^C = t + 1/d and I2^C = d + t/d (since g_33 = 1/d), and the plane-stress Kirchhoff
// stress (26)+(31) is exactly   tau^{ab} = 2 (W_t gbar^{ab} + W_d d g^{ab})   (docs/developer/shell.md).
// A law provides reduced(t, d) -> {W, W_t, W_d}, templated on the scalar so that the element
// kernel can be differentiated automatically, and
//   static LawInfo info();                          its name, parameters and shear modulus
//   static Law make(double E, const LawParams& p);  from the small-strain Young's modulus E
#include <map>
#include <string>
#include <vector>

namespace capsflow::shell {

template <class T>
struct StrainEnergy {
  T W, W_t, W_d;  // energy per unit undeformed volume and its partial derivatives
};

// One parameter of a law besides E (dimensionless): its key, default, allowed range and meaning.
struct LawParameter {
  std::string key;
  double value = 0;            // default
  double lo = 0, hi = 1e300;   // allowed: lo <= value <= hi (lo_open: lo < value)
  bool lo_open = false;
  std::string doc;
  std::string alias;  // another name users give it (Skalak's C for c11): suggested for it
};

struct LawInfo {
  std::string name;              // as in scene files: shell.law = "<name>"
  std::string doc;               // one line, with the equation
  double shear_modulus = 1.0 / 3;  // surface shear modulus Gs in units of E h (small strain)
  std::vector<LawParameter> params;
};

using LawParams = std::map<std::string, double>;

// p[key], or the parameter's default when p does not hold it.
double law_param(const LawInfo& info, const LawParams& p, const std::string& key);

}  // namespace capsflow::shell
