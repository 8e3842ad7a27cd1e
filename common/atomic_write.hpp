#pragma once
// Atomic file output: write to "<path>.tmp.<pid>", flush, rename over <path>. A crash or Ctrl-C
// mid-write never leaves a truncated result behind. In an MPI job only rank 0 writes (common/comm.hpp).
#include <functional>
#include <iosfwd>
#include <string>

namespace capsflow {

// Calls write(os) on a temporary stream and moves the file into place. Throws capsflow::Error.
void write_atomic(const std::string& path, const std::function<void(std::ostream&)>& write);
// Convenience for a ready string.
void write_atomic(const std::string& path, const std::string& content);

}  // namespace capsflow
