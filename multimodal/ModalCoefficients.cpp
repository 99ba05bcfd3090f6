#include "multimodal/ModalCoefficients.hpp"

#include <cmath>
#include <stdexcept>

namespace slosh::multimodal {

ModalCoefficients::ModalCoefficients(const TankSection& t, int n_modes) : tank(t), modes(n_modes) {
  if (modes < 1) throw std::invalid_argument("ModalCoefficients: at least one mode");
  const double B = t.breadth, h = t.depth, pi = M_PI;
  for (int n = 1; n <= modes; ++n) {
    const double kn = n * pi / B, En = std::tanh(kn * h);
    const bool odd = n % 2 == 1;
    k.push_back(kn);
    E.push_back(En);
    kappa.push_back(kn * En);
    sigma.push_back(std::sqrt(t.g * kn * En));
    mu.push_back(t.rho * B / (2.0 * kn * En));
    // Section 2: closed forms of the Omega and y projections (odd modes only).
    Y.push_back(odd ? -2.0 / (kn * kn) : 0.0);
    W.push_back(odd ? -4.0 * (1.0 - 1.0 / std::cosh(kn * h)) / (kn * kn * kn * En) : 0.0);
    S.push_back(odd ? 2.0 / kn * std::tanh(kn * h / 2.0) : 0.0);
    P.push_back(odd ? -4.0 * En / (n * pi) : 0.0);
  }
  // Section 3: J1_O = rho [h B^3/12 + (64 h^4/pi^5) sum_{j odd} tanh(j pi B/(2h))/j^5];
  // the tail after j = 20001 is below 1e-21 of the first term.
  double sum = 0.0;
  for (int j = 20001; j >= 1; j -= 2) sum += std::tanh(j * pi * B / (2.0 * h)) / std::pow(j, 5);
  J1_O = t.rho * (h * B * B * B / 12.0 + 64.0 * std::pow(h, 4) / std::pow(pi, 5) * sum);

  // Section 2 (d6..d10 checked against the exact m(beta) in the tests).
  const double E1 = std::tanh(pi / B * h), E2 = std::tanh(2 * pi / B * h), E3 = std::tanh(3 * pi / B * h);
  const double a = pi / B, a2 = a * a;
  d[0] = a * (E1 * E1 + 1.0) / (2.0 * E1);
  d[1] = a2 * (2.0 - E1 * E2) / (4.0 * E1 * E2);
  d[2] = a * (E1 * E2 - 1.0) / (2.0 * E2);
  d[3] = a * (E1 * E2 - 1.0) / E1;
  d[4] = a * (E1 * E1 * E2 - 2.0 * E1 - E2) / (2.0 * E1 * E1);
  d[5] = a2 * (-3.0) * (E1 * E2 + 3.0 * E2 * E3 - 4.0) / (8.0 * E1 * E2);
  d[6] = a * 3.0 * (E1 * E3 - 1.0) / (2.0 * E1);
  d[7] = a2 * (-3.0) * (E1 * E1 * E2 + 4.0 * E1 * E2 * E3 - 4.0 * E1 - 2.0 * E3) / (4.0 * E1 * E1 * E2);
  d[8] = a * 3.0 * (E1 * E2 * E3 - E1 - E2 - E3) / (2.0 * E1 * E2);
  d[9] = a * 3.0 * (E2 * E3 - 1.0) / (2.0 * E2);
}

double ModalCoefficients::viscous_damping_ratio(int n, double nu, double length) const {
  // Section 4, laminar Stokes layers on the side walls and the bottom,
  // xi_n = (1/B) sqrt(nu/(2 sigma_n)) [1 + (n pi - 2 k_n h)/sinh(2 k_n h)],
  // plus (1/L) sqrt(nu/(2 sigma_n)) for the two end walls (derivation in
  // docs/multimodal.md; checked against a quadrature of the slip velocity).
  const int i = n - 1;
  const double h = tank.depth, s = std::sqrt(nu / (2.0 * sigma[i]));
  const double x = 2.0 * k[i] * h;
  // For large k h the correction (n pi - x)/sinh(x) underflows to 0, as it should.
  double xi = s / tank.breadth * (1.0 + (n * M_PI - x) / std::sinh(x));
  if (length > 0.0) xi += s / length;
  return xi;
}

}  // namespace slosh::multimodal
