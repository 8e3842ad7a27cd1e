#pragma once
// capsflow::Error — the one exception type user-facing code throws. The message names the
// file, line or parameter at fault; apps catch it, print it and exit non-zero.
#include <stdexcept>
#include <string>

namespace capsflow {

class Error : public std::runtime_error {
public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
  // "FILE:LINE: message" (line <= 0 omits it).
  Error(const std::string& file, int line, const std::string& what)
      : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what) {}
};

}  // namespace capsflow
