#pragma once
// Below this many elements (or nodes) a mesh loop runs serially: an OpenMP region costs more than
// the work of a small mesh (measured: 75 % of a 642-node capsule step was spent in libgomp).
// The shell's loops use the same threshold (shell/parallel.hpp).
namespace capsflow::meshes {
constexpr int kParallelMinItems = 2000;
}  // namespace capsflow::meshes
