#include "shipdynamics/bem/ShipHydro.hpp"

#include <cmath>
#include <sstream>

namespace slosh::bem {

HydroSpec read_hydro_spec(SceneSection& s) {
  HydroSpec h;
  h.path = s.file_path("hydro_table");
  SceneSection hy = s.optional_section("hydro");
  std::vector<std::string> formats = {"csv"};
  for (const auto& f : bem_formats()) formats.push_back(f);
  if (hy.has("format"))
    h.format = hy.choice("format", formats);
  else
    try {
      h.format = format_from_extension(h.path);
    } catch (const SceneError& e) {
      s.fail("hydro_table", e.what());
    }
  // Only the keys that apply to the format are read (and recorded in the resolved scene).
  auto refuse = [&](const char* key, const char* why) {
    if (hy.has(key)) hy.fail(key, why);
  };
  if (h.format == "csv") {
    if (hy.has("dof") && hy.integer("dof", Range::between(1, 6000)) != 4)
      hy.fail("dof", "a CSV table holds roll only; expected 4 or no key");
    refuse("heading_deg", "a CSV table has no heading (its alpha0 is for the model's beam wave); remove the key");
  } else {
    h.dof = hy.integer("dof", 4, Range::between(1, 6000));
    h.heading_deg = hy.number("heading_deg", 90.0, Range::between(-360.0, 360.0), "deg");
  }
  if (h.format == "wamit")
    h.ulen = hy.number("ulen", 1.0, Range::positive(), "m");
  else
    refuse("ulen", "ULEN applies to WAMIT's non-dimensional files only; remove the key");
  hy.finish();
  return h;
}

DofCurve roll_curve(const HydroSpec& spec, double rho, double g) {
  BemReadOptions o;
  o.rho = rho;
  o.g = g;
  o.ulen = spec.ulen;
  const BemData d = read_bem(spec.path, spec.format, o);
  auto differs = [](double a, double b) { return std::abs(a - b) > 1e-6 * std::abs(b); };
  if (differs(d.rho, rho) || differs(d.g, g)) {
    std::ostringstream m;
    m << spec.path << ": the coefficients were computed with rho = " << d.rho << " kg/m^3 and g = " << d.g
      << " m/s^2, the ship has water_density " << rho << " and gravity " << g << "; make them agree";
    throw SceneError(m.str());
  }
  return dof_curve(d, spec.dof, spec.heading_deg * M_PI / 180.0);
}

HydroTable hydro_table(const HydroSpec& spec, double rho, double g, double delta_GM) {
  try {
    if (spec.format == "csv") return HydroTable::read_csv(spec.path);
    const DofCurve c = roll_curve(spec, rho, g);
    if (c.X.empty())
      throw SceneError(c.source + ": no wave excitation in the file (WAMIT: the .3 file; Capytaine: excitation_force); "
                       "the roll equation needs the wave moment");
    std::vector<double> alpha0;
    for (std::size_t f = 0; f < c.omega.size(); ++f)
      alpha0.push_back(std::abs(c.X[f]) / (delta_GM * wave_number(c.omega[f], c.g, c.water_depth)));
    return HydroTable(c.omega, c.A, c.B, alpha0, c.source);
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {  // HydroTable's runtime_error / invalid_argument
    throw SceneError(e.what());
  }
}

RollRadiationData roll_radiation_data(const HydroSpec& spec, const HydroTable& table, double rho, double g,
                                      double delta_GM) {
  RollRadiationData r;
  if (spec.format == "csv") {
    // The model's wave moment Delta GM alpha0 pi s_w sin(w t) with pi s_w = k zeta:
    // per unit amplitude Delta GM alpha0 k, a quarter period behind the elevation cos(w t).
    for (double w : table.omegas())
      r.X.push_back(std::polar(delta_GM * table.at(w).alpha0 * w * w / g, -M_PI / 2));
    return r;
  }
  try {
    const DofCurve c = roll_curve(spec, rho, g);
    r.A_inf = c.A_inf;
    r.X = c.X;
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    throw SceneError(e.what());
  }
  return r;
}

}  // namespace slosh::bem
