// Walls of fixed particles with mDBC densities (English et al. 2021): the
// liquid at rest stays hydrostatic, and a particle put exactly in a roof
// corner (on both wall planes) keeps its density.
// Not yet shown here: the dynamic fixed point of the ghost walls in case 2
// (docs/sph.md "Status and known limitations"), where receding liquid leaves
// a corner particle at rest in tension; under gravity alone the ghost walls
// do not drain such a particle either (992 kg/m^3 measured), so this test
// cannot tell the two wall kinds apart.

#include "SphTestSupport.hpp"
#include "solver/SphTank.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using namespace slosh::sph;

namespace {

std::string tank_with(const std::string& walls, int particles, const std::string& extra = "") {
  return "tank: {breadth: 0.4, length: 1.0, height: 0.3, depth: 0.2,\n"
         "  sph: {kernel: wendland, walls: " + walls + ", particles: " + std::to_string(particles) +
         ", integrator: symplectic, sound_speed: 15, alpha: 0.05, density: delta" + extra + "}}\n";
}

void rest(SphTank& tank, int intervals, double dt) {
  for (int k = 0; k < intervals; ++k) {
    slosh::RollMotion a, b;
    a.t = k * dt;
    b.t = (k + 1) * dt;
    tank.advance(a, b);
  }
}

}  // namespace

TEST_CASE("SPH tank at rest with mDBC walls stays at rest and the bottom pressure is rho g h", "[sph][mdbc]") {
  SphTank tank(sphtest::settings_from_yaml(tank_with("mdbc", 800, ", sensors_left: [0.055], sensor_length: 0.03")));
  const SphSystem& s = tank.system();
  const TankGeometry g = s.geometry();
  rest(tank, 50, 0.01);
  // Mean bottom pressure: the vertical force of the wall particles on the
  // fluid strip along the whole bottom, per unit breadth (the liquid's weight
  // rests on it); side pressure by the wall-force sensor 5.5 cm above the
  // bottom (edges between particle rows, dx = 1 cm). Averaged over 0.5-1 s.
  double p_bottom = 0, p_side = 0;
  int samples = 0;
  for (int k = 50; k < 100; ++k) {
    slosh::RollMotion a, b;
    a.t = k * 0.01;
    b.t = a.t + 0.01;
    tank.advance(a, b);
    p_bottom += s.wall_force(g.y_left, g.y_right, g.z_bottom, g.z_bottom + s.force_model().support()).z / 0.4;
    p_side += tank.sensor_pressure(0);
    ++samples;
  }
  p_bottom /= samples;
  p_side /= samples;
  const double p_ref = 1000.0 * 9.81 * 0.2, p_side_ref = 1000.0 * 9.81 * 0.145;
  const LiquidMeasures m = s.measure();
  INFO("max speed " << m.max_speed << " m/s; mean bottom pressure " << p_bottom << " Pa (rho g d = " << p_ref
                    << "); side " << p_side << " Pa (rho g (d - 0.055) = " << p_side_ref << ")");
  CHECK(m.max_speed < 0.04);  // sqrt(g d) = 1.4 m/s; no settling phase yet (issue 16 item 4)
  CHECK(std::abs(p_bottom / p_ref - 1.0) < 0.02);
  CHECK(std::abs(p_side / p_side_ref - 1.0) < 0.03);
  CHECK(s.repairs() == 0);
}

TEST_CASE("SPH particle put exactly in a roof corner between mDBC walls keeps its density", "[sph][mdbc]") {
  for (const std::string walls : {"mdbc"}) {
    SphTank tank(sphtest::settings_from_yaml(tank_with(walls, 400, ", out_of_band: abort")));
    SphSystem& s = const_cast<SphSystem&>(tank.system());
    const TankGeometry g = s.geometry();
    // The surface particle nearest the left wall, put on both roof-corner planes at rest.
    std::size_t i = 0;
    for (std::size_t k = 1; k < s.fluid().size(); ++k)
      if (s.fluid().z[k] > s.fluid().z[i] + 1e-12 ||
          (std::abs(s.fluid().z[k] - s.fluid().z[i]) < 1e-12 && s.fluid().y[k] < s.fluid().y[i]))
        i = k;
    s.fluid().y[i] = g.y_left;
    s.fluid().z[i] = g.z_roof;
    s.fluid().vy[i] = s.fluid().vz[i] = 0.0;
    const double rho_start = s.fluid().rho[i];
    double rho_min = rho_start, z_min = g.z_roof;
    std::string failure;
    try {
      for (int k = 0; k < 20; ++k) {
        slosh::RollMotion a, b;
        a.t = k * 0.005;
        b.t = a.t + 0.005;
        tank.advance(a, b);
        // The particle keeps its index until the first re-sort (50 steps): follow it by its path instead.
        std::size_t near = 0;
        for (std::size_t k2 = 1; k2 < s.fluid().size(); ++k2)
          if (s.fluid().z[k2] > s.fluid().z[near]) near = k2;
        rho_min = std::min(rho_min, s.fluid().rho[near]);
        z_min = std::min(z_min, s.fluid().z[near]);
      }
    } catch (const slosh::TankModelError& e) {
      failure = e.what();
    }
    INFO(walls << " walls: start rho " << rho_start << ", lowest density of the highest particle " << rho_min
               << ", it fell to z = " << z_min << " (roof " << g.z_roof << "); " << failure);
    if (walls == "mdbc") {
      CHECK(failure.empty());
      CHECK(rho_min > 0.99 * 1000.0);
      // It does not fall out, though: its density falls a little below rho0
      // as it leaves the wall particles (continuity), and its own tension then
      // holds it to them (measured: 0.26 mm below the roof after 0.1 s).
    }
  }
}

// The cause of mDBC's ringing in still water (docs/sph.md "Walls (option)"):
// the fitted density gradient at the ghost nodes, carried 2 d beyond them to
// the wall particles, feeds the liquid's short-wave noise back into it. The
// case-2 tank (400 particles, Wendland, delta-SPH, c_s = 10 m/s) held still
// for 10 s: with the fitted gradient the bottom force drifts from the weight
// (measured 0.8 % by 10 s, 10 % by 33 s, 54 % by 47 s), with the hydrostatic
// gradient of `mdbc_gradient: hydrostatic` it stays within 0.1 % (50 s measured).
TEST_CASE("SPH still water with mDBC walls rings with the fitted gradient and not with the hydrostatic one",
          "[sph][mdbc]") {
  auto worst_drift = [](const std::string& gradient) {
    SphTank tank(sphtest::settings_from_yaml(
        "tank: {breadth: 0.333, length: 0.05, depth: 0.056, height: 0.098, bottom_z: 0.0,\n"
        "  sph: {particles: 400, h_over_dx: 1.28, sound_speed: 10, alpha: 0.01, kernel: wendland, walls: mdbc,\n"
        "        mdbc_gradient: " + gradient + ", density: delta, delta: 0.1, integrator: symplectic, courant: 0.2,\n"
        "        settling: {duration: 0.5, damping_time: 0.05}}}\n"));
    const SphSystem& s = tank.system();
    const double weight = s.liquid_mass() * 9.81;
    double worst = 0;
    for (int k = 0; k < 100; ++k) {  // 10 s in samples of 0.1 s
      slosh::RollMotion a, b;
      a.t = 0.1 * k;
      b.t = 0.1 * (k + 1);
      tank.advance(a, b);
      double fz = 0;
      for (std::size_t i = 0; i < s.fluid().size(); ++i) fz += s.rates().fz[i];
      worst = std::max(worst, std::abs(s.fluid().mass * fz / weight - 1.0));
    }
    return worst;
  };
  const double fitted = worst_drift("fitted"), hydrostatic = worst_drift("hydrostatic");
  INFO("worst bottom-force drift over 10 s: fitted gradient " << 100 * fitted << " %, hydrostatic "
                                                             << 100 * hydrostatic << " %");
  CHECK(hydrostatic < 0.003);
  CHECK(fitted > 2.0 * hydrostatic);
}
