// The SPH tank coupled to the roll of the reference barge (case 1 of
// docs/roll-model.md section 3) through the ship side's CoupledRoll: a coupled run
// is stable and keeps its liquid, and it rolls the barge like the multimodal
// tank in a gentle case where both are valid (within 5 % at the study's
// settings; closer, and the closer the finer, with less artificial viscosity).
// The pair loop's bands (`bands`: cell rows or columns) change only the
// order of the sums.

#include "multimodal/MultimodalScene.hpp"
#include "shipdynamics/Scene.hpp"
#include "shipdynamics/SteadyState.hpp"
#include "solver/SphScene.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <future>
#include <string>
#include <vector>

using namespace slosh;

namespace {

const TankRegistry& registry() {
  static const TankRegistry r = {{"none", no_tank_type()}, {"multimodal", multimodal_tank_type()}, {"sph", sph_tank_type()}};
  return r;
}

const double kPi = std::acos(-1.0);

// Case 1 with the given tank mapping, waves of steepness sw at 5.76 rad/s, `periods` periods.
RollScene case1(const std::string& tank, double sw, int periods) {
  const std::string text = "ship: " + std::string(SLOSH_SOURCE_DIR) + "/data/ships/reference_barge.yaml\n" +
                           "tank: {" + tank + "}\n" +
                           "waves: {steepness: " + std::to_string(sw) + "}\n" +
                           "sweep: {omega: [5.76], periods: " + std::to_string(periods) + "}\n";
  return load_scene_string(text, "case1-test.yaml", registry());
}

// The case-1 tank: across half the barge, h/B = 0.336, its bottom h/2 below G.
#define CASE1_TANK "breadth: 0.1665, length: 1.0, depth: 0.056, height: 0.098, "
// The study's SPH settings (barge_case1_sph.yaml) at n particles (and artificial viscosity alpha;
// `bands`, the pair loop's cell order, "auto" or one that sums the same pairs in another order).
std::string sph_tank(int n, double alpha = 0.01, const std::string& bands = "auto") {
  return "model: sph, " CASE1_TANK "sph: {bands: " + bands + ", particles: " + std::to_string(n) +
         ", h_over_dx: 1.29, kernel: cubic, walls: ghost, sound_speed: 10, viscosity: artificial, alpha: " +
         std::to_string(alpha) + ", xsph: true, tensile_correction: true, tensile_form: simplified, integrator: predictor-corrector, "
         "courant: 0.15}";
}
const char* kMultimodal = "model: multimodal, " CASE1_TANK "modes: 11, damping: {viscosity: 4.0e-5}";
const char* kBallast = "model: none";

// max |phi| (deg) in each of the first `periods` excitation periods.
std::vector<double> per_period_amplitude(const WaveRunResult& r, int periods) {
  const SteadyAmplitude s = steady_amplitude(r.run, 2 * kPi / r.omega, periods, 0.005);
  std::vector<double> a;
  for (double v : s.per_period) a.push_back(v * 180 / kPi);
  return a;
}

std::string list(const std::vector<double>& v) {
  std::string s;
  char b[16];
  for (double x : v) {
    std::snprintf(b, sizeof b, " %.2f", x);
    s += b;
  }
  return s;
}

}  // namespace

TEST_CASE("Coupled SPH barge case 1 stays stable over 20 periods and keeps its liquid mass exactly",
          "[sph][coupled]") {
  // The study's wave steepness, 200 particles (24 x 8).
  const RollScene sc = case1(sph_tank(200), 7.35e-3, 20);
  const WaveRunResult r = run_wave(sc, 5.76);
  INFO("stopped: " << r.stop_reason);
  REQUIRE(r.run.failure.empty());
  REQUIRE(r.periods_run == 20);
  const double mass = 1000.0 * 0.1665 * 0.056 * 1.0;  // rho B h L
  const std::vector<double>& m = r.run.history.column("tank_sph_liquid_mass");
  const std::vector<double>& v = r.run.history.column("tank_sph_max_speed");
  const std::vector<double>& phi = r.run.history.column("phi");
  REQUIRE(m.size() > 20 * 60);
  // Mass: the particles inside the tank, equal masses summing to rho B h L.
  int mass_changes = 0;
  for (double x : m) mass_changes += x != m.front();
  CHECK(m.front() == Approx(mass).epsilon(1e-12));
  CHECK(mass_changes == 0);
  // Stable: no particle faster than the linear wave speed sqrt(g h) (gentle
  // sloshing moves at a few cm/s), the roll of the last 10 periods no larger
  // than that of the first 10 (the start-up beating decays), and below 10 deg.
  const double v_max = *std::max_element(v.begin(), v.end());
  const std::vector<double> a = per_period_amplitude(r, 20);
  INFO("max particle speed " << v_max << " m/s; roll amplitude per period (deg):" << list(a));
  CHECK(v_max < std::sqrt(9.81 * 0.056));
  double late = 0, early = 0;
  for (int k = 0; k < 10; ++k) early = std::max(early, a[k]), late = std::max(late, a[10 + k]);
  CHECK(late < 1.2 * early);
  CHECK(std::abs(phi.back()) < 10 * kPi / 180);
}

// Small steepness (half the study's), 5.76 rad/s: the tank moves the roll far
// from the ballast condition (2.1 deg or less against 2.7-3.3 deg from the 4th
// period on), the liquid stays gentle, and the multimodal tank is valid. The
// start-up beating has not died out after 16 periods, so the runs are compared
// period by period: max |phi| in each of periods 4-16. Measured differences
// from the multimodal tank (mean, largest) with the ship's earlier default
// rtol 1e-8: 100 particles -4.4 %, 6.3 %; 141: -4.9 %, 6.1 %; 200: -4.2 %,
// 5.6 %; 400: -4.2 %, 5.6 %; with the default rtol 1e-9: 100 particles -3.6 %,
// 5.4 %; 200: -5.0 %, 5.6 %, the two 3.0 % apart (the coarse SPH moment is
// noisy, so the coupled history moves by about 1 % with the integrator's
// tolerance). The SPH results sit about 4-5 % below the multimodal tank at
// every resolution tried (the lead's 800-particle run: about -5.5 % at the
// peak): a model difference (the SPH liquid damps the roll a little more) that
// this range of resolutions does not shrink, so the tolerance stated here does
// not shrink either: 8 % in every period and 6 % on average, at 100 and at 200
// particles, and the two within 6 % of each other. Rounding alone moves these
// coarse runs by up to 2.5 % by period 16 (the baseline and the AVX2 build of
// the pair loop: 100 particles 2.69 against 2.72 deg, 200 particles 2.65
// against 2.59 deg; 100 vs 200 apart 1.8 % and 5.0 %), hence 6 % and not 4 %.
// What this shows is agreement at two coarse resolutions, not convergence
// (the gap does not shrink from 100 to 200 particles at this viscosity; the
// next test shows convergence with less of it): within 8 % in every period
// and 6 % on average.
TEST_CASE("Coupled SPH tanks of 100 and 200 particles roll the barge like the multimodal tank in gentle case 1",
          "[sph][coupled]") {
  const double sw = 3.675e-3;
  const int periods = 16;
  auto coarse = std::async(std::launch::async, [&] { return run_wave(case1(sph_tank(100), sw, periods), 5.76); });
  const WaveRunResult fine = run_wave(case1(sph_tank(200), sw, periods), 5.76);
  const WaveRunResult mm = run_wave(case1(kMultimodal, sw, periods), 5.76);
  const WaveRunResult bl = run_wave(case1(kBallast, sw, periods), 5.76);
  const WaveRunResult c = coarse.get();
  REQUIRE(c.run.failure.empty());
  REQUIRE(fine.run.failure.empty());
  REQUIRE(mm.run.failure.empty());
  const std::vector<double> a100 = per_period_amplitude(c, periods), a200 = per_period_amplitude(fine, periods);
  const std::vector<double> amm = per_period_amplitude(mm, periods), abl = per_period_amplitude(bl, periods);
  INFO("roll amplitude per period (deg)\n  SPH 100:" << list(a100) << "\n  SPH 200:" << list(a200)
                                                  << "\n  multimodal:" << list(amm) << "\n  ballast:" << list(abl));
  double worst100 = 0, worst200 = 0, mean100 = 0, mean200 = 0, apart = 0, tank_effect = 1e9;
  for (int k = 3; k < periods; ++k) {
    const double e100 = a100[k] / amm[k] - 1, e200 = a200[k] / amm[k] - 1;
    worst100 = std::max(worst100, std::abs(e100));
    worst200 = std::max(worst200, std::abs(e200));
    mean100 += e100 / (periods - 3);
    mean200 += e200 / (periods - 3);
    apart = std::max(apart, std::abs(a200[k] / a100[k] - 1));
    tank_effect = std::min(tank_effect, std::abs(amm[k] / abl[k] - 1));
  }
  INFO("against multimodal: 100 particles mean " << mean100 << ", worst " << worst100 << "; 200 particles mean "
                                                 << mean200 << ", worst " << worst200 << "; 100 vs 200: " << apart
                                                 << "; the tank changes the roll by at least " << tank_effect);
  CHECK(tank_effect > 0.25);  // the comparison means something
  CHECK(worst100 < 0.08);
  CHECK(worst200 < 0.08);
  CHECK(std::abs(mean100) < 0.06);
  CHECK(std::abs(mean200) < 0.06);
  CHECK(apart < 0.06);
}

// The 4-5 % gap of the test above is the artificial viscosity: with a fifth of
// the study's alpha (0.002) the SPH roll approaches the multimodal one as the
// particles get finer. Measured with sph_coupled_bench (max |phi| over periods
// 14-16, multimodal 2.781 deg): alpha 0.01: 100 particles -1.6 %, 200 -4.5 %,
// 400 -4.1 %; alpha 0.002: 100 -3.2 %, 200 +0.1 %, 400 -0.8 %.
// At 100 particles the order of the sums alone moves the mean difference of
// periods 4-16 by up to 1.5 % (it is rounding, amplified over 16 coupled
// periods): with the pair loop's bands of cell rows and of cell columns and
// the three builds of the pair loop (avx512, avx2, baseline) it is -3.7, -3.6,
// -3.4 (rows) and -2.2, -3.7, -2.9 % (columns); at 200 particles -2.5, -2.9,
// -2.4 and -2.7, -2.8, -2.6 %; at 400 -1.6, -2.0, -2.4 and -2.1, -2.8, -2.1 %.
// So one run per resolution cannot show "closer when finer" at 100 against 200
// particles; the mean of the two orders at each resolution does (-3.0 against
// -2.6 %, -3.6 / -2.8 %, -3.2 / -2.5 % in the three builds).
// Those figures are of 390be47. Since 931b2da (the angular momentum that the
// kinematic moment samples is summed in its own loop) the rounding differs
// again: 100 particles -2.6 / -3.7 % (rows / columns, avx512), -3.1 / -3.3
// (avx2), -3.4 / -3.1 (baseline); 200 particles -2.8 / -2.5, -2.8 / -2.4,
// -2.8 / -2.5; so the means -3.2 against -2.6, -3.2 / -2.6, -3.3 / -2.6 %;
// worst period at 200 4.1-4.9 %, last period at 200 -1.1 to +2.2 %.
TEST_CASE("Coupled SPH with little artificial viscosity converges to the multimodal roll in gentle case 1",
          "[sph][coupled]") {
  const double sw = 3.675e-3;
  const int periods = 16;
  auto sph = [&](int n, const char* bands) { return run_wave(case1(sph_tank(n, 0.002, bands), sw, periods), 5.76); };
  auto coarse_rows = std::async(std::launch::async, [&] { return sph(100, "rows"); });
  auto coarse_columns = std::async(std::launch::async, [&] { return sph(100, "columns"); });
  auto fine_rows = std::async(std::launch::async, [&] { return sph(200, "rows"); });
  const WaveRunResult fine_columns = sph(200, "columns");
  const WaveRunResult mm = run_wave(case1(kMultimodal, sw, periods), 5.76);
  const WaveRunResult runs[4] = {coarse_rows.get(), coarse_columns.get(), fine_rows.get(), fine_columns};
  const std::vector<double> amm = per_period_amplitude(mm, periods);
  double mean[4] = {0, 0, 0, 0}, worst[4] = {0, 0, 0, 0}, last[4] = {0, 0, 0, 0};
  for (int r = 0; r < 4; ++r) {
    REQUIRE(runs[r].run.failure.empty());
    const std::vector<double> a = per_period_amplitude(runs[r], periods);
    for (int k = 3; k < periods; ++k) {
      mean[r] += (a[k] / amm[k] - 1) / (periods - 3);
      worst[r] = std::max(worst[r], std::abs(a[k] / amm[k] - 1));
    }
    last[r] = a[periods - 1] / amm[periods - 1] - 1;
    INFO("SPH " << (r < 2 ? 100 : 200) << (r % 2 ? " columns" : " rows") << ": roll amplitude per period (deg)"
                << list(a));
  }
  INFO("multimodal:" << list(amm));
  INFO("mean against multimodal: 100 particles " << mean[0] << " (rows), " << mean[1] << " (columns); 200 particles "
                                                 << mean[2] << ", " << mean[3] << "; worst at 200 " << worst[2] << ", "
                                                 << worst[3] << "; last period at 200 " << last[2] << ", " << last[3]);
  const double mean100 = 0.5 * (mean[0] + mean[1]), mean200 = 0.5 * (mean[2] + mean[3]);
  CHECK(std::abs(mean[0]) < 0.05);
  CHECK(std::abs(mean[1]) < 0.05);
  CHECK(std::abs(mean[2]) < 0.035);
  CHECK(std::abs(mean[3]) < 0.035);
  CHECK(std::abs(mean200) < std::abs(mean100));  // closer when finer
  CHECK(worst[2] < 0.06);  // the build-up periods lag (measured 4.1-5.1 % over orders and builds)
  CHECK(worst[3] < 0.06);
  CHECK(std::abs(last[2]) < 0.025);  // the last period (measured -0.7 to +0.7 % at 390be47, -1.1 to +2.2 % since 931b2da)
  CHECK(std::abs(last[3]) < 0.025);
}
