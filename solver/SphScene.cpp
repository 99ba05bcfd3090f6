#include "solver/SphScene.hpp"

#include "shipdynamics/Sweep.hpp"
#include "solver/DensityTreatment.hpp"
#include "solver/Integrators.hpp"
#include "solver/KernelQueries.hpp"
#include "solver/OutOfBand.hpp"
#include "solver/ParticleShifting.hpp"
#include "solver/TensileCorrection.hpp"
#include "solver/Viscosity.hpp"
#include "solver/Walls.hpp"

#include <algorithm>
#include <cmath>

namespace slosh {

namespace {
constexpr int kMaxParticles = 2000000;  // fluid particles of one tank (about 1 GB of state and neighbour lists)

/// `initial_liquid: {box: [y0, y1, z0, z1]}`: y in the tank frame, z above
/// the bottom (as `depth` and the side sensors), inside the tank, non-empty.
sph::LiquidBox read_liquid_box(SceneSection& sph, double breadth, double height) {
  SceneSection il = sph.section("initial_liquid");
  const std::vector<double> v = il.numbers("box", Range::position(), "m");
  if (v.size() != 4) il.fail("box", "four numbers [y0, y1, z0, z1] (m), got " + std::to_string(v.size()));
  const sph::LiquidBox b{v[0], v[1], v[2], v[3]};
  if (!(b.y0 < b.y1) || !(b.z0 < b.z1)) il.fail("box", "a non-empty box, y0 < y1 and z0 < z1");
  if (b.y0 < -0.5 * breadth || b.y1 > 0.5 * breadth)
    il.fail("box", "y0, y1 inside the tank's breadth [" + std::to_string(-0.5 * breadth) + ", " +
                       std::to_string(0.5 * breadth) + "] m (tank frame, 0 on the centre line)");
  if (b.z0 < 0.0 || b.z1 >= height)
    il.fail("box", "z0 >= 0 and z1 below the roof, " + std::to_string(height) + " m above the bottom");
  il.finish();
  return b;
}

}  // namespace

sph::SphTankSettings read_sph_tank_settings(SceneSection& tank, const ShipSite& site) {
  sph::SphTankSettings out;
  sph::SphSettings& s = out.sph;
  s.g = site.g;
  s.breadth = tank.number("breadth", Range::length(), "m");
  out.length = tank.number("length", Range::length(), "m");
  s.height = tank.number("height", Range::length(), "m");
  SceneSection p = tank.optional_section("sph");
  if (p.has("initial_liquid")) {
    // A liquid region other than the full-width layer (docs/sph.md "Initial
    // liquid"); the depth is then that of the layer it would settle to.
    if (tank.has("depth")) tank.fail("depth", "no depth with sph.initial_liquid (the depth follows from its box: area / breadth)");
    s.initial_liquid = read_liquid_box(p, s.breadth, s.height);
    const sph::LiquidBox& b = s.initial_liquid;
    s.depth = (b.y1 - b.y0) * (b.z1 - b.z0) / s.breadth;
  } else {
    s.depth = tank.number("depth", Range::length(), "m");
    if (s.depth >= s.height) tank.fail("depth", "a liquid depth below the tank height " + std::to_string(s.height) + " m");
  }
  s.bottom_z = tank.number("bottom_z", site.on_ship ? -0.5 * s.depth : 0.0, Range::position(), "m");
  check_tank_in_hull(tank, site, s.bottom_z, s.height);
  s.rho0 = tank.number("liquid_density", site.rho, Range::liquid_density(), "kg/m^3");

  // Each piece of the method: its name, then that variant's own keys
  // (VariantRegistry.hpp); keys of other variants stay unread and finish()
  // reports them.
  s.kernel = p.choice("kernel", sph::kernel_names(), "wendland");
  s.viscosity = sph::viscosity_registry().read(p, "viscosity", sph::MonaghanViscosity::name);
  s.walls = sph::wall_registry().read(p, "walls", "ghost");
  s.density = sph::density_registry().read(p, "density", "none");
  s.integrator = sph::integrator_registry().read(p, "integrator", "predictor-corrector");  // with its `courant`
  s.shifting = sph::shifting_registry().read(p, "shifting", "none");
  s.xsph.on = p.flag("xsph", false);
  if (s.xsph.on) s.xsph.eps = p.number("xsph_epsilon", 0.5, Range::between(0.0, 1.0), "-");
  if (p.flag("tensile_correction", false)) s.tensile = *sph::tensile_form_registry().read(p, "tensile_form", "monaghan");
  s.sound_speed = p.number("sound_speed", 20.0 * std::sqrt(s.g * s.liquid_height()), Range::positive_up_to(1e4), "m/s");
  if (p.has("particles") && p.has("spacing"))
    p.fail("spacing", "either 'particles' or 'spacing', not both");
  if (p.has("spacing"))
    s.spacing = p.number("spacing", Range{0.0, 0.5 * std::min(s.liquid_height(), s.liquid_width()), true, false}, "m");
  else
    s.particles = p.integer("particles", 3000, Range::between(16, kMaxParticles));
  if (s.spacing > 0) {
    // The particle count a spacing implies, bounded like `particles` (memory).
    const double n = std::round(s.liquid_width() / s.spacing) * std::round(s.liquid_height() / s.spacing);
    if (n > kMaxParticles || n < 16)
      p.fail("spacing", "a spacing that gives 16 to " + std::to_string(kMaxParticles) + " fluid particles, got " +
                            std::to_string(n));
  }
  s.h_over_dx = p.number("h_over_dx", 1.3, Range::between(1.0, 2.0), "-");
  const double w1 = std::sqrt(s.g * (M_PI / s.breadth) * std::tanh(M_PI / s.breadth * s.depth));
  out.coupling_interval = p.number("coupling_interval", 2.0 * M_PI / w1 / 200.0, Range::positive(), "s");
  s.threads = p.integer("threads", 1, Range::between(1, 1024));
  const std::string bands = p.choice("bands", {"auto", "rows", "columns"}, "auto");
  s.bands = bands == "rows" ? sph::BandLines::Rows : bands == "columns" ? sph::BandLines::Columns : sph::BandLines::Auto;
  const std::string mm = p.choice("moment_method", {"kinematic", "force"}, "kinematic");
  out.moment_method = mm == "force" ? sph::MomentMethod::Force : sph::MomentMethod::Kinematic;
  s.resort_interval = p.integer("resort_interval", 50, Range::between(0, 1000000));
  s.neighbour_skin = p.number("neighbour_skin", 0.2, Range::between(0.0, 2.0), "dx");
  s.density_band = p.number("density_band", 0.3, Range{0.0, 1.0, true, false}, "-");
  s.out_of_band = sph::out_of_band_registry().read(p, "out_of_band", "repair");
  if (s.initial_liquid.given() && p.has("initial_wave"))
    p.fail("initial_wave", "a full-width layer for the standing wave (not with initial_liquid)");
  s.initial_wave = p.number("initial_wave", 0.0, Range::between(-0.5 * s.depth, 0.5 * s.depth), "m");
  // Wall pressure sensors (positions along the wall: height above the bottom
  // on the side walls, y on the bottom and roof) and free-surface probes.
  const double ds = p.number("sensor_length", 0.0, Range::non_negative(), "m");
  auto sensors = [&](const char* key, sph::PressureSensor::Wall w, double lo, double hi) {
    if (!p.has(key)) return;
    for (double at : p.numbers(key, Range::between(lo, hi), "m")) out.sensors.push_back({w, at, ds});
  };
  sensors("sensors_left", sph::PressureSensor::Wall::Left, 0.0, s.height);
  sensors("sensors_right", sph::PressureSensor::Wall::Right, 0.0, s.height);
  sensors("sensors_bottom", sph::PressureSensor::Wall::Bottom, -0.5 * s.breadth, 0.5 * s.breadth);
  sensors("sensors_roof", sph::PressureSensor::Wall::Roof, -0.5 * s.breadth, 0.5 * s.breadth);
  if (!out.sensors.empty()) {
    if (!(ds > 0)) p.fail("sensor_length", "a sensor length > 0 m when sensors are given");
    if (!s.walls->has_pair_particles())
      p.fail("walls", "walls of particles for pressure sensors (the wall-force method needs wall particles), not '" +
                          s.walls->name() + "'");
    // Wetted part of a sensor's signal: p above this fraction of P0 = rho g d
    // (docs/sph.md "Sensor peaks and impulses": about 2 %).
    out.sensor_wet_threshold = p.number("sensor_wet_threshold", 0.02, Range{0.0, 1.0, true, true}, "P0");
    // Transducer lag applied before the peaks and impulses (SensorFilter.hpp).
    out.sensor_time_constant = p.number("sensor_time_constant", 0.0, Range::non_negative(), "s");
  }
  if (p.has("snapshots")) {
    SceneSection snap = p.section("snapshots");
    out.snapshot_base = snap.text("file");
    if (out.snapshot_base.empty()) snap.fail("file", "a file name (without extension)");
    out.snapshot_interval = snap.number("interval", Range::positive(), "s");
    snap.finish();
  }
  if (p.has("settling")) {
    // The equilibrium start's damped settling phase (docs/sph.md "Equilibrium start").
    SceneSection st = p.section("settling");
    out.settling_duration = st.number("duration", Range::duration(), "s");
    out.settling_damping_time = st.number("damping_time", 0.1 * out.settling_duration, Range::positive_up_to(1e6), "s");
    st.finish();
  }
  if (p.has("probes")) out.probes_y = p.numbers("probes", Range::between(-0.5 * s.breadth, 0.5 * s.breadth), "m");
  p.finish();
  tank.finish();
  return out;
}

namespace {

/// The registry's parameters: the tank's settings, validated. Threaded: a
/// sweep may give each tank fewer threads than `sph.threads` so that
/// frequencies x threads fit the cores (Sweep.hpp choose_split); the results
/// do not depend on the thread count, bit for bit (docs/sph.md "Performance
/// and determinism").
struct SphParams final : TankParams, ThreadedTankParams {
  sph::SphTankSettings settings;
  /// Linear first sloshing frequency sqrt(g k1 tanh(k1 d)), k1 = pi/B.
  double natural_frequency() const override {
    const double k1 = M_PI / settings.sph.breadth;
    return std::sqrt(settings.sph.g * k1 * std::tanh(k1 * settings.sph.depth));
  }
  int threads() const override { return settings.sph.threads; }
  std::shared_ptr<const TankParams> with_threads(int n) const override {
    auto p = std::make_shared<SphParams>(*this);
    p->settings.sph.threads = std::max(1, n);
    return p;
  }
};

}  // namespace

TankModelType sph_tank_type() {
  return {[](SceneSection& tank, const ShipSite& site) -> std::shared_ptr<const TankParams> {
            auto p = std::make_shared<SphParams>();
            p->settings = read_sph_tank_settings(tank, site);
            return p;
          },
          [](const TankParams& p) -> std::unique_ptr<TankModel> {
            return std::make_unique<sph::SphTank>(params_as<SphParams>(p).settings);
          }};
}

std::unique_ptr<TankModel> make_sph_tank(SceneSection& tank, const ShipSite& site) {
  return std::make_unique<sph::SphTank>(read_sph_tank_settings(tank, site));
}

}  // namespace slosh
