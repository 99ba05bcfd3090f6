#pragma once
// The ship file's hydrodynamic coefficients from any supported file:
//
//   hydro_table: ../hydro/ellipsoid.1     # .csv, WAMIT .1/.3/.hst, Capytaine .nc, BEMIO .h5
//   hydro:                                # optional
//     format: wamit       # csv | wamit | capytaine | bemio (default: from the extension)
//     dof: 4              # the file's roll DOF (1-based; default 4, WAMIT/Capytaine order)
//     heading_deg: 90     # wave heading of the excitation (default 90: beam waves to +y)
//     ulen: 1             # m, WAMIT's ULEN (non-dimensional files only)
//
// A BEM file gives A44(w), B44(w) and the roll excitation X44(w); the frozen
// roll equation takes its wave moment as Delta GM alpha0 pi s_w sin(w t),
// with pi s_w = k a, so alpha0 = |X44| / (Delta GM k) with k the wave number
// of w at the file's water depth (docs/hydrodynamics.md).

#include "shipdynamics/HydroTable.hpp"
#include "shipdynamics/SceneSection.hpp"
#include "shipdynamics/bem/BemReader.hpp"

#include <complex>
#include <optional>
#include <vector>
#include <string>

namespace slosh::bem {

struct HydroSpec {
  std::string path;    ///< the file, resolved relative to the ship file
  std::string format;  ///< csv, wamit, capytaine, bemio
  int dof = 4;
  double heading_deg = 90.0;
  double ulen = 1.0;
};

/// Reads `hydro_table` and the optional `hydro` section of a ship mapping.
HydroSpec read_hydro_spec(SceneSection& ship);

/// The roll DOF of a BEM spec, dimensional with the ship's rho and g (WAMIT)
/// or checked against them (a dimensional file made with other values is an
/// error naming both).
DofCurve roll_curve(const HydroSpec& spec, double rho, double g);

/// The table the frozen roll equation uses: the CSV as it is, or A44, B44 and
/// alpha0 = |X44| / (delta_GM k) from a BEM file (delta_GM = rho g Vol GM, N m).
HydroTable hydro_table(const HydroSpec& spec, double rho, double g, double delta_GM);

/// What the Cummins form and irregular seas need beyond the table: A44_inf
/// (when the file has it) and the roll excitation X44(w) per unit wave
/// amplitude at the table's frequencies (e^{+i w t}); for a CSV table X44 is
/// the model's Delta GM alpha0 k e^{-i pi/2} with k = w^2 / g.
struct RollRadiationData {
  std::optional<double> A_inf;
  std::vector<std::complex<double>> X;
};
RollRadiationData roll_radiation_data(const HydroSpec& spec, const HydroTable& table, double rho, double g,
                                      double delta_GM);

}  // namespace slosh::bem
