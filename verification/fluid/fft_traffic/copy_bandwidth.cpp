// Memory bandwidth of this machine as a solve sees it: memcpy of 64 MB (read + write counted), five times.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

static double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
int main() {
  const size_t n = 64ull << 20;
  std::vector<double> a(n / 8, 1.0), b(n / 8, 2.0);
  for (int r = 0; r < 5; ++r) {
    const double t = now();
    std::memcpy(b.data(), a.data(), n);
    std::printf("memcpy 64 MB: %.2f GB/s (read + write)\n", 2.0 * n / (now() - t) / 1e9);
  }
}
