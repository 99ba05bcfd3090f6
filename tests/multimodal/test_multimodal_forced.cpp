// Forced roll of the tank alone, nonlinear and damped, in the time domain
// (GSL rk8pd) against the linear harmonic response of multimodal.md section 6.

#include "PrescribedRoll.hpp"
#include "ReferenceTank.hpp"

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
