// Forced roll of the tank alone, nonlinear and damped, in the time domain
// (GSL rk8pd) against the linear harmonic response of docs/multimodal.md section 6.

#include "PrescribedRoll.hpp"
#include "ReferenceTank.hpp"
#include "shipdynamics/ForcedRoll.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>

using namespace slosh;
using namespace slosh::multimodal;
using namespace slosh_test;

TEST_CASE("DampedNonlinearForcedRollSettlesOnTheLinearHarmonicResponse", "[multimodal]") {
  // B = 1, h = 0.5, axis at O, theta = 0.01 cos(w t), w = 0.9 sigma_1, xi_n = 0.02.
  // Oracle: section 6 with the damping in the denominator,
  //   beta_n = -P_n theta [g - S_n w^2] / (sigma_n^2 - w^2 + 2 i xi sigma_n w),
  //   M_O = J1_O w^2 theta + rho w^2 sum beta_n W_n - rho g sum beta_n Y_n - rho B h^2 g theta / 2,
  // with P_n, S_n, Y_n, W_n = S_n Y_n in closed form here (J1_O from the reference).
  const double B = 1.0, h = 0.5, rho = 1000.0, g = 9.81, theta = 0.01, xi = 0.02;
  const std::complex<double> i(0.0, 1.0);
  auto p = reference_tank(0.0, 11);
  p.damping_ratios.assign(11, xi);
  const MultimodalTank tank(p);
  const double s1 = tank.natural_frequency(), w = 0.9 * s1, Tw = 2 * M_PI / w;
  std::complex<double> beta1, beta3, MO = 54.74812369 * w * w * theta - rho * B * h * h * g * theta / 2;
  for (int n = 1; n <= 11; n += 2) {
    const double k = n * M_PI / B, E = std::tanh(k * h), sn = std::sqrt(g * k * E);
    const double P = -4 * E / (n * M_PI), S = 2 / k * std::tanh(k * h / 2), Y = -2 / (k * k), W = S * Y;
    const std::complex<double> b = -P * theta * (g - S * w * w) / (sn * sn - w * w + 2.0 * i * xi * sn * w);
    if (n == 1) beta1 = b;
    if (n == 3) beta3 = b;
    MO += rho * w * w * b * W - rho * g * b * Y;
  }
  // Tolerance from the amplitude: the start transient left after t_s,
  // ~ exp(-xi sigma_1 t_s) of the response, and the nonlinear terms, which put
  // (k_1 beta_1)^2 (times O(10) coefficients) into the first harmonic.
  const double ts = 60 * Tw, k1 = M_PI / B;
  const double tol = 5 * std::exp(-xi * s1 * ts) + 50 * std::pow(k1 * std::abs(beta1), 2);
  PrescribedRoll rig(tank, RollHistory::harmonic_cos(theta, w), 1e-10, 1e-16);
  rig.advance_to(ts);
  std::vector<double> b1, b3, m;
  for (int k = 0; k < 4 * 64; ++k) {
    rig.advance_to(ts + k * Tw / 64);
    b1.push_back(rig.q()[0]);
    b3.push_back(rig.q()[2]);
    m.push_back(rig.moment());
  }
  const auto B1 = first_harmonic(b1, ts, Tw / 64, w), B3 = first_harmonic(b3, ts, Tw / 64, w);
  const auto M1 = first_harmonic(m, ts, Tw / 64, w);
  INFO("tolerance " << tol << "; beta_1 " << B1 << " vs " << beta1 << ", beta_3 " << B3 << " vs " << beta3
                    << ", M_O " << M1 << " vs " << MO);
  CHECK(std::abs(B1 - beta1) < tol * std::abs(beta1));
  CHECK(std::abs(B3 - beta3) < tol * std::abs(beta3));
  CHECK(std::abs(M1 - MO) < tol * std::abs(MO));
  // The liquid damps the motion: the moment's quadrature part opposes theta'.
  // With theta = theta_a cos(w t) and M = Re(M1 e^{i w t}): -<M theta'> = -Im(M1) theta_a w / 2 > 0.
  CHECK(std::imag(M1) * theta < 0.0);
}

namespace {

/// m1(w) of the harmonic balance of section 6 (undamped, beta_1 = A cos w t).
double hb_m1(const ModalCoefficients& c, double w) {
  const auto& d = c.d;
  const double s2 = c.sigma[1], w2 = w * w;
  const double p0 = (d[3] - d[4]) * w2 / (2 * s2 * s2), p2 = (d[3] + d[4]) * w2 / (2 * (s2 * s2 - 4 * w2));
  return d[1] / 2 + d[0] * p0 + (2 * d[2] - d[0] / 2) * p2;
}

}  // namespace

TEST_CASE("HarmonicBalanceCubicCoefficientIsTheBackboneOfTadjbakhshAndKeller", "[multimodal]") {
  // At w = sigma_1 the forced cubic coefficient gives the free backbone:
  // omega^2/sigma_1^2 = 1 - m1 A^2  <=>  TK coefficient = -m1(sigma_1)/k1^2.
  const ModalCoefficients ref({1.0, 0.5, 1000.0, 9.81}, 3);
  CHECK_THAT(hb_m1(ref, ref.sigma[0]), Catch::Matchers::WithinRel(1.92103, 1e-5));
  for (double ratio : {0.3, 0.5, 1.0}) {
    const ModalCoefficients c({1.0, ratio, 1000.0, 9.81}, 3);
    const double E = c.E[0], E2 = E * E, tk = (9 / (E2 * E2) - 12 / E2 - 3 - 2 * E2) / 32;
    CHECK_THAT(-hb_m1(c, c.sigma[0]) / (c.k[0] * c.k[0]), Catch::Matchers::WithinRel(tk, 1e-10));
  }
}

TEST_CASE("NearResonantForcedAmplitudeFollowsTheHarmonicBalance", "[multimodal]") {
  // B = 1, h = 0.5 (soft spring), rolled about the bottom centre (l = 0.5) with
  // theta = theta_a cos(w t) at w = 0.95 sigma_1, xi = 0.005; theta_a gives a
  // linear beta_1 of 0.03 m (k1 A = 0.094). The harmonic balance with the
  // damping, ((sigma1^2 - w^2) - w^2 m1 A^2)^2 A^2 + (2 xi sigma1 w A)^2 = (P1 F_a)^2,
  // predicts the steady first harmonic; its own error is O((k1 A)^4) relative to A.
  const double xi = 0.005, l = 0.5;
  auto p = reference_tank(l, 5);
  p.damping_ratios.assign(5, xi);
  const MultimodalTank tank(p);
  const auto& c = tank.coefficients();
  const double s1 = c.sigma[0], w = 0.95 * s1, g = 9.81;
  const double forcing = g - (c.S[0] - l) * w * w;  // F_a / theta_a
  const double theta = 0.03 * std::abs(s1 * s1 - w * w) / std::abs(c.P[0] * forcing);
  const double rhs = std::pow(c.P[0] * forcing * theta, 2), m1 = hb_m1(c, w);
  auto f = [&](double A) {
    return std::pow((s1 * s1 - w * w) - w * w * m1 * A * A, 2) * A * A + std::pow(2 * xi * s1 * w * A, 2) - rhs;
  };
  double lo = 0.0, hi = 0.1;  // f is increasing on [0, 0.1] here
  for (int it = 0; it < 200; ++it) (f(0.5 * (lo + hi)) < 0 ? lo : hi) = 0.5 * (lo + hi);
  const double A_hb = 0.5 * (lo + hi);
  const double A_lin = std::sqrt(rhs / (std::pow(s1 * s1 - w * w, 2) + std::pow(2 * xi * s1 * w, 2)));

  const double Tw = 2 * M_PI / w, ts = 400.0;  // exp(-xi sigma1 ts) = 2e-5
  PrescribedRoll rig(tank, RollHistory::harmonic_cos(theta, w), 1e-10, 1e-15);
  rig.advance_to(std::ceil(ts / Tw) * Tw);
  const double t0 = rig.t();
  std::vector<double> b1;
  for (int k = 0; k < 8 * 64; ++k) {
    rig.advance_to(t0 + k * Tw / 64);
    b1.push_back(rig.q()[0]);
  }
  const double A = std::abs(first_harmonic(b1, t0, Tw / 64, w));
  INFO("first harmonic " << A << " m, harmonic balance " << A_hb << " m, linear " << A_lin << " m");
  CHECK(std::abs(A - A_hb) < 2e-3 * A_hb);
  CHECK(std::abs(A - A_hb) < 0.1 * std::abs(A_hb - A_lin));  // the balance explains the nonlinear shift
}

TEST_CASE("ForcedRigSteadyHarmonicOfTheMultimodalTankIsWhereALongMarchSettles", "[multimodal][forced][steady]") {
  // The damped 11-mode tank above on the rig, theta = 0.01 sin(w t) at
  // w = 0.9 sigma_1, 10 periods: the harmonic of its periodic orbit by
  // shooting against an independent long march (the study's protocol) of
  // N periods, floquet_max^N < 1e-10, and against the last 3 of the 10
  // periods, which still carry the start transient.
  auto p = reference_tank(0.0, 11);
  p.damping_ratios.assign(11, 0.02);
  MultimodalTank tank(p);
  ForcedRollSettings s;
  s.amplitude = 0.01;
  s.omega = 0.9 * tank.natural_frequency();
  s.periods = 10;
  s.samples_per_period = 128;
  s.solver.rtol = 1e-10;
  s.solver.atol = 1e-14;
  const ForcedRollResult r = run_forced_roll(tank, s);
  REQUIRE(r.steady_method == SteadyMethod::Shooting);
  REQUIRE(r.floquet_max > 0.5);
  REQUIRE(r.floquet_max < 0.95);
  ForcedRollSettings lng = s;
  lng.steady = false;
  lng.periods = 10 + static_cast<int>(std::ceil(std::log(1e-10) / std::log(r.floquet_max)));
  MultimodalTank tank2(p);
  const ForcedRollResult L = run_forced_roll(tank2, lng);
  INFO("shooting " << r.harmonic.amplitude << " N m at " << r.harmonic.phase_lag << " rad (floquet " << r.floquet_max
                   << "); " << lng.periods << " periods marched " << L.harmonic.amplitude << " N m at "
                   << L.harmonic.phase_lag << " rad; last 3 of 10: " << r.last_periods.amplitude);
  CHECK(r.harmonic.amplitude == Approx(L.harmonic.amplitude).epsilon(1e-6));
  CHECK(std::abs(r.harmonic.phase_lag - L.harmonic.phase_lag) < 1e-6);
  CHECK(std::abs(r.last_periods.amplitude - L.harmonic.amplitude) > 1e-4 * L.harmonic.amplitude);
}
