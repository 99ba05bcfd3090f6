#pragma once
// Tait (Batchelor) equation of state of weakly compressible SPH (docs/sph.md "Equations (Monaghan 1992)"):
//   P = B ((rho/rho0)^gamma - 1),  B = rho0 c_s^2 / gamma,  gamma = 7,
// and its inverse rho = rho0 (1 + P/B)^(1/gamma), used for the initial
// hydrostatic state and for the ghost particles.

#include "solver/Types.hpp"

#include <cmath>

namespace slosh::sph {

class TaitEquation {
 public:
  TaitEquation(Real rho0, Real sound_speed)
      : rho0_(rho0), c_(sound_speed), B_(rho0 * sound_speed * sound_speed / 7.0), inv_rho0_(1.0 / rho0) {}
  Real rho0() const { return rho0_; }
  Real sound_speed() const { return c_; }
  Real pressure(Real rho) const {
    const Real s = rho * inv_rho0_;
    const Real s2 = s * s;
    return B_ * (s2 * s2 * s2 * s - 1.0);  // gamma = 7, by multiplications
  }
  /// Inverse of pressure(); tensions beyond -B (no finite density) are clamped.
  Real density(Real p) const {
    const Real x = 1.0 + p / B_;
    // Near rest (|x - 1| < 1/4, every ghost of a weakly compressible flow)
    // x^(1/7) by three Newton steps on y^7 = x from y = 1 + (x - 1)/7
    // (error 0.06 (x-1)^2, then about 3 e^2 a step: below 1e-16 after three),
    // which costs a fifth of std::pow; further out std::pow.
    if (x > 0.75 && x < 1.25) {
      Real y = 1.0 + (x - 1.0) * (1.0 / 7.0);
      for (int k = 0; k < 3; ++k) {
        const Real y2 = y * y, y6 = y2 * y2 * y2;
        y -= (y6 * y - x) / (7.0 * y6);
      }
      return rho0_ * y;
    }
    return rho0_ * std::pow(x > 1e-6 ? x : 1e-6, 1.0 / 7.0);
  }

 private:
  Real rho0_, c_, B_, inv_rho0_;
};

}  // namespace slosh::sph
