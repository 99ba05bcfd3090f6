// The true steady state (issue 14): the sweep's roll_amplitude_deg against
// an independent periodic-orbit computation written here from the roll
// equation of docs/roll-model.md alone (GSL rk8pd for the period map, Newton
// with a difference Jacobian, its eigenvalues for the Floquet multipliers);
// the multimodal tank's orbit against a long march; the extrapolation of
// per-period amplitudes against sequences of known limit, and its refusal of
// a drift.

#include <catch2/catch.hpp>

#include "TestShips.hpp"
#include "apps/ResultTables.hpp"
#include "multimodal/MultimodalScene.hpp"
#include "shipdynamics/Scene.hpp"
#include "shipdynamics/Sweep.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <array>
#include <cmath>
#include <complex>
#include <memory>

using namespace slosh;

namespace {

constexpr double kDeg = 180 / M_PI;

struct Barge {
  double J, A44, B44, Bq, delta, GM, BM, Mw, w;
};

int barge_rhs(double t, const double y[], double f[], void* p) {
  const Barge& b = *static_cast<const Barge*>(p);
  const double phi = y[0], v = y[1], tn = std::tan(phi);
  const double gz = std::sin(phi) * (b.GM + 0.5 * b.BM * tn * tn);  // wall-sided formula
  f[0] = v;
  f[1] = (-b.delta * gz - b.B44 * v - b.Bq * v * std::abs(v) + b.Mw * std::sin(b.w * t)) / (b.J + b.A44);
  return GSL_SUCCESS;
}

/// The one-period map of the barge from t = 0 (the wave has no ramp), by
/// rk8pd at 1e-13; with amp, max |phi| over 4000 samples of the period.
std::array<double, 2> period_map(Barge& b, std::array<double, 2> y, double* amp = nullptr) {
  gsl_odeiv2_system sys{barge_rhs, nullptr, 2, &b};
  std::unique_ptr<gsl_odeiv2_driver, void (*)(gsl_odeiv2_driver*)> d(
      gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-4, 1e-13, 1e-13), gsl_odeiv2_driver_free);
  const double T = 2 * M_PI / b.w;
  const int per = amp ? 4000 : 1;
  double t = 0;
  if (amp) *amp = std::abs(y[0]);
  for (int k = 1; k <= per; ++k) {
    if (gsl_odeiv2_driver_apply(d.get(), &t, k * T / per, y.data()) != GSL_SUCCESS) throw std::runtime_error("rk8pd");
    if (amp) *amp = std::max(*amp, std::abs(y[0]));
  }
  return y;
}

struct Orbit {
  double amplitude, floquet_max;
};

/// Newton on P(y) = y from the state after 5 periods from rest; the Jacobian
/// by central differences; the multipliers are the 2x2 Jacobian's eigenvalues.
Orbit barge_orbit(Barge b) {
  std::array<double, 2> y{0, 0};
  for (int k = 0; k < 5; ++k) y = period_map(b, y);
  double J[2][2];
  for (int it = 0; it < 30; ++it) {
    const auto P = period_map(b, y);
    const double g0 = P[0] - y[0], g1 = P[1] - y[1];
    const double h[2] = {1e-6 * std::max(1e-3, std::abs(y[0])), 1e-6 * std::max(1e-3, std::abs(y[1]))};
    for (int j = 0; j < 2; ++j) {
      auto yp = y, ym = y;
      yp[j] += h[j];
      ym[j] -= h[j];
      const auto Pp = period_map(b, yp), Pm = period_map(b, ym);
      J[0][j] = (Pp[0] - Pm[0]) / (2 * h[j]);
      J[1][j] = (Pp[1] - Pm[1]) / (2 * h[j]);
    }
    // (J - I) dy = -g by Cramer's rule.
    const double a = J[0][0] - 1, bb = J[0][1], c = J[1][0], d = J[1][1] - 1, det = a * d - bb * c;
    const double dy0 = (-g0 * d + bb * g1) / det, dy1 = (-a * g1 + c * g0) / det;
    y[0] += dy0;
    y[1] += dy1;
    if (std::abs(dy0) < 1e-14 && std::abs(dy1) < 1e-13) break;
  }
  Orbit o;
  const auto P = period_map(b, y, &o.amplitude);
  REQUIRE(std::abs(P[0] - y[0]) < 1e-12);
  const double tr = J[0][0] + J[1][1], det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
  const std::complex<double> s = std::sqrt(std::complex<double>(tr * tr - 4 * det));
  o.floquet_max = std::max(std::abs(0.5 * (tr + s)), std::abs(0.5 * (tr - s)));
  return o;
}

double column(const app::Table<SweepPoint>& t, const std::string& name, const SweepPoint& p) {
  for (const auto& c : t)
    if (c.name == name) return c.value(p);
  throw std::out_of_range(name);
}

}  // namespace

TEST_CASE("BallastSweepSteadyAmplitudeIsTheIndependentPeriodicOrbit", "[ship][steady]") {
  const TankRegistry tanks = {{"none", no_tank_type()}};
  const RollScene sc = load_scene(test::data("scenes/barge_ballast.yaml"), tanks);
  REQUIRE(sc.sweep_omegas.size() == 13);
  REQUIRE(sc.ramp_periods == 0);
  const std::vector<SweepPoint> pts = run_sweep(sc, sc.sweep_omegas, 1);
  // Ship data typed from docs/roll-model.md section 2; the table read back from the CSV rows.
  const double rho = 1000, g = 9.81, Vol = 2.0 * 0.333 * 0.07;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double w = sc.sweep_omegas[i];
    const HydroCoefficients c = sc.ship->hydro.at(w);
    Barge b{0.692, c.A44, c.B44, 0.473, rho * g * Vol, 0.097, 0.333 * 0.333 / (12 * 0.07), 0, w};
    b.Mw = b.delta * b.GM * c.alpha0 * M_PI * 7.35e-3;
    const Orbit ref = barge_orbit(b);
    const double amp = column(app::sweep_table(), "roll_amplitude_deg", pts[i]);
    const double fl = column(app::sweep_table(), "floquet_max", pts[i]);
    INFO("omega " << w << ": slosh " << amp << " deg, floquet " << fl << "; orbit " << ref.amplitude * kDeg
                  << " deg, floquet " << ref.floquet_max << "; last periods "
                  << column(app::sweep_table(), "last_periods_amplitude_deg", pts[i]));
    CHECK(column(app::sweep_table(), "steady_method", pts[i]) == 1);  // shooting
    CHECK(amp == Approx(ref.amplitude * kDeg).epsilon(1e-5));
    CHECK(std::abs(fl - ref.floquet_max) < 1e-3);
    // Only the warm-up was marched (issue 14): no 30-period march beside the shooting.
    CHECK(column(app::sweep_table(), "periods_run", pts[i]) == sc.ramp_periods + sc.steady.warmup_periods);
  }
  // The study's 30-period protocol, run on its own, is 36 % high at 9.21 rad/s (issue 14).
  RollScene study = sc;
  study.steady.protocol = SteadyProtocol::Study;
  const WaveRunResult s30 = run_wave(study, 9.21);
  CHECK(s30.periods_run == 30);
  CHECK(s30.steady_state.amplitude * kDeg ==
        Approx(1.36 * column(app::sweep_table(), "roll_amplitude_deg", pts.back())).epsilon(0.01));
}

TEST_CASE("SweepProtocolStudyReportsTheLastPeriods", "[ship][steady]") {
  const TankRegistry tanks = {{"none", no_tank_type()}};
  const RollScene st = load_scene_string(
      "ship: " + test::data("ships/reference_barge.yaml") +
          "\nwaves: {steepness: 7.35e-3}\nsweep: {omega: [9.21], protocol: study}\n",
      "inline.yaml", tanks);
  REQUIRE(st.steady.protocol == SteadyProtocol::Study);
  const WaveRunResult r = run_wave(st, 9.21);
  CHECK(r.steady_state.method == SteadyMethod::LastPeriods);
  CHECK(r.steady_state.amplitude == r.steady.amplitude);
  CHECK(r.steady_state.amplitude * kDeg == Approx(0.1897).epsilon(1e-3));
}

TEST_CASE("Case1MultimodalOrbitIsWhereALongRunSettles", "[ship][steady][multimodal]") {
  const TankRegistry tanks = {{"none", no_tank_type()}, {"multimodal", multimodal_tank_type()}};
  RollScene sc = load_scene(test::data("scenes/barge_case1_multimodal.yaml"), tanks);
  const double w = 6.14;
  const WaveRunResult s = run_wave(sc, w);
  REQUIRE(s.steady_state.method == SteadyMethod::Shooting);
  REQUIRE(s.steady_state.floquet_max < 0.9);
  // The long march: the slowest transient is down by floquet_max^N < 1e-9.
  RollScene lng = sc;
  lng.steady.protocol = SteadyProtocol::Study;
  lng.steady.periods = 30 + static_cast<int>(std::ceil(std::log(1e-9) / std::log(s.steady_state.floquet_max)));
  const WaveRunResult L = run_wave(lng, w);
  INFO("orbit " << s.steady_state.amplitude * kDeg << " deg after " << s.steady_state.orbit_periods
                << " periods, floquet " << s.steady_state.floquet_max << "; " << lng.steady.periods
                << " periods marched " << L.steady.amplitude * kDeg << " deg");
  CHECK(s.steady_state.amplitude == Approx(L.steady.amplitude).epsilon(1e-6));
  // The 9.21 rad/s orbit, far from resonance: the 30-period figure is 39 % high.
  const WaveRunResult h = run_wave(sc, 9.21);
  REQUIRE(h.steady_state.method == SteadyMethod::Shooting);
  CHECK(h.steady.amplitude > 1.3 * h.steady_state.amplitude);
  CHECK(h.steady_state.floquet_max == Approx(0.955).margin(0.01));
}

TEST_CASE("ExtrapolationRecoversTheLimitOfAGeometricTransient", "[ship][steady]") {
  std::vector<double> a, beat;
  for (int n = 0; n < 20; ++n) {
    a.push_back(1.0 + 0.3 * std::pow(0.85, n));
    beat.push_back(2.0 + 0.4 * std::pow(0.9, n) * std::cos(2.1 * n + 0.3));
  }
  const AmplitudeExtrapolation e = extrapolate_amplitude(a);
  CHECK(e.good);
  CHECK(e.order == 1);
  CHECK(e.amplitude == Approx(1.0).epsilon(1e-9));
  CHECK(e.ratio == Approx(0.85).epsilon(1e-9));
  const AmplitudeExtrapolation b = extrapolate_amplitude(beat);
  CHECK(b.good);
  CHECK(b.order == 2);
  CHECK(b.amplitude == Approx(2.0).epsilon(1e-9));
  CHECK(b.uncertainty < 1e-8);
}

TEST_CASE("ExtrapolationRefusesADriftThatLooksSettled", "[ship][steady]") {
  // 0.1 % per period: three consecutive periods agree within 0.5 %, so the
  // study's early stop would end here; the extrapolation sees a drift.
  std::vector<double> drift;
  for (int n = 0; n < 16; ++n) drift.push_back(5.18 * (1 + 0.001 * n));
  const AmplitudeExtrapolation e = extrapolate_amplitude(drift);
  CHECK_FALSE(e.good);
  // The same drift with noise of 0.05 %.
  std::vector<double> noisy = drift;
  for (std::size_t n = 0; n < noisy.size(); ++n) noisy[n] *= 1 + 5e-4 * std::sin(12.9898 * n * n + 78.233);
  CHECK_FALSE(extrapolate_amplitude(noisy).good);
  // Noise alone about a level is a level.
  std::vector<double> level(16, 5.3);
  for (std::size_t n = 0; n < level.size(); ++n) level[n] *= 1 + 5e-4 * std::sin(12.9898 * n * n + 78.233);
  const AmplitudeExtrapolation l = extrapolate_amplitude(level);
  CHECK(l.good);
  CHECK(l.amplitude == Approx(5.3).epsilon(5e-4));
}

TEST_CASE("EarlyStopOnTheExtrapolationLandsWithinTheToleranceOfTheOrbit", "[ship][steady]") {
  const TankRegistry tanks = {{"none", no_tank_type()}};
  RollScene sc = load_scene(test::data("scenes/barge_ballast.yaml"), tanks);
  const RollScene shooting = sc;
  sc.steady.early_stop = true;
  sc.steady.periods = 300;
  sc.steady.shooting = false;  // march and extrapolate, as for a sub-stepped tank
  for (double w : {4.61, 9.21}) {
    const WaveRunResult r = run_wave(sc, w);
    const WaveRunResult orbit = run_wave(shooting, w);
    REQUIRE(orbit.steady_state.method == SteadyMethod::Shooting);
    REQUIRE(r.run.stopped_early);
    const double T = 2 * M_PI / w;
    const AmplitudeExtrapolation x =
        extrapolate_amplitude(steady_amplitude(r.run, T, r.periods_run, 1.0).per_period);
    INFO("omega " << w << ": stopped after " << r.periods_run << " periods at " << x.amplitude * kDeg << " +- "
                  << x.uncertainty * kDeg << " deg; orbit " << orbit.steady_state.amplitude * kDeg << " deg");
    REQUIRE(x.good);
    CHECK(r.steady_state.method == SteadyMethod::Extrapolated);
    CHECK(r.steady_state.amplitude == x.amplitude);
    const double A = orbit.steady_state.amplitude;
    CHECK(std::abs(x.amplitude - A) <= sc.steady.periodic_tolerance * A);
  }
}
