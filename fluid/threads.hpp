#pragma once
// Thread count of the fluid module (OpenMP loops and FFTW plans made afterwards). Default 1:
// oversubscribed OpenMP barriers on a shared machine cost far more than they gain.
namespace capsflow::fluid {
void set_threads(int n);
int threads();
}  // namespace capsflow::fluid
