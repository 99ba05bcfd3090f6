// The shallow-water tank's cost (issue 11, "Performance"): the 13-frequency,
// 30-period coupled case-2 sweep of the reference barge on one thread at
// 25, 50, 100, 200 and 400 cells, with its grid convergence (the largest
// relative change of the roll amplitude over the band against the twice-finer
// grid). Prints a Markdown table; the wall and processor times of the
// sweep are the median of `repeats` runs (argument 1, default 3) for the
// coarse grids, one run for 200 and 400 cells.
//
//   build-sw/benchmarks/shallow_water_bench [repeats]

#include "benchmarks/BenchOptions.hpp"
#include "shallowwater/ShallowWaterScene.hpp"
#include "shipdynamics/Scene.hpp"
#include "shipdynamics/Sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

using namespace slosh;

int main(int argc, char** argv) {
  int repeats = 3;
  try {
    if (argc > 2) throw std::invalid_argument("expected at most one argument, the repeats");
    if (argc > 1) repeats = bench::option_integer("repeats", argv[1]);
    if (repeats < 1) throw std::invalid_argument("repeats: expected at least 1, got " + std::to_string(repeats));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shallow_water_bench: %s\n", e.what());
    return 2;
  }
  const TankRegistry reg = {{"none", no_tank_type()}, {"shallow_water", shallow_water_tank_type()}};
  const std::vector<int> cells = {25, 50, 100, 200, 400};
  std::vector<std::vector<double>> amp(cells.size());
  std::vector<double> wall(cells.size()), cpu(cells.size());
  std::vector<long long> steps(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const std::string path = std::string(SLOSH_SOURCE_DIR) + "/validation/scenes/barge_case2_shallow_water_cells" +
                             std::to_string(cells[k]) + ".yaml";
    const RollScene sc = load_scene(path, reg);
    std::vector<double> w, c;
    const int n = cells[k] <= 100 ? repeats : 1;
    for (int r = 0; r < n; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      const std::vector<SweepPoint> pts = run_sweep(sc, sc.sweep_omegas, 1);
      c.push_back(double(std::clock() - c0) / CLOCKS_PER_SEC);
      w.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      amp[k].clear();
      for (const SweepPoint& p : pts) {
        if (!p.result.run.failure.empty()) std::fprintf(stderr, "failed: %s\n", p.result.run.failure.c_str());
        amp[k].push_back(p.result.steady.amplitude * 180 / M_PI);
      }
    }
    std::sort(w.begin(), w.end());
    std::sort(c.begin(), c.end());
    wall[k] = w[w.size() / 2];
    cpu[k] = c[c.size() / 2];
    std::fprintf(stderr, "%d cells: %.3f s wall, %.3f s processor (median of %d)\n", cells[k], wall[k], cpu[k], n);
  }
  std::printf("Case-2 barge, shallow-water tank, 13 frequencies x 30 periods, one thread\n\n");
  std::printf("| cells | wall [s] | processor [s] | peak roll [deg] | max rel. change vs 2x finer |\n|---|---|---|---|---|\n");
  for (std::size_t k = 0; k < cells.size(); ++k) {
    double d = NAN;
    if (k + 1 < cells.size()) {
      d = 0;
      for (std::size_t i = 0; i < amp[k].size(); ++i) d = std::max(d, std::abs(amp[k][i] / amp[k + 1][i] - 1));
    }
    std::printf("| %d | %.3f | %.3f | %.4f | %s |\n", cells[k], wall[k], cpu[k],
                *std::max_element(amp[k].begin(), amp[k].end()),
                std::isnan(d) ? "-" : (std::to_string(100 * d).substr(0, 5) + " %").c_str());
  }
  return 0;
}
