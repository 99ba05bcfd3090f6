// Cost of an OpenMP fork/join on this machine: empty regions, and a
// parallel for over n doubles, against the same loop serial.
#include <omp.h>
#include <chrono>
#include <cstdio>
#include <vector>
int main() {
  const int reps = 200000;
  for (int T : {1, 2}) {
    auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < reps; ++r) {
#pragma omp parallel num_threads(T)
      { asm volatile("" ::: "memory"); }
    }
    double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("empty region, %d threads: %.3f us\n", T, dt / reps * 1e6);
  }
  for (int n : {4000, 16000}) {
    std::vector<double> a(n, 1.0), b(n, 2.0);
    for (int T : {1, 2}) {
      auto t0 = std::chrono::steady_clock::now();
      for (int r = 0; r < 50000; ++r) {
#pragma omp parallel for schedule(static) num_threads(T)
        for (int i = 0; i < n; ++i) a[i] = a[i] * 0.999 + b[i];
      }
      double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("parallel for over %d doubles, %d threads: %.3f us (a[0] %g)\n", n, T, dt / 50000 * 1e6, a[0]);
    }
  }
}
