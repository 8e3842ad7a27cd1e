#pragma once
// Range checks of user input, one wording everywhere (scene keys, --set, subcommand options):
//   "<where>: must be <rule>, got <value>"
// where = the key or option and its origin ("scene.toml:7: shell.G", "--set shell.G", "--E").
// Each check throws capsflow::Error; non-finite values (inf, nan) never pass a numeric check.
#include <string>

namespace capsflow::check {

std::string show(double v);  // shortest round-trip text; inf, -inf, nan spelled out

void finite(const std::string& where, double v);
void positive(const std::string& where, double v);      // finite, > 0
void non_negative(const std::string& where, double v);  // finite, >= 0
// finite, lo <= v <= hi; lo_open / hi_open make that end exclusive
void in_range(const std::string& where, double v, double lo, double hi, bool lo_open = false,
              bool hi_open = false);
void int_range(const std::string& where, long long v, long long lo, long long hi);

// The message the checks above would throw for v, or "" if v passes (for CLI validators).
std::string positive_message(double v);
std::string non_negative_message(double v);
std::string finite_message(double v);
std::string range_message(double v, double lo, double hi, bool lo_open = false, bool hi_open = false);

}  // namespace capsflow::check
