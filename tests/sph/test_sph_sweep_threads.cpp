// Nested parallelism with the SPH tank (issue 15 part 3): a sweep of several
// frequencies, each SPH tank asking for more threads than the machine has,
// runs frequencies x tank threads within the cores (choose_split, frequencies
// first), builds every tank with the threads the split chose, and gives the
// same results, bit for bit, as a serial sweep on one thread.

#include "ship/TestShips.hpp"
#include "shipdynamics/Scene.hpp"
#include "shipdynamics/Sweep.hpp"
#include "solver/SphScene.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <mutex>
#include <set>
#include <thread>

using namespace slosh;

namespace {

// The case-1 tank of docs/roll-model.md at 100 particles, asking `threads` threads.
RollScene sph_sweep_scene(int threads) {
  const TankRegistry tanks = {{"sph", sph_tank_type()}};
  return load_scene_string("ship: " + test::data("ships/reference_barge.yaml") +
                               "\ntank: {model: sph, breadth: 0.1665, length: 1.0, depth: 0.056, height: 0.098, "
                               "sph: {particles: 100, h_over_dx: 1.29, kernel: cubic, walls: ghost, sound_speed: 10, "
                               "alpha: 0.01, xsph: true, integrator: predictor-corrector, threads: " +
                               std::to_string(threads) +
                               "}}\nwaves: {steepness: 7.35e-3}\nsweep:\n  omega: [7.29, 8.06, 8.83]\n"
                               "  periods: 1\n  analysis_periods: 1\n",
                           "sph.yaml", tanks);
}

}  // namespace

TEST_CASE("SPH tank parameters take part in the sweep's split of the cores", "[sph][threads][sweep]") {
  const RollScene sc = sph_sweep_scene(3);
  const auto* threaded = dynamic_cast<const ThreadedTankParams*>(sc.tank.params.get());
  REQUIRE(threaded != nullptr);
  CHECK(threaded->threads() == 3);
  const auto two = threaded->with_threads(2);
  const auto* t2 = dynamic_cast<const ThreadedTankParams*>(two.get());
  REQUIRE(t2 != nullptr);
  CHECK(t2->threads() == 2);
  CHECK(threaded->threads() == 3);  // the scene's own parameters unchanged
  CHECK(two->natural_frequency() == sc.tank.params->natural_frequency());
}

TEST_CASE("SPH sweep with more tank threads than cores runs the split and gives the serial results",
          "[sph][threads][sweep]") {
  RollScene sc = sph_sweep_scene(64);  // far more than any machine running CI
  std::mutex m;
  std::set<int> built;
  const auto make = sc.tank.factory;
  sc.tank.factory = [&, make](const TankParams& q) {
    const auto& t = dynamic_cast<const ThreadedTankParams&>(q);
    {
      std::lock_guard<std::mutex> lock(m);
      built.insert(t.threads());
    }
    return make(q);
  };
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const ParallelSplit want = choose_split(3, 3, 64, cores, true);
  INFO(cores << " cores: " << want.jobs << " at once x " << want.threads << " threads");
  CHECK(want.jobs * want.threads <= cores);
  const std::vector<SweepPoint> split = run_sweep(sc, sc.sweep_omegas, 3);
  CHECK(built == std::set<int>{want.threads});

  const RollScene serial_scene = sph_sweep_scene(1);
  const std::vector<SweepPoint> serial = run_sweep(serial_scene, serial_scene.sweep_omegas, 1);
  REQUIRE(split.size() == serial.size());
  for (std::size_t i = 0; i < serial.size(); ++i) {
    const WaveRunResult &a = serial[i].result, &b = split[i].result;
    INFO("omega = " << a.omega << " rad/s");
    REQUIRE(a.run.failure.empty());
    REQUIRE(b.run.failure.empty());
    CHECK(std::memcmp(&a.steady.amplitude, &b.steady.amplitude, sizeof(double)) == 0);
    REQUIRE(a.run.history.channels.size() == b.run.history.channels.size());
    for (std::size_t c = 0; c < a.run.history.channels.size(); ++c) {
      INFO("channel " << a.run.history.channels[c].name);
      const auto &x = a.run.history.columns[c], &y = b.run.history.columns[c];
      CHECK((x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0));
    }
  }
}
