// Per-cycle peak and impulse of the wall-pressure sensors (forced-tanks.md,
// "Wall-pressure statistics"): the step accumulator and the per-cycle
// statistics on a synthetic signal with analytic peaks and impulses, then an
// SPH tank rolled by a tiny amplitude (hydrostatic oracle) in the forced mode.

#include "SphTestSupport.hpp"
#include "shipdynamics/CycleStatistics.hpp"
#include "shipdynamics/ForcedRoll.hpp"
#include "solver/SensorAccumulator.hpp"
#include "solver/SphTank.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

using slosh::Channel;
using slosh::ChannelKind;
using slosh::CycleStatistics;

namespace {

const double kPi = std::acos(-1.0);

// Per cycle k: p = b + A_k sin(pi (tau - tau0) / w) for tau = t - k T in
// [tau0, tau0 + w], else b. Wetted where p > p_thr: with s = (p_thr - b) / A
// (0 <= s < 1) the phase x = pi (tau - tau0)/w runs over [asin s, pi - asin s], so
//   impulse = b w (pi - 2 asin s) / pi + 2 A w sqrt(1 - s^2) / pi,
// and 0 when b + A <= p_thr (b < p_thr: the baseline alone is dry).
double analytic_impulse(double A, double b, double w, double p_thr) {
  if (b + A <= p_thr) return 0.0;
  const double s = (p_thr - b) / A;
  return b * w * (kPi - 2.0 * std::asin(s)) / kPi + 2.0 * A * w * std::sqrt(1.0 - s * s) / kPi;
}

}  // namespace

TEST_CASE("Sensor peaks and wetted impulses per cycle match half-sine pulses of known height and width",
          "[sph][sensors]") {
  const double T = 2.0, P0 = 1000.0 * 9.81 * 0.1, p_thr = 0.02 * P0, b = 0.01 * P0;  // baseline below the threshold
  const double w = 0.05 * T, tau0 = 0.3 * T;
  // Cycle 0 (the ramp, excluded) has a huge pulse; cycle 3 stays below the threshold (dry).
  const std::vector<double> A = {50.0 * P0, 1.2 * P0, 0.8 * P0, 0.005 * P0, 2.5 * P0, 1.0 * P0};
  const int n = 128, sub = 50, cycles = static_cast<int>(A.size());
  auto p_at = [&](double t) {
    const int k = std::min(cycles - 1, static_cast<int>(std::floor(t / T)));
    const double tau = t - k * T;
    return b + (tau >= tau0 && tau <= tau0 + w ? A[k] * std::sin(kPi * (tau - tau0) / w) : 0.0);
  };
  // The SPH tank's protocol: a step accumulator, read at every sample and restarted after it.
  slosh::sph::SensorAccumulator acc(p_thr);
  acc.start(p_at(0.0));
  std::vector<double> t = {0.0}, peak = {acc.peak(p_at(0.0))}, imp = {acc.integral()};
  const double ds = T / n, dt = ds / sub;
  for (int i = 1; i <= n * cycles; ++i) {
    acc.begin_interval();
    for (int j = 1; j <= sub; ++j) acc.step(dt, p_at((i - 1) * ds + j * dt));
    t.push_back(i * ds);
    peak.push_back(acc.peak(0.0));
    imp.push_back(acc.integral());
  }
  const Channel cp{"p_peak", "Pa", ChannelKind::MaxSinceSample, P0};
  const Channel ci{"p_impulse", "Pa s", ChannelKind::IntegralSinceSample, P0, p_thr};
  const CycleStatistics sp = slosh::cycle_statistics(cp, t, peak, T, T, cycles - 1);
  const CycleStatistics si = slosh::cycle_statistics(ci, t, imp, T, T, cycles - 1);
  REQUIRE(sp.per_cycle.size() == 5);
  REQUIRE(si.per_cycle.size() == 5);
  std::vector<double> peak_ref, imp_ref;
  for (int k = 1; k < cycles; ++k) {
    peak_ref.push_back((b + A[k]) / P0);
    imp_ref.push_back(analytic_impulse(A[k], b, w, p_thr) / (P0 * T));
  }
  for (int k = 0; k < 5; ++k) {
    INFO("cycle " << k + 1 << ": peak " << sp.dimensionless[k] << " (analytic " << peak_ref[k] << "), impulse "
                  << si.dimensionless[k] << " (analytic " << imp_ref[k] << ")");
    CHECK(sp.dimensionless[k] == Approx(peak_ref[k]).epsilon(1e-4));
    CHECK(si.dimensionless[k] == Approx(imp_ref[k]).epsilon(1e-3).margin(1e-12));
    CHECK(sp.per_cycle[k] == Approx(peak_ref[k] * P0).epsilon(1e-4));
    CHECK(si.per_cycle[k] == Approx(imp_ref[k] * P0 * T).epsilon(1e-3).margin(1e-9));
  }
  // The dry cycle has no impulse at all (the baseline b = 1 % of P0 is cut);
  // a wetted cycle's impulse is not that of the bare half-sine 2 A w / pi.
  CHECK(si.per_cycle[2] == 0.0);
  CHECK(si.wetted_cycles == 4);
  CHECK(std::abs(si.per_cycle[1] - 2.0 * A[2] * w / kPi) > 1e-3 * si.per_cycle[1]);
  // Mean and sample standard deviation (n - 1) of the analytic lists.
  const slosh::MeanStd mp = slosh::mean_std(peak_ref), mi = slosh::mean_std(imp_ref);
  CHECK(sp.dimensionless_stats.mean == Approx(mp.mean).epsilon(1e-4));
  CHECK(sp.dimensionless_stats.std == Approx(mp.std).epsilon(1e-3));
  CHECK(si.dimensionless_stats.mean == Approx(mi.mean).epsilon(1e-3));
  CHECK(si.dimensionless_stats.std == Approx(mi.std).epsilon(1e-3));
  double sum = 0, sq = 0;
  for (double x : {1.0, 2.0, 4.0}) sum += x, sq += x * x;
  CHECK(slosh::mean_std({1.0, 2.0, 4.0}).std == Approx(std::sqrt((sq - sum * sum / 3.0) / 2.0)));
  // Cycles that do not start on a sample time are refused (the aggregates would straddle two cycles).
  CHECK_THROWS_AS(slosh::cycle_statistics(ci, t, imp, T + 0.5 * ds, T, 2), std::invalid_argument);
}

namespace {

// 0.4 m x 0.2 m of water (800 particles, the study's pressure settings: Gaussian kernel,
// ghost walls, MLS every 20 steps, RK4) with three sensors on the left wall: submerged
// (5.5 cm above the bottom), submerged but below the wet threshold of 25 % of P0 (17.5 cm),
// dry (30 cm). The sensors' edges fall between the particle rows (z = 0.005 + 0.01 j):
// a row on an edge flickers in and out of the wall-force strip.
slosh::sph::SphTankSettings rest_tank() {
  return sphtest::settings_from_yaml(
      "tank: {breadth: 0.4, length: 1.0, height: 0.4, depth: 0.2,\n"
      "  sph: {kernel: gaussian, walls: ghost, particles: 800, integrator: rk4, density: mls,\n"
      "        sound_speed: 15, alpha: 0.05, sensors_left: [0.055, 0.175, 0.3], sensor_length: 0.03,\n"
      "        sensor_wet_threshold: 0.25}}\n");
}

// Rolled by 0.02 deg at T = 0.5 s (below the first sloshing period 0.75 s): the wall
// pressure departs from hydrostatic by about rho g (B/2) theta = 0.7 Pa. Three periods,
// the first one the ramp; statistics over periods 1 and 2.
const slosh::ForcedRollResult& rest_run() {
  static const slosh::ForcedRollResult r = [] {
    slosh::sph::SphTank tank(rest_tank());
    slosh::ForcedRollSettings s;
    s.amplitude = 0.02 * kPi / 180.0;
    s.omega = 2.0 * kPi / 0.5;
    s.periods = 3;
    s.ramp_periods = 1;
    s.analysis_periods = 2;
    return slosh::run_forced_roll(tank, s);
  }();
  return r;
}

const CycleStatistics& stats_of(const std::string& name) {
  for (const CycleStatistics& c : rest_run().cycle_stats)
    if (c.channel.name == name) return c;
  throw std::runtime_error("no statistics for " + name);
}

}  // namespace

TEST_CASE("A submerged sensor of a tank at rest peaks at the hydrostatic pressure and its impulse is p T",
          "[sph][sensors]") {
  const slosh::ForcedRollResult& r = rest_run();
  REQUIRE(r.failure.empty());
  REQUIRE(r.first_statistics_period == 1);
  const double T = 0.5, P0 = 1000.0 * 9.81 * 0.2, p_hydro = 1000.0 * 9.81 * 0.145;
  const CycleStatistics& peak = stats_of("tank_sph_p_left_0.055_peak");
  const CycleStatistics& imp = stats_of("tank_sph_p_left_0.055_impulse");
  REQUIRE(peak.per_cycle.size() == 2);
  REQUIRE(imp.per_cycle.size() == 2);
  CHECK(peak.channel.reference == Approx(P0));
  CHECK(imp.channel.threshold == Approx(0.25 * P0));
  for (int k = 0; k < 2; ++k) {
    INFO("cycle " << k + 1 << ": peak " << peak.per_cycle[k] << " Pa, impulse " << imp.per_cycle[k]
                  << " Pa s; rho g (d - z) = " << p_hydro << " Pa, times T = " << p_hydro * T << " Pa s");
    // The peak is the largest of ~770 step values of the noisy wall-force pressure:
    // above the hydrostatic value, by at most 3 % (measured: 1.1-1.3 %); the
    // impulse averages the noise: within 1 % (measured: 0.02 %).
    CHECK(peak.per_cycle[k] > p_hydro);
    CHECK(peak.per_cycle[k] < 1.03 * p_hydro);
    CHECK(imp.per_cycle[k] == Approx(p_hydro * T).epsilon(0.01));
    CHECK(imp.dimensionless[k] == Approx(imp.per_cycle[k] / (P0 * T)));
  }
  CHECK(imp.wetted_cycles == 2);
}

TEST_CASE("A dry sensor and a sensor below the wet threshold give no impulse and no wetted cycle", "[sph][sensors]") {
  const slosh::ForcedRollResult& r = rest_run();
  REQUIRE(r.failure.empty());
  const double p_shallow = 1000.0 * 9.81 * 0.025;  // rho g (d - z) at 17.5 cm
  const CycleStatistics& dry_peak = stats_of("tank_sph_p_left_0.3_peak");
  const CycleStatistics& dry_imp = stats_of("tank_sph_p_left_0.3_impulse");
  const CycleStatistics& low_peak = stats_of("tank_sph_p_left_0.175_peak");
  const CycleStatistics& low_imp = stats_of("tank_sph_p_left_0.175_impulse");
  for (int k = 0; k < 2; ++k) {
    INFO("cycle " << k + 1 << ": dry peak " << dry_peak.per_cycle[k] << " Pa; 17.5 cm sensor peak "
                  << low_peak.per_cycle[k] << " Pa (rho g (d - z) = " << p_shallow << " Pa), impulse "
                  << low_imp.per_cycle[k] << " Pa s");
    CHECK(dry_peak.per_cycle[k] == 0.0);
    CHECK(dry_imp.per_cycle[k] == 0.0);
    // Wet by the pressure it reads, but under 25 % of P0 at every step: cut.
    CHECK(low_peak.per_cycle[k] == Approx(p_shallow).epsilon(0.1));  // measured +3 %
    CHECK(low_imp.per_cycle[k] == 0.0);
  }
  CHECK(dry_imp.wetted_cycles == 0);
  CHECK(low_imp.wetted_cycles == 0);
}
