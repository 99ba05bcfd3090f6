// Dam break at coarse resolution (validation/README.md "Dam break"): a column
// a = 1 m wide and 2 m high at the left end of a 4 m tank, released at t = 0,
// its surge front against the measurements of Koshizuka & Oka (1996)
// (validation/data/dambreak_front_koshizuka_oka_1996.csv) and below the
// Ritter shallow-water front a + 2 t sqrt(g H), the frictionless limit.

#include "SphTestSupport.hpp"
#include "solver/SphTank.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

using namespace slosh::sph;

namespace {

// The front, written out here: the largest distance from the left wall of a
// fluid particle within 2 dx of the bottom that has another fluid particle
// within 2 dx (no lone droplet).
double front_of(const SphSystem& s) {
  const ParticleArrays& f = s.fluid();
  const TankGeometry g = s.geometry();
  const double reach = 2.0 * s.dx();
  double best = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double x = f.y[i] - g.y_left;
    if (f.z[i] - g.z_bottom >= reach || x <= best) continue;
    for (std::size_t j = 0; j < f.size(); ++j)
      if (j != i && std::hypot(f.y[j] - f.y[i], f.z[j] - f.z[i]) < reach) {
        best = x;
        break;
      }
  }
  return best;
}

}  // namespace

TEST_CASE("SPH dam break surge front follows Koshizuka and Oka and stays behind the Ritter front", "[sph][dambreak]") {
  std::vector<double> te, xe;
  {
    std::ifstream in(std::string(SLOSH_SOURCE_DIR) + "/validation/data/dambreak_front_koshizuka_oka_1996.csv");
    REQUIRE(in);
    std::string line;
    bool header = false;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      if (!header) {
        header = true;
        continue;
      }
      te.push_back(std::stod(line.substr(0, line.find(','))));
      xe.push_back(std::stod(line.substr(line.find(',') + 1)));
    }
  }
  REQUIRE(te.size() == 15u);
  const double g = 9.81, a = 1.0, H = 2.0;
  for (const std::string walls : {"adami", "mdbc", "ghost"}) {
    // dx = 5 cm (20 x 40 particles); the validation scene's other settings.
    SphTank tank(sphtest::settings_from_yaml(
        "tank: {breadth: 4.0, length: 1.0, height: 3.0,\n"
        "  sph: {initial_liquid: {box: [-2.0, -1.0, 0.0, 2.0]}, spacing: 0.05, kernel: wendland, walls: " + walls +
        ",\n        density: delta, integrator: symplectic, sound_speed: 63, alpha: 0.02, coupling_interval: 0.005}}\n"));
    const SphSystem& s = tank.system();
    REQUIRE(front_of(s) == Approx(a - 0.5 * s.dx()));
    double t = 0, x_prev = front_of(s);
    for (std::size_t k = 0; k < te.size(); ++k) {
      if (xe[k] >= 4.0) continue;  // beyond the far wall (the last row)
      // Advance to the measured time in steps of at most 5 ms.
      while (t < te[k] - 1e-12) {
        slosh::RollMotion m0, m1;
        m0.t = t;
        m1.t = std::min(te[k], t + 0.005);
        tank.advance(m0, m1);
        t = m1.t;
      }
      const double x = front_of(s), ritter = a + 2.0 * t * std::sqrt(g * H);
      INFO(walls << " walls, t = " << t << " s: front " << x << " m, measured " << xe[k] << " m, Ritter " << ritter
                 << " m");
      CHECK(x < ritter);
      CHECK(std::abs(x / xe[k] - 1.0) < 0.2);  // measured at this resolution: within 12 % (adami), 13 % (mdbc), 17 % (ghost)
      CHECK(x >= x_prev - 2.0 * s.dx());        // the front advances
      x_prev = x;
    }
    CHECK(s.repairs() == 0);
  }
}
