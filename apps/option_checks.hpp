#pragma once
// CLI11 validators for numeric options, with the wording of common/validate.hpp (the scene keys'
// checks): every numeric option of every subcommand is checked here, so inf, nan and values out
// of range are refused with the option's name (CLI11 prefixes it) and exit code 2.
//   sub.add_option("--E", a->E, "...")->check(option_checks::positive());
#include <string>

#include <CLI/CLI.hpp>

#include "common/validate.hpp"

namespace capsflow::app::option_checks {

template <class Rule>
CLI::Validator number(Rule rule, const std::string& description) {
  return CLI::Validator(
      [rule](std::string& in) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(in, v)) return "expected a number, got '" + in + "'";
        return rule(v);
      },
      description);
}

inline CLI::Validator positive() {
  return number([](double v) { return check::positive_message(v); }, "FINITE > 0");
}
inline CLI::Validator non_negative() {
  return number([](double v) { return check::non_negative_message(v); }, "FINITE >= 0");
}
inline CLI::Validator finite() {
  return number([](double v) { return check::finite_message(v); }, "FINITE");
}
inline CLI::Validator range(double lo, double hi, bool lo_open = false, bool hi_open = false) {
  return number(
      [=](double v) { return check::range_message(v, lo, hi, lo_open, hi_open); },
      std::string(lo_open ? "(" : "[") + check::show(lo) + ", " + check::show(hi) + (hi_open ? ")" : "]"));
}

}  // namespace capsflow::app::option_checks
