// The generalized wall boundary of Adami, Hu & Adams (2012), `walls: adami`
// (docs/sph.md "Walls (option)"): a wall particle's pressure is the fluid's
// continued to it with the body force of the tank frame.

#include "SphTestSupport.hpp"
#include "solver/CellList.hpp"
#include "solver/KernelQueries.hpp"
#include "solver/SphTank.hpp"
#include "solver/TankFrame.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace slosh::sph;

TEST_CASE("SPH Adami wall pressure continues a linear fluid pressure exactly to a wall point", "[sph][adami]") {
  // A liquid of constant density rho0 whose pressure is linear,
  // p(r) = p0 + rho0 f . (r - r0), is the hydrostatic state of a constant
  // body force f; eq. 27 of the paper reproduces p at any point outside it,
  // whatever the kernel weights (sum W (p_f + rho0 f . (r_w - r_f)) / sum W = p(r_w)).
  const double rho0 = 1000.0, dx = 0.01, h = 1.3 * dx;
  ParticleArrays f;
  f.mass = rho0 * dx * dx;
  std::vector<Real> p;
  // A rolled, accelerating frame: gravity turned by 0.2 rad plus the
  // fictitious accelerations at an angular acceleration 3 rad/s^2 and rate 1.5 rad/s.
  FrameState frame;
  frame.phi = 0.2, frame.dphi = 1.5, frame.ddphi = 3.0;
  frame.g = {-9.81 * std::sin(0.2), -9.81 * std::cos(0.2)};
  const Vec2 force = frame.field({-0.15, -0.01});  // the field at a wall point below the bottom-left corner
  for (int i = 0; i < 30; ++i)
    for (int k = 0; k < 10; ++k) {
      const double y = -0.15 + (i + 0.5) * dx, z = (k + 0.5) * dx;
      f.y.push_back(y), f.z.push_back(z), f.vy.push_back(0), f.vz.push_back(0), f.rho.push_back(rho0);
      p.push_back(500.0 + rho0 * (force.y * (y + 0.15) + force.z * (z - 0.1)));
    }
  CellList cells;
  cells.configure(-0.2, 0.2, -0.05, 0.15, 2.0 * h);
  cells.build(f.y.data(), f.z.data(), f.size());
  const auto q = make_kernel_queries("wendland", h);
  for (const Vec2 w : {Vec2{-0.155, -0.005}, Vec2{-0.16, -0.01}, Vec2{0.0, -0.015}, Vec2{-0.16, 0.05}}) {
    Real pw = 0;
    REQUIRE(q->wall_pressure_at(f, p, cells, w, force, pw));
    const double exact = 500.0 + rho0 * (force.y * (w.y + 0.15) + force.z * (w.z - 0.1));
    INFO("wall point (" << w.y << ", " << w.z << "): " << pw << " Pa against " << exact);
    CHECK(std::abs(pw - exact) < 1e-9 * std::abs(exact));
  }
  // Far from every fluid particle: nothing is set.
  Real far = -1;
  CHECK_FALSE(q->wall_pressure_at(f, p, cells, {0.19, 0.14}, force, far));
  CHECK(far == -1);
}

TEST_CASE("SPH tank with Adami walls held at a steady heel keeps the heeled hydrostatic load", "[sph][adami]") {
  // Held at 10 deg (no roll rate, no acceleration), the liquid's weight in
  // tank axes is m g (-sin phi, -cos phi); at rest the walls carry it all, so
  // the sum of the wall forces on the liquid equals minus the weight in both
  // components once the free surface has turned level (sloshing decays).
  // The tank stays at rest (constant phi): the test rolls it with a ramp to
  // 10 deg over 0.5 s and holds it.
  SphTank tank(sphtest::settings_from_yaml(
      "tank: {breadth: 0.4, length: 1.0, height: 0.3, depth: 0.1,\n"
      "  sph: {kernel: wendland, walls: adami, particles: 400, integrator: symplectic, sound_speed: 15, "
      "alpha: 0.1, density: delta}}\n"));
  const double phi1 = 10.0 * M_PI / 180.0, T = 0.5;
  auto motion = [&](double t) {
    slosh::RollMotion m;
    m.t = t;
    if (t < T) {  // phi = phi1 (t/T - sin(2 pi t/T)/(2 pi)): rate and acceleration zero at both ends
      m.phi = phi1 * (t / T - std::sin(2 * M_PI * t / T) / (2 * M_PI));
      m.phi_dot = phi1 / T * (1 - std::cos(2 * M_PI * t / T));
      m.phi_ddot = phi1 / T * (2 * M_PI / T) * std::sin(2 * M_PI * t / T);
    } else {
      m.phi = phi1;
    }
    return m;
  };
  const double dt = 0.01;
  double fy = 0, fz = 0;
  int n = 0;
  for (int k = 0; k < 300; ++k) {  // 3 s: 0.5 s ramp, the rest held
    tank.advance(motion(k * dt), motion((k + 1) * dt));
    if (k >= 200) {  // mean over the last second
      // Fluid-fluid pair forces cancel in the sum: what is left is the walls'.
      const ParticleRates& r = tank.system().rates();
      for (std::size_t i = 0; i < r.fy.size(); ++i) fy += tank.system().fluid().mass * r.fy[i], fz += tank.system().fluid().mass * r.fz[i];
      ++n;
    }
  }
  const double weight = tank.system().liquid_mass() * 9.81;
  fy /= n * weight, fz /= n * weight;
  INFO("mean wall force on the liquid / weight: (" << fy << ", " << fz << "), heeled weight direction ("
                                                   << -std::sin(phi1) << ", " << -std::cos(phi1) << ")");
  CHECK(std::abs(fy - std::sin(phi1)) < 0.01);
  CHECK(std::abs(fz - std::cos(phi1)) < 0.01);
  CHECK(tank.system().repairs() == 0);
}
