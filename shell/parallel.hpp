#pragma once
// Below this many elements (or nodes) the shell's loops run serially (the meshes' threshold).
#include "meshes/parallel.hpp"

namespace capsflow::shell {
constexpr int kParallelMinItems = meshes::kParallelMinItems;
}  // namespace capsflow::shell
