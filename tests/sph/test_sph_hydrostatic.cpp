// A tank at rest stays at rest and hydrostatic; liquid mass is exact.

#include "SphTestSupport.hpp"
#include "solver/EquationOfState.hpp"
#include "solver/SphTank.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

using namespace slosh::sph;

namespace {

// 0.4 m x 0.2 m of water in a 0.4 m high tank, 40 x 20 particles, axis at the bottom's centre.
std::string resting_tank(const std::string& walls, const std::string& kernel = "wendland",
                         const std::string& integ = "symplectic", const std::string& density = "delta",
                         const std::string& sensors = "") {
  return "tank: {breadth: 0.4, length: 1.0, height: 0.4, depth: 0.2,\n"
         "  sph: {kernel: " + kernel + ", walls: " + walls + ", particles: 800, integrator: " + integ + ",\n"
         "        sound_speed: 15, alpha: 0.05, density: " + density + sensors + "}}\n";
}

void run_at_rest(SphTank& tank, double t_end) {
  const double dt = 0.01;
  slosh::RollMotion a;
  for (double t = 0; t < t_end - 1e-9; t += dt) {
    slosh::RollMotion b;
    b.t = t + dt;
    tank.advance(a, b);
    a = b;
  }
}

}  // namespace

TEST_CASE("SPH tank at rest stays at rest and the bottom pressure is rho g h with ghost walls", "[sph]") {
  SphTank tank(sphtest::settings_from_yaml(resting_tank(
      "ghost", "gaussian", "rk4", "mls", ", sensors_left: [0.05], sensors_roof: [0.0], sensor_length: 0.03, probes: [0.0, 0.15]")));
  const SphSystem& s = tank.system();
  // Bottom pressure by the wall-pressure method of the study (force of the
  // ghosts on the fluid strip over a sensor of 3 spacings, divided by its
  // length), near the centre and halfway to the walls, averaged over the
  // second half second.
  const double p_ref = 1000.0 * 9.81 * 0.2, ds = 3 * s.dx(), zb = s.geometry().z_bottom;
  const double ys[3] = {-0.105, 0.005, 0.105};  // sensor edges fall between particle columns
  double p_mean[3] = {0, 0, 0}, p_side = 0, p_side_shepard = 0, p_roof = 0, eta_max = 0;
  int samples = 0;
  const double dt = 0.01;
  slosh::RollMotion a;
  for (int k = 0; k < 100; ++k) {
    slosh::RollMotion b;
    b.t = a.t + dt;
    tank.advance(a, b);
    a = b;
    if (k < 50) continue;
    for (int j = 0; j < 3; ++j)
      p_mean[j] += s.wall_force(ys[j] - 0.5 * ds, ys[j] + 0.5 * ds, zb, zb + s.force_model().support()).z / ds;
    p_side += tank.sensor_pressure(0);
    p_side_shepard += tank.sensor_pressure_interpolated(0);
    p_roof += tank.sensor_pressure(1);
    for (std::size_t k = 0; k < 2; ++k) eta_max = std::max(eta_max, std::abs(tank.probe_elevation(k)));
    ++samples;
  }
  // Speeds: far below the gravity-wave speed sqrt(g d) = 1.4 m/s (the study's pressure settings:
  // Gaussian kernel, MLS re-initialisation every 20 steps, RK4).
  const LiquidMeasures m = s.measure();
  INFO("max speed after 1 s: " << m.max_speed << " m/s");
  CHECK(m.max_speed < 0.005);
  // The side-wall sensor 5 cm above the bottom (3 spacings long) reads rho g (d - 0.05), by
  // both of its methods; the dry roof reads nothing; the probes see the still surface.
  const double p_side_ref = 1000.0 * 9.81 * 0.15;
  INFO("side sensor " << p_side / samples << " Pa (wall force), " << p_side_shepard / samples
                      << " Pa (Shepard), rho g (d - z) = " << p_side_ref << " Pa; roof " << p_roof / samples
                      << " Pa; largest probe elevation " << eta_max << " m");
  CHECK(std::abs(p_side / samples / p_side_ref - 1.0) < 0.02);
  CHECK(std::abs(p_side_shepard / samples / p_side_ref - 1.0) < 0.02);
  CHECK(p_roof == 0.0);
  CHECK(eta_max < 0.25 * s.dx());
  for (int j = 0; j < 3; ++j) {
    const double p = p_mean[j] / samples;
    INFO("bottom pressure at y = " << ys[j] << ": " << p << " Pa, rho g d = " << p_ref << " Pa");
    CHECK(std::abs(p / p_ref - 1.0) < 0.02);
  }
}

TEST_CASE("SPH liquid mass is exactly the filled volume times the density and never changes", "[sph]") {
  SphTank tank(sphtest::settings_from_yaml(resting_tank("dynamic")));
  const double mass0 = tank.liquid_mass();
  CHECK(mass0 == Approx(1000.0 * 0.4 * 0.2 * 1.0).epsilon(1e-14));
  run_at_rest(tank, 0.1);
  // Particle count and masses are constant: the sum is the same number, bit for bit.
  CHECK(tank.liquid_mass() == mass0);
  CHECK(tank.system().fluid().size() == 800u);
}

// The Tait equation and its inverse: density(pressure(rho)) returns rho to
// rounding across the whole band a weakly compressible run allows and far
// beyond it (the inverse takes a Newton path near rest and std::pow further
// out; both must agree with the closed form rho0 (1 + P/B)^(1/7)).
TEST_CASE("SPH Tait equation of state and its inverse agree to rounding for densities from 0.7 to 1.3 rho0", "[sph]") {
  const TaitEquation eos(1000.0, 10.0);
  const double B = 1000.0 * 10.0 * 10.0 / 7.0;
  double worst_round_trip = 0, worst_closed_form = 0;
  int samples = 0;
  for (double rho = 700.0; rho <= 1300.0; rho += 0.0137, ++samples) {
    const double p = eos.pressure(rho);
    worst_round_trip = std::max(worst_round_trip, std::abs(eos.density(p) - rho) / rho);
    const double closed = 1000.0 * std::pow(1.0 + p / B, 1.0 / 7.0);
    worst_closed_form = std::max(worst_closed_form, std::abs(eos.density(p) - closed) / closed);
  }
  INFO(samples << " densities: round trip within " << worst_round_trip << ", closed form within "
               << worst_closed_form);
  CHECK(samples > 40000);
  CHECK(worst_round_trip < 8.0 * std::numeric_limits<double>::epsilon());
  CHECK(worst_closed_form < 4.0 * std::numeric_limits<double>::epsilon());
  CHECK(eos.density(0.0) == 1000.0);
}
