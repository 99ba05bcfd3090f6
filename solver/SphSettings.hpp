#pragma once
// Parameters of one SPH tank, fixed at construction (read from the scene by
// SphScene.cpp; the keys and their meaning are in docs/sph.md "Scene keys").
// The tank, the liquid, the resolution and the run control are plain
// fields; each piece of the method is its registered variant's own
// parameter struct (VariantRegistry.hpp), which holds that variant's keys
// alone and builds it. A null piece means the family's default variant with
// default keys (settings built in code).

#include "solver/DensityTreatment.hpp"
#include "solver/Integrators.hpp"
#include "solver/OutOfBand.hpp"
#include "solver/ParticleShifting.hpp"
#include "solver/TensileCorrection.hpp"
#include "solver/Types.hpp"
#include "solver/Viscosity.hpp"
#include "solver/Walls.hpp"

#include <memory>
#include <string>

namespace slosh::sph {

/// XSPH velocity smoothing (docs/sph.md): u_a = v_a - eps sum_b m_b v_ab W_ab / rho_ab.
struct XsphParams {
  bool on = false;   ///< scene key `xsph`
  Real eps = 0.5;    ///< scene key `xsph_epsilon`
};

/// The region the liquid fills at the start (docs/sph.md "Initial liquid"):
/// y across the tank (tank frame, 0 on the centre line), z as height above
/// the bottom, m. Not given (y1 <= y0): the full-width layer of `depth`.
struct LiquidBox {
  Real y0 = 0, y1 = 0, z0 = 0, z1 = 0;
  bool given() const { return y1 > y0; }
};

/// The cell lines the pair loop cuts into bands for its threads (CellList.hpp,
/// ForceLoop.hpp; docs/sph.md "Performance and determinism"): `Auto` takes
/// columns where the liquid at the start is wider than deep, rows otherwise.
enum class BandLines { Auto, Rows, Columns };

struct SphSettings {
  // Tank and liquid
  Real breadth = 1.0;       ///< m, B
  Real height = 1.0;        ///< m, wall height (the roof closes the tank)
  Real depth = 0.5;         ///< m, still-water depth (with initial_liquid: its area / breadth, the layer it settles to)
  LiquidBox initial_liquid;  ///< the liquid's initial region; not given: 0 < z < depth across the breadth
  Real bottom_z = -0.25;    ///< m, height of the bottom's centre above the roll axis
  Real rho0 = 1000.0;       ///< kg/m^3
  Real g = 9.81;            ///< m/s^2

  // Resolution
  int particles = 0;        ///< fluid particles (used when spacing == 0)
  Real spacing = 0.0;       ///< m, dx (used when > 0)
  Real h_over_dx = 1.3;

  // Method: each piece chosen by name, with its own parameters.
  std::string kernel = "wendland";                       ///< a KernelTypes name (no keys of its own)
  std::shared_ptr<const ViscosityParams> viscosity;      ///< null: artificial, alpha 0.02
  std::shared_ptr<const WallParams> walls;               ///< null: ghost
  std::shared_ptr<const DensityParams> density;          ///< null: none
  std::shared_ptr<const IntegratorParams> integrator;    ///< null: predictor-corrector (its Courant number)
  std::shared_ptr<const ShiftingParams> shifting;        ///< null: none
  XsphParams xsph;
  TensileParams tensile;                                 ///< off unless tensile.on
  Real sound_speed = 0.0;                                ///< m/s; 0: 20 sqrt(g depth)

  // Run control
  int threads = 1;
  BandLines bands = BandLines::Auto;         ///< scene key `bands`: auto, rows, columns
  int resort_interval = 50;                  ///< steps between re-sorting the fluid arrays by cell
  Real neighbour_skin = 0.2;                 ///< dx, Verlet skin of the partner lists (0: searched at every move)
  Real density_band = 0.3;                   ///< allowed |rho/rho0 - 1| (the peer code drops particles outside 700-1300 kg/m^3)
  std::shared_ptr<const OutOfBandParams> out_of_band;  ///< what happens beyond the band; null: repair
  Real initial_wave = 0.0;                   ///< m, amplitude a of a free mode-1 standing wave, flat at t = 0

  /// Height of the liquid at the start (m): the depth, or the initial box's (its fastest flow scales with sqrt(g H)).
  Real liquid_height() const { return initial_liquid.given() ? initial_liquid.z1 - initial_liquid.z0 : depth; }
  /// Width of the liquid at the start (m): the breadth, or the initial box's.
  Real liquid_width() const { return initial_liquid.given() ? initial_liquid.y1 - initial_liquid.y0 : breadth; }
};

}  // namespace slosh::sph
