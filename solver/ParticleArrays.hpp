#pragma once
// Particle data as a structure of arrays (one contiguous array per field),
// separate from the algorithms that read it. Positions and velocities are in
// the tank frame (origin on the roll axis, tank-fixed y, z axes; Types.hpp).

#include "solver/Types.hpp"

#include <cstddef>
#include <vector>

namespace slosh::sph {

struct ParticleArrays {
  std::vector<Real> y, z;    ///< m, position relative to the roll axis
  std::vector<Real> vy, vz;  ///< m/s, velocity relative to the tank
  std::vector<Real> rho;     ///< kg/m^3
  Real mass = 0.0;           ///< kg/m, equal for all particles (per unit tank length)

  std::size_t size() const { return y.size(); }
  void resize(std::size_t n) {
    y.resize(n);
    z.resize(n);
    vy.resize(n);
    vz.resize(n);
    rho.resize(n);
  }
  Vec2 position(std::size_t i) const { return {y[i], z[i]}; }
  Vec2 velocity(std::size_t i) const { return {vy[i], vz[i]}; }
};

/// Time derivatives of the particle fields for one force evaluation.
struct ParticleRates {
  std::vector<Real> ay, az;    ///< m/s^2, total acceleration relative to the tank (pair forces + body force)
  std::vector<Real> fy, fz;    ///< m/s^2, the part from the pair and wall forces only (the wall load)
  std::vector<Real> drho;      ///< kg/m^3/s
  std::vector<Real> uy, uz;    ///< m/s, the velocity that moves the particle (v, or the XSPH velocity)
  /// 1/s, max over the fluid particles a and their partners b of |v_ab . r_ab| / (r^2 + 0.01 h^2)
  /// (Courant condition; only this maximum is needed, so no per-particle array).
  Real sigma_max = 0.0;

  void resize(std::size_t n) {
    for (auto* v : {&ay, &az, &fy, &fz, &drho, &uy, &uz}) v->assign(n, 0.0);
    sigma_max = 0.0;
  }
};

}  // namespace slosh::sph
