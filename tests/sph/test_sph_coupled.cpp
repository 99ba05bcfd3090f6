// Smoke test of the SPH tank behind the tank-moment interface in a coupled
// run: the ship's integrator drives advance() and reads load().

#include "../ship/TestShips.hpp"
#include "SphTestSupport.hpp"
#include "solver/SphTank.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace slosh;

TEST_CASE("Coupled free roll of the barge with an SPH tank stays bounded and keeps the liquid", "[sph][sph-coupled]") {
  const Ship s = test::barge();
  const HydroCoefficients c{0.37, 0.0, 0.0, false};
  const RollEquation eq(s, c, RegularWave{1.0, 0.0, {}});
  // The case-1 tank of the reference barge (roll-model.md), coarse: 300 particles.
  sph::SphTank tank(sphtest::settings_from_yaml(
      "tank: {breadth: 0.1665, length: 1.0, height: 0.098, depth: 0.056,\n"
      "  sph: {particles: 300, kernel: cubic, walls: ghost, sound_speed: 10, alpha: 0.01, xsph: true,\n"
      "        tensile_correction: true, coupling_interval: 0.005}}\n",
      /*on_ship=*/true));
  const double mass0 = tank.liquid_mass(), phi0 = 3.0 * M_PI / 180.0;
  const RollRunResult r = test::simulate(eq, tank, 2.0, phi0, 1e-8, 0.01);
  const auto& phi = r.history.column("phi");
  double peak_late = 0;
  for (std::size_t k = phi.size() / 2; k < phi.size(); ++k) peak_late = std::max(peak_late, std::abs(phi[k]));
  INFO("largest roll in the second second " << peak_late * 180 / M_PI << " deg from " << phi0 * 180 / M_PI
                                             << " deg; " << r.coupling_steps << " coupling steps");
  CHECK(r.coupling_steps >= 400);
  CHECK(peak_late < 1.02 * phi0);  // the liquid never feeds the roll
  CHECK(peak_late > 0.2 * phi0);   // nor stops it
  CHECK(tank.liquid_mass() == mass0);
  const sph::SphSystem& sys = tank.system();
  for (std::size_t i = 0; i < sys.fluid().size(); ++i) REQUIRE(sys.geometry().inside(sys.fluid().y[i], sys.fluid().z[i]));
}
