#pragma once
// A frequency sweep: one independent wave run per frequency, run on up to
// `jobs` threads. Each run has its own tank and integrator and writes only its
// own slot, so the results do not depend on how many run at once.

#include "shipdynamics/Scene.hpp"

#include <functional>
#include <vector>

namespace slosh {

struct SweepPoint {
  WaveRunResult result;
  double wall_s = 0.0;  ///< wall time of this frequency
};

/// progress(i, point) is called (serialised) as each frequency finishes.
std::vector<SweepPoint> run_sweep(const RollScene& scene, const std::vector<double>& omegas, int jobs,
                                  const std::function<void(std::size_t, const SweepPoint&)>& progress = {});

}  // namespace slosh
