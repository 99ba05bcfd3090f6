// The equilibrium start (docs/sph.md "Initial liquid" and "Equilibrium
// start"): the liquid seeded in a box of its own, hydrostatic from the box's
// top, wall particles hydrostatic beside and below it, the settling phase,
// and still water with every wall kind.

#include "SphTestSupport.hpp"
#include "shipdynamics/Errors.hpp"
#include "solver/SphTank.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace slosh::sph;

namespace {

constexpr double kRho0 = 1000.0, kG = 9.81;

// The Tait inverse written out here: rho = rho0 (1 + p / B)^(1/7), B = rho0 c^2 / 7.
double tait_density(double p, double c) { return kRho0 * std::pow(1.0 + p / (kRho0 * c * c / 7.0), 1.0 / 7.0); }

std::string box_tank(const std::string& walls, const std::string& box, const std::string& extra = "") {
  return "tank: {breadth: 0.4, length: 1.0, height: 0.3,\n"
         "  sph: {kernel: wendland, walls: " + walls + ", spacing: 0.01, integrator: symplectic, sound_speed: 15,\n"
         "        alpha: 0.05, density: delta, initial_liquid: {box: " + box + "}" + extra + "}}\n";
}

// The message of the scene error that reading `yaml` throws ("" if none).
std::string scene_error(const std::string& yaml) {
  try {
    sphtest::settings_from_yaml(yaml);
  } catch (const slosh::SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("SPH initial liquid box seeds its region only with the exact mass and hydrostatic density", "[sph][equilibrium]") {
  const SphTankSettings set = sphtest::settings_from_yaml(box_tank("dynamic", "[-0.2, -0.1, 0.0, 0.2]"));
  CHECK(set.sph.depth == Approx(0.1 * 0.2 / 0.4).epsilon(1e-14));  // the layer it settles to
  SphTank tank(set);
  const SphSystem& s = tank.system();
  const ParticleArrays& f = s.fluid();
  REQUIRE(f.size() == 10u * 20u);
  CHECK(tank.liquid_mass() == Approx(kRho0 * 0.1 * 0.2).epsilon(1e-13));
  const double zb = s.geometry().z_bottom;
  for (std::size_t i = 0; i < f.size(); ++i) {
    INFO("particle " << i << " at (" << f.y[i] << ", " << f.z[i] << ")");
    REQUIRE(f.y[i] > -0.2);
    REQUIRE(f.y[i] < -0.1);
    REQUIRE(f.z[i] - zb > 0.0);
    REQUIRE(f.z[i] - zb < 0.2);
    REQUIRE(f.rho[i] == Approx(tait_density(kRho0 * kG * (zb + 0.2 - f.z[i]), 15.0)).epsilon(1e-12));
  }
  // Natural frequency: that of the layer the column settles to.
  const double k1 = M_PI / 0.4;
  CHECK(tank.natural_frequency() == Approx(std::sqrt(kG * k1 * std::tanh(k1 * 0.05))).epsilon(1e-14));
  // Dynamic wall particles: hydrostatic below and beside the column, rho0 elsewhere.
  const ParticleArrays* b = s.boundary();
  REQUIRE(b);
  int below = 0, beside = 0, away = 0;
  for (std::size_t i = 0; i < b->size(); ++i) {
    const double y = b->y[i], z = b->z[i];
    if (y < -0.1 && z < zb + 0.2) {
      CHECK(b->rho[i] == Approx(tait_density(kRho0 * kG * (zb + 0.2 - z), 15.0)).epsilon(1e-12));
      (z < zb ? below : beside) += 1;
    } else if (y > -0.09) {
      CHECK(b->rho[i] == kRho0);
      ++away;
    }
  }
  CHECK(below > 0);
  CHECK(beside > 0);
  CHECK(away > 0);
}

TEST_CASE("SPH initial liquid box outside the tank or empty is refused naming file line and key", "[sph][equilibrium]") {
  const std::string key = "key 'tank.sph.initial_liquid.box'";
  for (const std::string box : {"[-0.2, 0.3, 0.0, 0.2]", "[-0.25, 0.1, 0.0, 0.2]", "[-0.1, -0.1, 0.0, 0.2]",
                                "[-0.2, 0.1, 0.1, 0.05]", "[-0.2, 0.1, 0.0, 0.3]", "[-0.2, 0.1, -0.01, 0.2]",
                                "[-0.2, 0.1, 0.2]"}) {
    const std::string msg = scene_error(box_tank("ghost", box));
    INFO(box << ": " << msg);
    CHECK(msg.find("test-scene:") == 0);
    CHECK(msg.find(key) != std::string::npos);
  }
  // A depth as well, a standing wave (it needs the full-width layer), a typo'd key.
  CHECK(scene_error("tank: {breadth: 0.4, length: 1, height: 0.3, depth: 0.1, sph: {initial_liquid: {box: [-0.2, 0, 0, 0.1]}}}")
            .find("key 'tank.depth'") != std::string::npos);
  CHECK(scene_error(box_tank("ghost", "[-0.2, 0.1, 0.0, 0.2]", ", initial_wave: 0.01")).find("key 'tank.sph.initial_wave'") !=
        std::string::npos);
  CHECK(scene_error("tank: {breadth: 0.4, length: 1, height: 0.3, sph: {initial_liquid: {box: [-0.2, 0, 0, 0.1], boxx: 1}}}")
            .find("tank.sph.initial_liquid.boxx") != std::string::npos);
}

namespace {

// 0.4 m x 0.1 m of water in a 0.3 m high tank, dx = 1 cm (40 x 10), settled for `settling` s.
std::string layer_tank(const std::string& walls, double settling) {
  std::string s = "tank: {breadth: 0.4, length: 1.0, height: 0.3, depth: 0.1,\n"
                  "  sph: {kernel: wendland, walls: " + walls + ", spacing: 0.01, integrator: symplectic,\n"
                  "        sound_speed: 15, alpha: 0.05, density: delta";
  if (settling > 0) s += ", settling: {duration: " + std::to_string(settling) + "}";
  return s + "}}\n";
}

struct StillWater {
  double p_mean = 0, p_worst = 0, max_speed = 0;
  long repairs = 0;
};

// Mean bottom pressure: the vertical force of the walls on the liquid (the
// sum of m f_z over the fluid: fluid-fluid pairs cancel) per unit breadth,
// over rho0 g d, after each 10 ms for 0.3 s; its mean and worst over the last 0.2 s.
StillWater still_water(const std::string& walls, double settling) {
  SphTank tank(sphtest::settings_from_yaml(layer_tank(walls, settling)));
  const SphSystem& s = tank.system();
  StillWater w;
  int n = 0;
  for (int k = 0; k < 30; ++k) {
    slosh::RollMotion a, b;
    a.t = k * 0.01;
    b.t = a.t + 0.01;
    tank.advance(a, b);
    if (k < 10) continue;
    double fz = 0;
    for (double v : s.rates().fz) fz += v;
    const double p = s.fluid().mass * fz / 0.4 / (kRho0 * kG * 0.1);
    w.p_mean += p;
    w.p_worst = std::max(w.p_worst, std::abs(p - 1.0));
    w.max_speed = std::max(w.max_speed, s.measure().max_speed);
    ++n;
  }
  w.p_mean /= n;
  w.repairs = s.repairs() + s.excluded();
  return w;
}

}  // namespace

TEST_CASE("SPH still water with every wall kind keeps the bottom pressure at rho g h after the equilibrium start", "[sph][equilibrium]") {
  for (const std::string walls : {"ghost", "dynamic", "mdbc", "adami", "repulsive"}) {
    const StillWater w = still_water(walls, 0.3);
    INFO(walls << " walls: mean bottom pressure / rho g d " << w.p_mean << ", worst sample " << w.p_worst
               << ", max speed " << w.max_speed << " m/s (sqrt(g d) = 0.99 m/s), repairs " << w.repairs);
    CHECK(std::abs(w.p_mean - 1.0) < 0.01);
    CHECK(w.p_worst < 0.03);
    // Spurious currents (measured over 0.3 s after settling: ghost 0.05 mm/s,
    // mdbc 5 mm/s, dynamic 2.7 cm/s, repulsive 10 cm/s, the ripple of its
    // wall force along the wall); a launched row moves at over 1 m/s.
    CHECK(w.max_speed < (walls == "repulsive" ? 0.15 : 0.04));
    CHECK(w.repairs == 0);
  }
}

TEST_CASE("SPH settling phase stops the launch of the first row by repulsive walls and keeps the clock", "[sph][equilibrium]") {
  // Without it the first fluid row, dx/2 from the wall rows, is thrown off
  // (docs/sph.md "Equilibrium start"; measured 1.7 m/s, bottom force off by 50 %).
  const StillWater launched = still_water("repulsive", 0.0);
  INFO("no settling: max speed " << launched.max_speed << " m/s, worst bottom pressure " << launched.p_worst);
  CHECK(launched.max_speed > 1.0);
  CHECK(launched.p_worst > 0.2);
  // The settling phase does not advance the run's time: the first interval
  // still ends at its own end, after the settling steps.
  SphTank tank(sphtest::settings_from_yaml(layer_tank("repulsive", 0.3)));
  slosh::RollMotion a, b;
  b.t = 0.01;
  tank.advance(a, b);
  CHECK(tank.system().time() == 0.01);
  CHECK(tank.system().steps() > 100);  // 0.3 s of settling at about 0.1 ms a step
  CHECK(tank.system().measure().max_speed < 0.1);
}
