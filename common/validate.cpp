#include "common/validate.hpp"

#include <charconv>
#include <cmath>

#include "common/error.hpp"

namespace capsflow::check {

std::string show(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string finite_message(double v) {
  return std::isfinite(v) ? "" : "must be a finite number, got " + show(v);
}

std::string positive_message(double v) {
  return std::isfinite(v) && v > 0 ? "" : "must be a finite number > 0, got " + show(v);
}

std::string non_negative_message(double v) {
  return std::isfinite(v) && v >= 0 ? "" : "must be a finite number >= 0, got " + show(v);
}

std::string range_message(double v, double lo, double hi, bool lo_open, bool hi_open) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  if (ok) return "";
  return "must be in " + std::string(lo_open ? "(" : "[") + show(lo) + ", " + show(hi) +
         (hi_open ? ")" : "]") + ", got " + show(v);
}

namespace {
void raise(const std::string& where, const std::string& msg) {
  if (!msg.empty()) throw Error(where + ": " + msg);
}
}  // namespace

void finite(const std::string& where, double v) {
  raise(where, finite_message(v));
}
void positive(const std::string& where, double v) {
  raise(where, positive_message(v));
}
void non_negative(const std::string& where, double v) {
  raise(where, non_negative_message(v));
}
void in_range(const std::string& where, double v, double lo, double hi, bool lo_open, bool hi_open) {
  raise(where, range_message(v, lo, hi, lo_open, hi_open));
}
void int_range(const std::string& where, long long v, long long lo, long long hi) {
  if (v < lo || v > hi)
    throw Error(where + ": must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                "], got " + std::to_string(v));
}

}  // namespace capsflow::check
