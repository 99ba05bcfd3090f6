// Benchmark of the Cummins roll equation (issue 13, performance): the wall
// time of a record of 1000 natural roll periods of the ballast barge with
// the state-space radiation memory in an irregular sea (JONSWAP, one seed,
// the default 300 components), and the same with the multimodal case-1 tank;
// beside it, the same records in a regular wave at the natural frequency
// (frozen and Cummins), so that the cost of the memory states and of the sea
// are apart. One thread; medians of 3.
// Usage: cummins_bench [BALLAST_SCENE CASE1_SCENE]

#include "multimodal/MultimodalScene.hpp"
#include "shipdynamics/RollEquation.hpp"
#include "shipdynamics/Scene.hpp"
#include "shipdynamics/SeaState.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <vector>

using namespace slosh;

namespace {

double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct Timing {
  double wall = 0.0, cpu = 0.0;  // medians of 3
};

/// Wall and processor time of f, medians of 3 (the machine is shared: the
/// processor time of this one thread is the figure to read).
Timing median3(const std::function<void()>& f) {
  std::vector<double> w, c;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    f();
    c.push_back(cpu_seconds() - c0);
    w.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(w.begin(), w.end());
  std::sort(c.begin(), c.end());
  return {w[1], c[1]};
}

RollRunResult regular(const RollScene& sc, double w, double duration, bool cummins) {
  const HydroCoefficients c = sc.ship->hydro.at(w);
  const RegularWave wave{w, 7.35e-3, {}};
  RollScene s = sc;
  s.cummins = cummins;
  if (cummins && !s.radiation) s.radiation = ship_radiation(*s.ship);
  const RollEquation eq = wave_equation(s, c, wave);
  std::unique_ptr<TankModel> tank = sc.tank.make();
  CoupledSettings cs;
  cs.solver = sc.solver;
  cs.sample_interval = wave.period() / 32;
  CoupledRoll sim(eq, *tank, cs);
  return sim.run(duration, 0.0, 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string ballast = argc > 2 ? argv[1] : SLOSH_SOURCE_DIR "/data/scenes/barge_ballast.yaml";
  const std::string case1 = argc > 2 ? argv[2] : SLOSH_SOURCE_DIR "/data/scenes/barge_case1_multimodal.yaml";
  const TankRegistry tanks = {{"none", no_tank_type()}, {"multimodal", multimodal_tank_type()}};
  const RollScene b = load_scene(ballast, tanks), m = load_scene(case1, tanks);
  const double w0 = natural_roll_frequency(*b.ship), T0 = 2 * M_PI / w0;
  const double duration = 1000 * T0;
  const auto rad = ship_radiation(*b.ship);
  std::printf("# Cummins roll equation: records of 1000 natural roll periods (T0 = %.4f s, %.1f s), one thread\n", T0,
              duration);
  std::printf("# radiation memory: order %d (Hankel SVD fit of the B44 table with its tails), A44_inf %.4f kg m^2\n",
              rad->memory.order, rad->A_inf);
  std::printf("# solver %s, rtol %.0e, atol %.0e; samples every T/32; wall and processor time, medians of 3\n",
              ode_method_name(b.solver.method).c_str(), b.solver.rtol, b.solver.atol);

  SeaStateSettings s;
  s.spectrum = SpectrumKind::Jonswap;
  s.hs = 0.002;  // roll std about 0.45 deg
  s.tp = T0;
  s.gamma = 3.3;
  s.duration = duration;
  s.ramp_duration = 10 * T0;
  s.seeds = 1;
  s.jobs = 1;
  std::printf("# JONSWAP: Hs %.3g m, Tp = T0, gamma %.1f, %d components, one seed, ramp %.1f s\n", s.hs, s.gamma,
              s.components, s.ramp_duration);
  std::printf("%-38s %8s %8s %9s %10s %9s %12s\n", "case", "wall_s", "cpu_s", "target_s", "rhs_evals", "steps",
              "roll_std_deg");
  for (const auto* sc : {&b, &m}) {
    const bool tank = sc == &m;
    const double target = tank ? 10.0 : 2.0;
    RollRunResult r;
    Timing t = median3([&] { r = regular(*sc, w0, duration, false); });
    std::printf("%-38s %8.3f %8.3f %9s %10ld %9ld %12s\n",
                tank ? "case 1, regular wave, frozen" : "ballast, regular wave, frozen", t.wall, t.cpu, "-",
                r.stats.rhs_evals, r.stats.steps, "-");
    t = median3([&] { r = regular(*sc, w0, duration, true); });
    std::printf("%-38s %8.3f %8.3f %9s %10ld %9ld %12s\n",
                tank ? "case 1, regular wave, Cummins" : "ballast, regular wave, Cummins", t.wall, t.cpu, "-",
                r.stats.rhs_evals, r.stats.steps, "-");
    SeaStateResult sea;
    t = median3([&] { sea = run_seastate(*sc, s); });
    std::printf("%-38s %8.3f %8.3f %9.1f %10ld %9ld %12.5f\n",
                tank ? "case 1, JONSWAP, Cummins" : "ballast, JONSWAP, Cummins", t.wall, t.cpu, target,
                sea.seeds[0].solver.rhs_evals, sea.seeds[0].solver.steps, sea.seeds[0].roll_stats.std * 180 / M_PI);
    std::printf("#   (the sea-state record includes its %.1f s ramp: %.1f s simulated)\n", s.ramp_duration,
                s.ramp_duration + duration);
  }
  return 0;
}
