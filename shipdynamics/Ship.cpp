#include "shipdynamics/Ship.hpp"

#include "shipdynamics/bem/ShipHydro.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace slosh {

ShipSite Ship::site() const {
  ShipSite s;
  s.on_ship = true;
  s.rho = rho;
  s.g = g;
  s.keel_z = -KG;
  s.deck_z = depth - KG;
  return s;
}

namespace {

/// The GZ table through the shared strict CSV reader; heel in [0, 180] deg
/// and |arm| at most the breadth (a righting arm longer than the ship is
/// wide is a units mistake, not a hull).
GzCurve read_gz_table(const std::string& path, double breadth) {
  const NumberTable t = read_number_table(path, {"heel_deg", "arm"});
  std::vector<double> heel, arm;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double h = t.rows[i][0], a = t.rows[i][1];
    if (!(h >= 0 && h <= 180)) throw SceneError(t.where(i, 0) + ": expected a heel in [0, 180] deg, got " + std::to_string(h));
    if (!(std::abs(a) <= breadth))
      throw SceneError(t.where(i, 1) + ": expected an arm within +-" + std::to_string(breadth) +
                       " m (the ship's breadth), got " + std::to_string(a));
    heel.push_back(h);
    arm.push_back(a);
  }
  try {
    return GzCurve::table(heel, arm, path);
  } catch (const std::invalid_argument& e) {
    throw SceneError(e.what());
  }
}

/// Coefficients a hull of this size can have, whatever file they came from:
/// A44 <= rho L B D B^2 (the roll inertia of the water box the hull spans
/// about its centre, times 12), B44 <= 10 times the critical damping
/// 2 sqrt((J + A44) Delta GM), |alpha0| <= 10.
void check_hydro_physical(const HydroTable& t, const SceneSection& s, double rho, double g, double L, double B,
                          double D, double T, double GM, double J) {
  const double a_max = rho * L * B * D * B * B;
  const double delta_gm = rho * g * L * B * T * GM;
  for (double w : t.omegas()) {
    const HydroCoefficients c = t.at(w);
    const double b_max = 10 * 2 * std::sqrt((J + c.A44) * delta_gm);
    std::ostringstream m;
    m.precision(6);
    m << t.source() << ": at omega = " << w << " rad/s: ";
    if (!(c.A44 >= 0 && c.A44 <= a_max))
      m << "A44 = " << c.A44 << " kg m^2 is outside [0, " << a_max << "] (rho L B D B^2 of this ship)";
    else if (!(c.B44 >= 0 && c.B44 <= b_max))
      m << "B44 = " << c.B44 << " N m s is outside [0, " << b_max << "] (10 times the critical roll damping of this ship)";
    else if (!(std::abs(c.alpha0) <= 10))
      m << "alpha0 = " << c.alpha0 << " is outside [-10, 10]";
    else
      continue;
    throw SceneError(s.where("hydro_table") + ": " + m.str());
  }
}

}  // namespace

Ship load_ship(SceneSection& s) {
  std::string name = s.text("name");
  const double L = s.number("length", Range::length(), "m");
  const double B = s.number("breadth", Range::length(), "m");
  const double D = s.number("depth", Range::length(), "m");
  const double T = s.number("draft", Range{0.0, D, true, true}, "m");
  const double KG = s.number("KG", Range{0.0, D, false, true}, "m");
  // GM at most the breadth; J_S and Bq (both kg m^2) at most rho L B D B^2,
  // the roll inertia of a solid block of water the size of the hull, times 12.
  const double GM = s.number("GM", Range::positive_up_to(B), "m, at most the breadth");
  const double rho = s.number("water_density", 1000.0, Range::between(500.0, 2000.0), "kg/m^3");
  const double g = s.number("gravity", 9.81, Range::between(1.0, 20.0), "m/s^2");
  const double J_max = rho * L * B * D * B * B;
  const double J = s.number("roll_inertia", Range::positive_up_to(J_max), "kg m^2, at most rho L B D B^2");
  const double Bq = s.number("quadratic_damping", Range::between(0.0, J_max), "N m s^2, at most rho L B D B^2");

  SceneSection gz = s.section("gz");
  const std::string gz_model = gz.choice("model", {"wall_sided", "table"});
  GzCurve curve = gz_model == "table" ? read_gz_table(gz.file_path("file"), B) : GzCurve::wall_sided(GM, B, T);
  gz.finish();

  // hydro_table: a CSV roll table or a BEM file (shipdynamics/bem/ShipHydro.hpp).
  const bem::HydroSpec spec = bem::read_hydro_spec(s);
  HydroTable table = bem::hydro_table(spec, rho, g, rho * g * L * B * T * GM);
  check_hydro_physical(table, s, rho, g, L, B, D, T, GM, J);
  // Linear damping beyond the table's radiation B44 (docs/roll-model.md, "The Cummins form").
  const double Bv = s.number("viscous_damping", 0.0, Range::between(0.0, J_max), "N m s, at most rho L B D B^2");
  bem::RollRadiationData rad = bem::roll_radiation_data(spec, table, rho, g, rho * g * L * B * T * GM);
  s.finish();
  return Ship{name, L, B, D, T, KG, GM, J, Bq, rho, g, std::move(curve), std::move(table),
              Bv, rad.A_inf, std::move(rad.X)};
}

Ship load_ship(const std::string& path) {
  SceneSection s = SceneSection::load_file(path);
  return load_ship(s);
}

}  // namespace slosh
