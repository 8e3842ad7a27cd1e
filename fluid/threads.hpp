#pragma once
// Thread count of the fluid module (OpenMP loops and FFTW plans made afterwards). Default 1:
// oversubscribed OpenMP barriers on a shared machine cost far more than they gain.
namespace capsflow::fluid {
void set_threads(int n);
int threads();
// Row pairs (my, ny - my) per chunk of the mode solves' parallel loops. Rows my and my + 1 are
// adjacent in the spectra and share a cache line at their border (a row is (nx/2 + 1) complex
// values, not a multiple of 64 bytes): with one pair per chunk the two threads mostly worked on
// neighbouring rows and passed those lines back and forth (measured, 96^3 window solve on two
// threads: the mode phase 1.2x faster than on one with 1 pair per chunk, 1.95x with 4).
constexpr int kKeysPerChunk = 4;
}  // namespace capsflow::fluid
