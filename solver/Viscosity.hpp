#pragma once
// Viscous pair terms Pi_ab of the momentum equation (sph.md "Viscosity"):
//   dv_a/dt -= sum_b m_b Pi_ab grad_a W_ab.
// Template parameters of the force loop (inlined, no virtual call per pair).
// vr = v_ab . r_ab, inv_r2e = 1 / (|r_ab|^2 + 0.01 h^2) (shared with other pair terms).

#include "solver/Types.hpp"

namespace slosh::sph {

/// Monaghan (1992) artificial viscosity with the approaching-pair switch:
///   Pi_ab = -alpha c_s h mu_ab / rho_ab,  mu_ab = v_ab . r_ab / (r^2 + 0.01 h^2)  if v_ab . r_ab < 0, else 0.
class MonaghanViscosity {
 public:
  static constexpr const char* name = "artificial";
  MonaghanViscosity(Real alpha, Real sound_speed, Real h) : k_(-2.0 * alpha * sound_speed * h) {}
  // A select rather than a branch: the sign of v_ab . r_ab is unpredictable,
  // and the select lets the pair loop vectorise.
  Real Pi(Real vr, Real inv_r2e, Real rho_a, Real rho_b) const {
    const Real pi = k_ * vr * inv_r2e / (rho_a + rho_b);  // rho_ab = (rho_a + rho_b)/2
    return vr < 0.0 ? pi : 0.0;
  }

 private:
  Real k_;
};

/// Cleary (1998) "real" viscosity, a consistent estimate of mu lap(v) / rho:
///   Pi_ab = -(2 xi mu / (rho_a rho_b)) v_ab . r_ab / (r^2 + 0.01 h^2),  xi = 4,
/// with the dynamic viscosity mu = rho0 nu.
class ClearyViscosity {
 public:
  static constexpr const char* name = "cleary";
  explicit ClearyViscosity(Real dynamic_viscosity) : k_(-8.0 * dynamic_viscosity) {}
  Real Pi(Real vr, Real inv_r2e, Real rho_a, Real rho_b) const { return k_ * vr * inv_r2e / (rho_a * rho_b); }

 private:
  Real k_;
};

}  // namespace slosh::sph
