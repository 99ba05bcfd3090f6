#pragma once
// The 1-DOF roll equation of docs/roll-model.md section 1, in one of two
// radiation forms (scene key hydro.radiation):
//
// frozen (the default; the coefficients at one frequency w):
//   (J_S + A44(w)) phi'' = M_rest + M_damp + M_w + M_fl
//   M_damp = -(B44(w) + B_visc) phi' - Bq phi' |phi'|
//
// cummins (docs/roll-model.md, "The Cummins form"):
//   (J_S + A44_inf) phi'' = M_rest + M_mem + M_damp + M_w + M_fl
//   M_mem  = -mu = -C x,  x' = A x + B phi'   (RadiationStateSpace.hpp)
//   M_damp = -B_visc phi' - Bq phi' |phi'|
//
//   M_rest = -rho g Vol GZ(phi), B_visc the ship's viscous_damping, M_w(t)
//   a RollExcitation (a regular wave as in the frozen form, or a sea state).
// M_fl comes from the tank through the tank-moment interface; see CoupledRoll.
// The memory states x are part of the ODE state (ShipDriver).

#include "shipdynamics/HydroTable.hpp"
#include "shipdynamics/RadiationStateSpace.hpp"
#include "shipdynamics/RegularWave.hpp"
#include "shipdynamics/RollExcitation.hpp"
#include "shipdynamics/Ship.hpp"

#include <memory>

namespace slosh {

/// The moment terms of the roll equation at one instant (N m).
struct RollMoments {
  double restoring = 0.0;
  double radiation_memory = 0.0;  ///< -C x (Cummins form only)
  double damping_linear = 0.0;
  double damping_quadratic = 0.0;
  double wave = 0.0;
  double sum() const { return restoring + radiation_memory + damping_linear + damping_quadratic + wave; }
};

class RollEquation {
 public:
  /// Frozen form. coeff: A44, B44, alpha0 at the frequency the run uses (the
  /// excitation frequency, or for free decay the frequency the scene names).
  RollEquation(const Ship& ship, const HydroCoefficients& coeff, const RegularWave& wave);

  /// Cummins form: radiation memory and A44_inf from `radiation`, the wave
  /// moment from `excitation` (null: calm water). `wave` is the regular wave
  /// the excitation stands for (its period is what periodic-orbit shooting
  /// uses), or omega 0 for an irregular sea; coeff is kept for the outputs.
  RollEquation(const Ship& ship, std::shared_ptr<const CumminsRoll> radiation,
               std::shared_ptr<const RollExcitation> excitation, const RegularWave& wave = {},
               const HydroCoefficients& coeff = {});

  /// The ship's part of the roll inertia (kg m^2): J_S + A44(w), or J_S + A44_inf.
  double inertia() const { return inertia_; }
  /// The hydrodynamic added inertia in inertia(): A44(w) or A44_inf.
  double added_inertia() const { return inertia_ - ship_.roll_inertia; }
  /// The right-hand side moments at (t, phi, phi'); memory: the memory
  /// states x (memory_order() values; ignored by the frozen form).
  RollMoments moments(double t, double phi, double phi_dot, const double* memory = nullptr) const;
  /// Linear restoring coefficient C = Delta GZ'(0) (N m/rad).
  double restoring_stiffness() const { return delta_ * ship_.gz.initial_slope(); }

  /// Number of radiation memory states (0 in the frozen form).
  int memory_order() const { return cummins_ ? cummins_->memory.order : 0; }
  /// x' = A x + B phi' (memory_order() values).
  void memory_rate(const double* x, double phi_dot, double* x_dot) const;
  bool cummins() const { return cummins_ != nullptr; }
  const CumminsRoll* radiation() const { return cummins_.get(); }

  const Ship& ship() const { return ship_; }
  const HydroCoefficients& coefficients() const { return coeff_; }
  const RegularWave& wave() const { return wave_; }
  /// Frozen form: Delta GM alpha0 pi s_w (N m); Cummins form with a regular
  /// wave: the same; with a sea state: 0.
  double wave_moment_amplitude() const { return wave_amplitude_; }

 private:
  const Ship& ship_;
  HydroCoefficients coeff_;
  RegularWave wave_;
  double delta_;           // rho g Vol, N
  double wave_amplitude_ = 0.0;  // N m
  double inertia_ = 0.0, linear_damping_ = 0.0;
  std::shared_ptr<const CumminsRoll> cummins_;
  std::shared_ptr<const RollExcitation> excitation_;
};

/// Natural roll frequency of the ship with no liquid effect: the root of
/// w^2 (J_S + A44(w)) = Delta GM within the hydrodynamic table (GSL Brent).
/// Throws std::runtime_error if the table range holds no root.
double natural_roll_frequency(const Ship& ship);

/// The Cummins form's radiation data of a ship: the fit of its table's B44
/// (tails and settings of RadiationStateSpace.hpp), A44_inf from the ship's
/// hydro data when it has it, else Ogilvie's relation.
std::shared_ptr<const CumminsRoll> ship_radiation(const Ship& ship);

}  // namespace slosh
