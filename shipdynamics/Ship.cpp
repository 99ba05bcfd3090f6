#include "shipdynamics/Ship.hpp"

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

GzCurve read_gz_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the GZ table for reading");
  std::vector<double> heel, arm;
  std::string line;
  int lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line.rfind("heel_deg,arm", 0) != 0)
        throw SceneError(path + ":" + std::to_string(lineno) + ": expected the header 'heel_deg,arm'");
      header = true;
      continue;
    }
    std::stringstream ss(line);
    double a, b;
    char comma;
    if (!(ss >> a >> comma >> b) || comma != ',')
      throw SceneError(path + ":" + std::to_string(lineno) + ": expected two comma-separated numbers (heel_deg, arm)");
    heel.push_back(a);
    arm.push_back(b);
  }
  try {
    return GzCurve::table(heel, arm, path);
  } catch (const std::invalid_argument& e) {
    throw SceneError(e.what());
  }
}

}  // namespace

Ship load_ship(SceneSection& s) {
  const Range pos = Range::positive();
  std::string name = s.text("name");
  const double L = s.number("length", pos, "m");
  const double B = s.number("breadth", pos, "m");
  const double D = s.number("depth", pos, "m");
  const double T = s.number("draft", Range{0.0, D, true, true}, "m");
  const double KG = s.number("KG", Range{0.0, D, false, true}, "m");
  const double GM = s.number("GM", pos, "m");
  const double J = s.number("roll_inertia", pos, "kg m^2");
  const double Bq = s.number("quadratic_damping", Range::non_negative(), "N m s^2");
  const double rho = s.number("water_density", 1000.0, Range::between(500.0, 2000.0), "kg/m^3");
  const double g = s.number("gravity", 9.81, Range::between(1.0, 20.0), "m/s^2");

  SceneSection gz = s.section("gz");
  const std::string gz_model = gz.choice("model", {"wall_sided", "table"});
  GzCurve curve = gz_model == "table" ? read_gz_table(gz.file_path("file")) : GzCurve::wall_sided(GM, B, T);
  gz.finish();

  const std::string hydro_path = s.file_path("hydro_table");
  HydroTable table = [&] {
    try {
      return HydroTable::read_csv(hydro_path);
    } catch (const std::runtime_error& e) {
      throw SceneError(e.what());
    }
  }();
  s.finish();
  return Ship{name, L, B, D, T, KG, GM, J, Bq, rho, g, std::move(curve), std::move(table)};
}

Ship load_ship(const std::string& path) {
  SceneSection s = SceneSection::load_file(path);
  return load_ship(s);
}

}  // namespace slosh
