// A particle exactly on both roof-corner planes at rest while the liquid
// leaves it (docs/sph.md "Status and known limitations": the roof-corner
// fixed point of case 2, a particle at rest there with a drained density).
// A block of liquid 5 cm x 5 cm under the roof in the top-left corner is
// given a downward speed of 1 m/s (the liquid receding from an impact), its
// corner particle put exactly on the corner point at rest. Measured over
// 0.3 s, while the block falls 0.2-0.25 m: with mDBC and dynamic walls the
// particle stays in the corner (it moves by under 0.2 mm), held by its own
// tension towards the wall particles (their density is never below rho0,
// so their pressure is not negative, but its own is), and its density falls
// by 4-5 % as its neighbours leave, then stays; ghost walls hold it too
// (2 mm) with a like density. No wall kind drains it out of the band in
// this scene, so the test checks no stop (out_of_band: abort) and a density
// within 7 % of rho0 with each kind (measured 949-956 kg/m^3); it fails if
// a change drains a corner particle further. It does not yet reproduce the
// -31 % of the case-2 run, which took many impacts.

#include "SphTestSupport.hpp"
#include "shipdynamics/Errors.hpp"
#include "solver/SphTank.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace slosh::sph;

namespace {

struct CornerRun {
  std::string failure;     // the out-of-band abort, if any
  double rho_min = 1e9;    // lowest density of the corner particle (kg/m^3)
  double drop = 0;         // how far it fell below the roof (m)
  double block_drop = 0;   // how far the block's centre fell (m)
};

CornerRun release_from_corner(const std::string& walls, double v0) {
  // Tank 0.4 m x 0.3 m; a block 5 cm x 5 cm under the roof at the left wall, dx = 1 cm.
  SphTank tank(sphtest::settings_from_yaml(
      "tank: {breadth: 0.4, length: 1.0, height: 0.3,\n"
      "  sph: {kernel: wendland, walls: " + walls + ", spacing: 0.01, integrator: symplectic, sound_speed: 15,\n"
      "        alpha: 0.05, density: delta, out_of_band: abort, initial_liquid: {box: [-0.2, -0.15, 0.25, 0.2999]}}}\n"));
  SphSystem& s = const_cast<SphSystem&>(tank.system());
  const TankGeometry g = s.geometry();
  ParticleArrays& f = s.fluid();
  // The particle nearest the top-left corner, put exactly on both planes, at rest.
  std::size_t c = 0;
  for (std::size_t k = 1; k < f.size(); ++k)
    if (f.z[k] - f.y[k] > f.z[c] - f.y[c]) c = k;
  f.y[c] = g.y_left;
  f.z[c] = g.z_roof;
  for (std::size_t k = 0; k < f.size(); ++k) f.vz[k] = -v0;  // the liquid leaves the roof
  f.vy[c] = f.vz[c] = 0.0;
  const double z0 = s.measure().centre_z;
  CornerRun r;
  try {
    for (int k = 0; k < 30; ++k) {
      slosh::RollMotion a, b;
      a.t = k * 0.01;
      b.t = a.t + 0.01;
      tank.advance(a, b);
      // The particle keeps its index until the first re-sort: follow it as the one nearest its last place.
      std::size_t near = 0;
      for (std::size_t j = 1; j < s.fluid().size(); ++j)
        if (std::hypot(s.fluid().y[j] - g.y_left, s.fluid().z[j] - (g.z_roof - r.drop)) <
            std::hypot(s.fluid().y[near] - g.y_left, s.fluid().z[near] - (g.z_roof - r.drop)))
          near = j;
      r.rho_min = std::min(r.rho_min, s.fluid().rho[near]);
      r.drop = g.z_roof - s.fluid().z[near];
    }
  } catch (const slosh::TankModelError& e) {
    r.failure = e.what();
  }
  r.block_drop = z0 - s.measure().centre_z;
  return r;
}

}  // namespace

TEST_CASE("SPH particle on both roof-corner planes keeps its density in band as the liquid leaves it", "[sph][corner]") {
  for (const std::string walls : {"mdbc", "adami", "dynamic", "ghost"}) {
    const CornerRun r = release_from_corner(walls, 1.0);
    INFO(walls << " walls: lowest density of the corner particle " << r.rho_min << " kg/m^3, it moved " << r.drop
               << " m from the roof, the block's centre fell " << r.block_drop << " m; " << r.failure);
    CHECK(r.failure.empty());  // out_of_band: abort, so a density beyond the band stops the run
    CHECK(r.rho_min > 0.93 * 1000.0);
    CHECK(r.block_drop > 0.15);  // the liquid did leave the corner (free fall alone: 0.044 m + 0.3 m)
  }
}
