// Solid walls are impermeable: no particle is ever carried onto or past a
// wall, whatever the wall treatment.

#include "SphTestSupport.hpp"
#include "solver/SphSystem.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace slosh::sph;

namespace {

// 0.1 m x 0.05 m of water in a 0.1 m high tank, 20 x 10 particles, the case-1 barge settings.
SphSettings small_tank(const std::string& walls) {
  return sphtest::settings_from_yaml(
             "tank: {breadth: 0.1, length: 1.0, height: 0.1, depth: 0.05, bottom_z: 0.0,\n"
             "  sph: {kernel: cubic, walls: " + walls + ", particles: 200, integrator: predictor-corrector,\n"
             "        courant: 0.15, sound_speed: 10, alpha: 0.01, xsph: true}}\n")
      .sph;
}

// Index of the fluid particle nearest to (y, z).
std::size_t nearest(const ParticleArrays& f, double y, double z) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < f.size(); ++i)
    if (std::hypot(f.y[i] - y, f.z[i] - z) < std::hypot(f.y[best] - y, f.z[best] - z)) best = i;
  return best;
}

}  // namespace

// A state update (any integrator's) may carry a particle past a wall: the
// walls put it back inside, at its distance past the wall, with no velocity
// into the wall, and leave every other particle alone.
TEST_CASE("SPH walls of every kind send a particle carried past a wall back inside", "[sph][walls]") {
  for (const std::string walls : {"ghost", "dynamic", "repulsive", "mdbc", "adami"}) {
    SphSystem sys(small_tank(walls));
    const TankGeometry g = sys.geometry();
    ParticleArrays& f = sys.fluid();
    const ParticleArrays before = f;
    const double d = 1e-4;  // m past the wall
    struct Move {
      double y, z, vy, vz;
    };
    // Past the left wall, the bottom, the right wall, and the bottom-right corner.
    const Move moves[4] = {{g.y_left - d, 0.02, -0.2, 0.1},
                           {0.0, g.z_bottom - d, 0.1, -0.2},
                           {g.y_right - 0.0, 0.03, 0.3, 0.0},
                           {g.y_right + d, g.z_bottom - 2 * d, 0.2, -0.1}};
    const double targets[4][2] = {{g.y_left, 0.02}, {0.0, g.z_bottom}, {g.y_right, 0.03}, {g.y_right, g.z_bottom}};
    std::size_t idx[4];
    for (int k = 0; k < 4; ++k) {
      idx[k] = nearest(f, targets[k][0], targets[k][1]);
      f.y[idx[k]] = moves[k].y, f.z[idx[k]] = moves[k].z;
      f.vy[idx[k]] = moves[k].vy, f.vz[idx[k]] = moves[k].vz;
    }
    sys.constrain();
    INFO(walls << " walls");
    for (int k = 0; k < 4; ++k) {
      const std::size_t i = idx[k];
      INFO("moved particle " << k << " now at (" << f.y[i] << ", " << f.z[i] << ") m, v = (" << f.vy[i] << ", "
                             << f.vz[i] << ") m/s");
      CHECK(g.inside(f.y[i], f.z[i]));
    }
    CHECK(f.y[idx[0]] == Approx(g.y_left + d));
    CHECK(f.vy[idx[0]] == 0.0);
    CHECK(f.vz[idx[0]] == 0.1);  // the tangential velocity is kept
    CHECK(f.z[idx[1]] == Approx(g.z_bottom + d));
    CHECK(f.vz[idx[1]] == 0.0);
    CHECK(f.vy[idx[1]] == 0.1);
    CHECK(f.y[idx[2]] == g.y_right);  // on the wall: stays there, stops moving out
    CHECK(f.vy[idx[2]] == 0.0);
    CHECK(f.y[idx[3]] == Approx(g.y_right - d));
    CHECK(f.z[idx[3]] == Approx(g.z_bottom + 2 * d));
    CHECK(f.vy[idx[3]] == 0.0);
    CHECK(f.vz[idx[3]] == 0.0);
    int moved_others = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (i == idx[0] || i == idx[1] || i == idx[2] || i == idx[3]) continue;
      moved_others += f.y[i] != before.y[i] || f.z[i] != before.z[i];
    }
    CHECK(moved_others == 0);
  }
}
