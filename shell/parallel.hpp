#pragma once
// Below this many elements (or nodes) the shell's loops run serially: an OpenMP region costs more
// than the work of a small mesh (measured: 75 % of a 642-node capsule step was spent in libgomp).
namespace capsflow::shell {
constexpr int kParallelMinItems = 2000;
}  // namespace capsflow::shell
