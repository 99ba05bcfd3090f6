// Particle shifting (sph.shifting: lind, docs/sph.md "Particle shifting"):
// a disordered lattice relaxes towards a uniform one, a free surface is not
// moved along its normal, the particle count and the wall particles are
// untouched, and a clumped layer in the case-2 tank is spread out again.

#include "SphTestSupport.hpp"
#include "solver/SphSystem.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

using namespace slosh::sph;

namespace {

// A deterministic uniform number in [-1, 1) (a 64-bit LCG: the same on every platform).
struct Lcg {
  std::uint64_t s;
  double next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) * (2.0 / 9007199254740992.0) - 1.0;
  }
};

SphSettings settings(const std::string& sph_keys, double g = 9.81) {
  SphSettings s = sphtest::settings_from_yaml("tank: {breadth: 0.2, length: 1.0, height: 0.2, depth: 0.1, bottom_z: 0.0,\n"
                                             "  sph: {" + sph_keys + "}}\n")
                      .sph;
  s.g = g;
  return s;
}

// Kernel sum of the fluid volume (the concentration C) at each of the particles `which`.
std::vector<double> concentration(const SphSystem& sys, const std::vector<std::size_t>& which) {
  std::vector<double> c;
  for (std::size_t i : which)
    c.push_back(sys.kernel_queries().fluid_fraction_at(sys.state().last.sorted, sys.state().last.cells,
                                                       sys.fluid().position(i)));
  return c;
}

double variance(const std::vector<double>& v) {
  double m = 0, q = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) q += (x - m) * (x - m);
  return q / static_cast<double>(v.size());
}

// One shift of the system's fluid with the sources of a fresh evaluation (positions not advected).
ShiftCounts shift_once(SphSystem& sys, double dt) {
  sys.evaluate(sys.time());
  ShiftingScratch w;
  ShiftCounts counts;
  const SphEvaluation& ev = sys.state().last;
  sys.shifting().shift(ev.sorted, ev.cells, dt, 1, sys.fluid(), w, &counts);
  return counts;
}

}  // namespace

TEST_CASE("Particle shifting relaxes a disordered lattice at rest without gravity towards a uniform one",
          "[sph][shifting]") {
  // No gravity, ghost walls (the lattice continues in the mirrors), every
  // particle displaced by up to 0.2 dx. The shift's coefficient
  // D = A h |v| dt needs a speed: every particle gets (0.1, 0) m/s, uniform,
  // so the Taylor update leaves the velocities alone and only the shift acts
  // (the positions are not advected). C is measured on the particles at least
  // one kernel support from the walls and the surface.
  for (const std::string shifting : {"lind", "none"}) {
    SphSystem sys(settings("particles: 800, kernel: wendland, walls: ghost, sound_speed: 10, shifting: " + shifting, 0.0));
    const double dx = sys.dx(), reach = sys.force_model().support();
    Lcg rng{12345};
    std::vector<std::size_t> inner;
    for (std::size_t i = 0; i < sys.fluid().size(); ++i) {
      const double y = sys.fluid().y[i], z = sys.fluid().z[i];
      if (std::abs(y) < 0.1 - reach - dx && z > reach + dx && z < 0.1 - reach - dx) inner.push_back(i);
      sys.fluid().y[i] += 0.2 * dx * rng.next();
      sys.fluid().z[i] += 0.2 * dx * rng.next();
      sys.fluid().vy[i] = 0.1;
      sys.fluid().vz[i] = 0.0;
    }
    REQUIRE(inner.size() > 100);
    sys.evaluate(0.0);
    const double v0 = variance(concentration(sys, inner));
    // U dt = 0.05 h: D = 0.1 h^2 per shift, 40 shifts.
    const double dt = 0.05 * sys.h() / 0.1;
    for (int k = 0; k < 40; ++k) shift_once(sys, dt);
    sys.evaluate(0.0);
    const double v1 = variance(concentration(sys, inner));
    INFO("shifting " << shifting << ": variance of C " << v0 << " -> " << v1);
    if (shifting == "lind")
      CHECK(v1 < 0.1 * v0);
    else
      CHECK(v1 == v0);
    for (std::size_t i = 0; i < sys.fluid().size(); ++i) REQUIRE(sys.fluid().vy[i] == Approx(0.1).epsilon(1e-12));
  }
}

TEST_CASE("Particle shifting does not move a flat free surface and shifts next to it only along it",
          "[sph][shifting]") {
  // Hydrostatic lattice under gravity, ghost walls; the rows below the top
  // four disordered, the second row from the top displaced along y by
  // +-0.15 dx. Every particle moves at (0.1, 0) m/s (the shift's speed, as above).
  SphSystem sys(settings("particles: 800, kernel: wendland, walls: ghost, sound_speed: 10, shifting: lind"));
  const double dx = sys.dx();
  ParticleArrays& f = sys.fluid();
  double z_top = 0;
  for (std::size_t i = 0; i < f.size(); ++i) z_top = std::max(z_top, f.z[i]);
  Lcg rng{777};
  std::vector<std::size_t> top, second;
  int sign = 1;
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.vy[i] = 0.1;
    f.vz[i] = 0.0;
    if (f.z[i] > z_top - 0.5 * dx) {
      top.push_back(i);
    } else if (f.z[i] > z_top - 1.5 * dx) {
      second.push_back(i);
      f.y[i] += 0.15 * dx * (sign = -sign);
    } else if (f.z[i] < z_top - 3.5 * dx) {
      f.y[i] += 0.2 * dx * rng.next();
      f.z[i] += 0.2 * dx * rng.next();
    }
  }
  const ParticleArrays before = sys.fluid();
  const ShiftCounts counts = shift_once(sys, 0.5 * sys.h() / 0.1);
  INFO("shifted in the bulk " << counts.bulk << ", next to the surface " << counts.near_surface << ", surface "
                               << counts.surface);
  CHECK(counts.surface == static_cast<long>(top.size()));
  CHECK(counts.near_surface >= static_cast<long>(2 * second.size()));
  // The surface particles keep their positions exactly.
  double top_move = 0;
  for (std::size_t i : top) top_move = std::max(top_move, std::abs(f.z[i] - before.z[i]) + std::abs(f.y[i] - before.y[i]));
  CHECK(top_move <= 1e-12);
  // The second row moves along the surface (back towards its lattice sites), hardly across it.
  double dy = 0, dz = 0, disorder_before = 0, disorder_after = 0;
  for (std::size_t k = 0; k < second.size(); ++k) {
    const std::size_t i = second[k];
    dy = std::max(dy, std::abs(f.y[i] - before.y[i]));
    dz = std::max(dz, std::abs(f.z[i] - before.z[i]));
  }
  // Disorder of the second row: spread of its neighbour gaps along y.
  auto gap_spread = [&](const ParticleArrays& p) {
    std::vector<double> y;
    for (std::size_t i : second) y.push_back(p.y[i]);
    std::sort(y.begin(), y.end());
    std::vector<double> gaps;
    for (std::size_t k = 1; k < y.size(); ++k) gaps.push_back(y[k] - y[k - 1]);
    return std::sqrt(variance(gaps));
  };
  disorder_before = gap_spread(before);
  disorder_after = gap_spread(f);
  INFO("second row: max |dy| " << dy << " m, max |dz| " << dz << " m; gap spread " << disorder_before << " -> "
                               << disorder_after << " m (dx " << dx << ")");
  CHECK(dy > 1e-3 * dx);
  CHECK(dz < 0.1 * dy);
  CHECK(disorder_after < disorder_before);
}

TEST_CASE("Particle shifting keeps the particle count and leaves the wall particles in place",
          "[sph][shifting]") {
  // A mode-1 standing wave (5 mm) in the tank at rest, dynamic wall
  // particles, 0.3 s: shifting moves the fluid (the run differs from one
  // without it; no re-sorting, so that the indices compare) but not the
  // walls, and no particle is lost.
  auto run = [](const std::string& shifting) {
    SphSystem sys(settings("particles: 400, kernel: wendland, walls: dynamic, boundary_layers: 3, density: delta, "
                           "integrator: symplectic, sound_speed: 10, initial_wave: 0.005, resort_interval: 0, "
                           "shifting: " + shifting));
    const ParticleArrays walls0 = *sys.boundary();
    const std::size_t n0 = sys.fluid().size();
    sys.set_motion({0, 0, 0, 0}, {0.3, 0, 0, 0});
    sys.advance_to(0.3, [](const SphSystem&) {});
    CHECK(sys.fluid().size() == n0);
    CHECK(sys.boundary()->y == walls0.y);
    CHECK(sys.boundary()->z == walls0.z);
    return sys.fluid();
  };
  const ParticleArrays with = run("lind"), without = run("none");
  double diff = 0;
  for (std::size_t i = 0; i < with.size(); ++i)
    diff = std::max(diff, std::hypot(with.y[i] - without.y[i], with.z[i] - without.z[i]));
  INFO("largest position difference with and without shifting: " << diff << " m");
  CHECK(diff > 1e-6);
}

TEST_CASE("Particle shifting spreads out a clumped layer in the case-2 tank", "[sph][shifting]") {
  // The case-2 anti-roll tank (0.333 m x 0.056 m, roof at 0.098 m), 800
  // particles, the robust settings. The row nearest below mid-depth is moved
  // up by 0.4 dx onto the row above: about 70 pairs 0.6 dx apart. Without
  // gravity, so that no pressure pushes the clump apart (under a positive
  // pressure the pair force repels by itself; clumps form where the pressure
  // is about zero or negative), and with the divergence-free velocity of a
  // mode-1 standing wave of 3 mm (taken from the same tank under gravity):
  // shifting spreads the clump out within 0.5 s, the flow alone does not.
  const std::string tank = "tank: {breadth: 0.333, length: 0.05, height: 0.098, depth: 0.056, bottom_z: 0.0,\n"
                           "  sph: {particles: 800, kernel: wendland, walls: mdbc, density: delta, integrator: symplectic,"
                           " sound_speed: 10, initial_wave: 0.003, shifting: ";
  auto clumped_pairs_after = [&](const std::string& shifting, int& before) {
    const SphSystem wave(sphtest::settings_from_yaml(tank + shifting + "}}\n").sph);
    SphSettings s = sphtest::settings_from_yaml(tank + shifting + "}}\n").sph;
    s.g = 0.0;
    SphSystem sys(s);
    const double dx = sys.dx();
    ParticleArrays& f = sys.fluid();
    f.vy = wave.fluid().vy;
    f.vz = wave.fluid().vz;
    double row = 0;  // the row nearest below mid-depth
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.z[i] <= 0.028 && f.z[i] > row) row = f.z[i];
    for (std::size_t i = 0; i < f.size(); ++i)
      if (std::abs(f.z[i] - row) < 0.1 * dx) f.z[i] += 0.4 * dx;
    sys.start_at({0, 0, 0, 0});
    auto close_pairs = [&]() {
      int c = 0;
      const ParticleArrays& p = sys.fluid();
      for (std::size_t a = 0; a < p.size(); ++a)
        for (std::size_t b = a + 1; b < p.size(); ++b)
          c += std::hypot(p.y[a] - p.y[b], p.z[a] - p.z[b]) < 0.75 * dx;
      return c;
    };
    before = close_pairs();
    sys.set_motion({0, 0, 0, 0}, {0.5, 0, 0, 0});
    sys.advance_to(0.5, [](const SphSystem&) {});
    return close_pairs();
  };
  int before_on = 0, before_off = 0;
  const int on = clumped_pairs_after("lind", before_on), off = clumped_pairs_after("none", before_off);
  INFO("pairs closer than 0.75 dx: " << before_on << " -> " << on << " with shifting, " << before_off << " -> " << off
                                     << " without");
  CHECK(before_on > 50);
  CHECK(on < before_on / 10);
  CHECK(off > before_off / 2);
}

TEST_CASE("Particle shifting gives the same motion bit for bit on 1 and 2 threads", "[sph][shifting]") {
  // Each particle's shift is summed over its own stencil in cell order, whatever the thread count.
  auto run = [](int threads) {
    SphSystem sys(settings("particles: 400, kernel: wendland, walls: mdbc, density: delta, integrator: symplectic, "
                           "sound_speed: 10, initial_wave: 0.005, shifting: lind, threads: " + std::to_string(threads)));
    sys.set_motion({0, 0, 0, 0}, {0.1, 0, 0, 0});
    sys.advance_to(0.1, [](const SphSystem&) {});
    return sys.fluid();
  };
  const ParticleArrays one = run(1), two = run(2);
  CHECK(one.y == two.y);
  CHECK(one.z == two.z);
  CHECK(one.vy == two.vy);
  CHECK(one.rho == two.rho);
}
