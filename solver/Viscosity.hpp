#pragma once
// Viscous pair terms Pi_ab of the momentum equation (docs/sph.md "Equations (Monaghan 1992)"):
//   dv_a/dt -= sum_b m_b Pi_ab grad_a W_ab.
// Template parameters of the force loop (inlined, no virtual call per pair).
// vr = v_ab . r_ab, inv_r2e = 1 / (|r_ab|^2 + 0.01 h^2) (shared with other pair terms).
//
// Each viscosity has its own parameter struct, read from the scene by
// read() (Viscosity.cpp), and is built from it and the pair constants.
// Registered in ViscosityTypes at the end of this file.

#include "solver/Types.hpp"
#include "solver/VariantRegistry.hpp"

#include <string>

namespace slosh::sph {

/// Constants of the liquid and the resolution that pair terms are built from.
struct PairConstants {
  Real h = 0.0;            ///< m
  Real rho0 = 1000.0;      ///< kg/m^3
  Real sound_speed = 0.0;  ///< m/s
};

/// Parameters of one viscosity (each derives its own).
struct ViscosityParams {
  virtual ~ViscosityParams() = default;
  virtual std::string name() const = 0;
};

/// A viscosity gives Pi_ab = k v_ab . r_ab / ((r^2 + 0.01 h^2) D_ab) (and a
/// switch) through its density factor D_ab (density_factor()) and Pi(vr, x),
/// x = 1 / ((r^2 + 0.01 h^2) D_ab), which the pair loop computes in the one
/// division it makes per pair (ForceLoop.hpp).
///
/// Monaghan (1992) artificial viscosity with the approaching-pair switch:
///   Pi_ab = -alpha c_s h mu_ab / rho_ab,  mu_ab = v_ab . r_ab / (r^2 + 0.01 h^2)  if v_ab . r_ab < 0, else 0,
/// rho_ab = (rho_a + rho_b) / 2: D_ab = rho_a + rho_b, k = -2 alpha c_s h.
class MonaghanViscosity {
 public:
  static constexpr const char* name = "artificial";
  struct Params final : ViscosityParams {
    Real alpha = 0.02;  ///< scene key `alpha`
    std::string name() const override { return MonaghanViscosity::name; }
  };
  static std::shared_ptr<const Params> read(SceneSection& sph);
  MonaghanViscosity(const Params& p, const PairConstants& c) : k_(-2.0 * p.alpha * c.sound_speed * c.h) {}
  // A select rather than a branch: the sign of v_ab . r_ab is unpredictable,
  // and the select lets the pair loop vectorise.
  static Real density_factor(Real rho_a, Real rho_b) { return rho_a + rho_b; }
  Real Pi(Real vr, Real inv_r2e_d) const {
    const Real pi = k_ * vr * inv_r2e_d;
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
  struct Params final : ViscosityParams {
    Real kinematic_viscosity = 1e-6;  ///< m^2/s, nu; scene key `kinematic_viscosity`
    std::string name() const override { return ClearyViscosity::name; }
  };
  static std::shared_ptr<const Params> read(SceneSection& sph);
  ClearyViscosity(const Params& p, const PairConstants& c) : k_(-8.0 * (c.rho0 * p.kinematic_viscosity)) {}
  static Real density_factor(Real rho_a, Real rho_b) { return rho_a * rho_b; }  // D_ab, k = -2 xi mu
  Real Pi(Real vr, Real inv_r2e_d) const { return k_ * vr * inv_r2e_d; }

 private:
  Real k_;
};

/// The viscosities, each instantiated in the pair loop with every kernel (ForceRegistry.cpp).
using ViscosityTypes = TypeList<MonaghanViscosity, ClearyViscosity>;

/// The family's names and readers (from ViscosityTypes).
const VariantRegistry<ViscosityParams>& viscosity_registry();

}  // namespace slosh::sph
