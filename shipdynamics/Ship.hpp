#pragma once
// The ship as an immutable model: hull particulars, mass properties, damping,
// restoring arm and hydrodynamic table (docs/roll-model.md sections 1-2).

#include "shipdynamics/GzCurve.hpp"
#include "shipdynamics/HydroTable.hpp"
#include "shipdynamics/SceneSection.hpp"
#include "shipdynamics/TankModel.hpp"

#include <complex>
#include <optional>
#include <string>
#include <vector>

namespace slosh {

struct Ship {
  std::string name;
  double length = 0.0;        ///< L_b, m
  double breadth = 0.0;       ///< B_b, m
  double depth = 0.0;         ///< hull height, m
  double draft = 0.0;         ///< T, m
  double KG = 0.0;            ///< height of G (solid masses) above the keel, m
  double GM = 0.0;            ///< metacentric height of the solid masses, m
  double roll_inertia = 0.0;  ///< J_S, dry roll inertia about G, kg m^2
  double quadratic_damping = 0.0;  ///< Bq, N m s^2
  double rho = 1000.0;        ///< water density, kg/m^3
  double g = 9.81;            ///< m/s^2
  GzCurve gz;
  HydroTable hydro;
  /// B_visc, N m s: linear damping beyond the table's radiation B44 (viscous,
  /// bilge keels; ship key viscous_damping, default 0). Both radiation forms
  /// add it (docs/roll-model.md, "The Cummins form").
  double viscous_damping = 0.0;
  /// A44 at infinite frequency from the BEM file, when it has it (kg m^2).
  std::optional<double> A44_inf;
  /// X44(w) per unit wave amplitude at hydro.omegas() (N m/m, e^{+i w t},
  /// the ship's heading): from the BEM file, or for a CSV table the model's
  /// Delta GM alpha0 k e^{-i pi/2}, k = w^2/g (docs/hydrodynamics.md).
  std::vector<std::complex<double>> roll_excitation;

  /// Displaced volume, constant with heel for the box barge (m^3).
  double volume() const { return length * breadth * draft; }
  /// Delta = rho g Vol, the displacement as a weight (N).
  double displacement_weight() const { return rho * g * volume(); }
  /// Where tanks sit: heights measured from G.
  ShipSite site() const;
};

/// Reads a ship file (data/ships/*.yaml); throws SceneError naming file and key.
Ship load_ship(const std::string& path);
/// Reads the keys of an already opened ship mapping (so scenes can embed one).
Ship load_ship(SceneSection& s);

}  // namespace slosh
