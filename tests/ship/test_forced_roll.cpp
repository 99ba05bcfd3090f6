#include <catch2/catch.hpp>

#include "TestShips.hpp"
#include "shipdynamics/ForcedRoll.hpp"

#include <cmath>
#include <complex>

using namespace slosh;

TEST_CASE("FirstHarmonicRecoversAmplitudeAndPhaseLag", "[forced]") {
  // M = 3 sin(w t - 0.7) + 0.5 sin(3 w t) + 0.2: first harmonic 3, eps = 0.7 rad.
  const double w = 2.0, T = 2 * M_PI / w;
  std::vector<double> t, m;
  for (int i = 0; i < 5 * 64; ++i) {
    t.push_back(i * T / 64);
    m.push_back(3 * std::sin(w * t.back() - 0.7) + 0.5 * std::sin(3 * w * t.back()) + 0.2);
  }
  const FirstHarmonic h = first_harmonic(t, m, w, 2 * T, 5 * T);
  CHECK(h.amplitude == Approx(3.0).epsilon(1e-12));
  CHECK(h.phase_lag == Approx(0.7).epsilon(1e-12));
  CHECK(h.in_phase == Approx(3 * std::cos(0.7)).epsilon(1e-12));
  CHECK(h.quadrature == Approx(3 * std::sin(0.7)).epsilon(1e-12));
}

TEST_CASE("RigidLiquidOnTheRigOpposesTheAccelerationInPhase", "[forced]") {
  // A frozen liquid gives M = -I theta'' = I w^2 theta_a sin(w t): in phase, eps = 0.
  test::FrozenLiquidTank tank(2.0, 1e-3);
  ForcedRollSettings s;
  s.amplitude = 0.1;
  s.omega = 3.0;
  s.periods = 6;
  s.ramp_periods = 2;
  const ForcedRollResult r = run_forced_roll(tank, s);
  CHECK(r.harmonic.amplitude == Approx(2.0 * 9.0 * 0.1).epsilon(1e-9));
  CHECK(std::abs(r.harmonic.phase_lag) < 1e-9);
  CHECK(r.periodic);
}

TEST_CASE("DampedOneModeTankOnTheRigMatchesItsFrequencyResponse", "[forced]") {
  // c theta'' + m q'' + d q' + k q = 0 with theta = theta_a sin(w t):
  // q = c w^2 theta / (k - m w^2 + i d w);  M = -I theta'' - c q'' = w^2 (I theta + c q).
  const double I = 0.5, c = 0.3, m = 1.0, k = 100.0, d = 2.0, w = 4.0;
  test::OneModeTank tank(I, c, m, k, d);
  ForcedRollSettings s;
  s.amplitude = 0.05;
  s.omega = w;
  s.periods = 40;
  s.ramp_periods = 2;
  s.analysis_periods = 5;
  const ForcedRollResult r = run_forced_roll(tank, s);
  const std::complex<double> q = c * w * w / std::complex<double>(k - m * w * w, d * w);
  const std::complex<double> M = w * w * (I + c * q) * s.amplitude;  // complex amplitude of sin(w t)
  // M1 = Re(M e^{i w t}) on the sin basis: M_a = |M|, eps = -arg(M).
  CHECK(r.harmonic.amplitude == Approx(std::abs(M)).epsilon(1e-6));
  CHECK(r.harmonic.phase_lag == Approx(-std::arg(M)).epsilon(1e-5));
  CHECK(r.harmonic.quadrature > 0);  // a damped mode takes energy from the motion
  CHECK(r.periodic);
}

TEST_CASE("LightlyDampedTankOnTheRigReportsItsPeriodicOrbitNotTheTransient", "[forced][steady]") {
  // The one-mode tank above with a twentieth of the damping, rolled near its
  // natural frequency (10 rad/s): after 8 periods its free transient (decay
  // exp(-d/(2m) T) = 0.966 per period) is still there. The steady harmonic by
  // shooting is the frequency response, and where an independent long march
  // (study protocol, 1000 periods: 0.966^998 < 1e-14) settles.
  const double I = 0.5, c = 0.3, m = 1.0, k = 100.0, d = 0.1, w = 9.0, T = 2 * M_PI / w;
  test::OneModeTank tank(I, c, m, k, d);
  ForcedRollSettings s;
  s.amplitude = 0.05;
  s.omega = w;
  s.periods = 8;
  s.ramp_periods = 2;
  s.samples_per_period = 256;
  const ForcedRollResult r = run_forced_roll(tank, s);
  REQUIRE(r.steady_method == SteadyMethod::Shooting);
  const std::complex<double> q = c * w * w / std::complex<double>(k - m * w * w, d * w);
  const std::complex<double> M = w * w * (I + c * q) * s.amplitude;
  CHECK(r.harmonic.amplitude == Approx(std::abs(M)).epsilon(1e-6));
  CHECK(r.harmonic.phase_lag == Approx(-std::arg(M)).epsilon(1e-5));
  CHECK(r.floquet_max == Approx(std::exp(-d / (2 * m) * T)).epsilon(1e-3));
  CHECK(r.amplitude_uncertainty < 1e-6 * r.harmonic.amplitude);
  // The last 3 of 8 periods still carry the transient.
  CHECK(std::abs(r.last_periods.amplitude - std::abs(M)) > 1e-3 * std::abs(M));
  ForcedRollSettings lng = s;
  lng.periods = 1000;
  lng.steady = false;
  test::OneModeTank tank2(I, c, m, k, d);
  const ForcedRollResult L = run_forced_roll(tank2, lng);
  CHECK(L.steady_method == SteadyMethod::LastPeriods);
  CHECK(L.harmonic.amplitude == L.last_periods.amplitude);
  CHECK(r.harmonic.amplitude == Approx(L.harmonic.amplitude).epsilon(1e-6));
  CHECK(r.harmonic.phase_lag == Approx(L.harmonic.phase_lag).epsilon(1e-5));
}

TEST_CASE("RigHarmonicsOfAGeometricTransientAreExtrapolatedToTheirLimit", "[forced][steady]") {
  // A tank without an ODE state (sub-stepped models' path): the frozen liquid,
  // whose moment is periodic once the ramp ends, gives constant per-period
  // harmonics, extrapolated to themselves.
  test::FrozenLiquidTank tank(2.0, 1e-3);
  ForcedRollSettings s;
  s.amplitude = 0.1;
  s.omega = 3.0;
  s.periods = 10;
  s.ramp_periods = 2;
  const ForcedRollResult r = run_forced_roll(tank, s);
  CHECK(r.steady_method == SteadyMethod::Extrapolated);
  CHECK(r.harmonic.amplitude == Approx(2.0 * 9.0 * 0.1).epsilon(1e-9));
  CHECK(std::abs(r.harmonic.phase_lag) < 1e-9);
}
