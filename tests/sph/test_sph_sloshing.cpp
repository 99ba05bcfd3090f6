// Linear sloshing: free oscillation at the first natural frequency; small
// forced roll against the linear modal oracle; the two moment routes agree.

#include "LinearModalOracle.hpp"
#include "SphTestSupport.hpp"
#include "solver/SphTank.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace slosh::sph;

namespace {

// 0.4 m x 0.2 m of water (h/B = 0.5) in a 0.4 m high tank; the study's pressure settings.
const char* kSloshTank =
    "tank: {breadth: 0.4, length: 1.0, height: 0.4, depth: 0.2, %s\n"
    "  sph: {kernel: gaussian, walls: ghost, particles: 800, integrator: rk4, courant: 1.0,\n"
    "        density: mls, sound_speed: 15, alpha: 0.02 %s}}\n";

std::string slosh_tank(const std::string& tank_extra, const std::string& sph_extra) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, kSloshTank, tank_extra.c_str(), sph_extra.c_str());
  return buf;
}

struct ForcedRun {
  double w = 0, theta_a = 0;
  std::vector<double> t, m_force, m_kin;
};

// Small forced roll about the bottom's centre at 0.8 sigma_1: sin^2 ramp over
// 2 periods, 6 periods in all; the samples of the last 4 periods are kept.
// The ramp leaves a weakly damped free oscillation at sigma_1 = 1.25 w: over
// 4 forcing periods it makes exactly 5 cycles, so it is orthogonal to the
// forced harmonic in the fit and drops out (a window of other length would
// see the beating).
const ForcedRun& forced_run() {
  static ForcedRun run = [] {
    ForcedRun r;
    SphTank tank(sphtest::settings_from_yaml(slosh_tank("bottom_z: 0.0,", "")));
    r.w = 0.8 * tank.natural_frequency();
    r.theta_a = 1.0 * std::acos(-1.0) / 180.0;
    const double T = 2 * std::acos(-1.0) / r.w;
    const sphtest::RampedSine motion{r.theta_a, r.w, 2 * T};
    const int per_period = 50;
    slosh::RollMotion a = motion.at(0.0);
    for (int k = 1; k <= 6 * per_period; ++k) {
      const slosh::RollMotion b = motion.at(k * T / per_period);
      tank.advance(a, b);
      a = b;
      if (k > 2 * per_period) {
        r.t.push_back(b.t);
        r.m_force.push_back(tank.moment_force());
        r.m_kin.push_back(tank.moment_kinematic());
      }
    }
    return r;
  }();
  return run;
}

}  // namespace

TEST_CASE("Linear modal oracle reproduces the reference numbers of docs/multimodal.md section 6", "[sph][oracle]") {
  const sphtest::LinearModalOracle o{1.0, 0.5};
  CHECK(o.sigma(1) == Approx(5.316553374).epsilon(1e-9));
  CHECK(o.J1_O() == Approx(54.74812369).epsilon(1e-8));
  double M_O, F_y;
  o.loads(0.01, 0.9 * o.sigma(1), 0.0, M_O, F_y);
  CHECK(M_O == Approx(0.34679350).epsilon(1e-5));
  CHECK(F_y == Approx(-23.1630909).epsilon(1e-6));
  CHECK(o.moment_about_axis(0.01, 0.9 * o.sigma(1), 0.5) == Approx(85.55634).epsilon(1e-5));
}

// The free wave is the linear mode-1 standing wave with elevation a sin(sigma1 t) cos(k1 (y + B/2)),
// a = 4 mm: started a quarter period before its cosine surface, when the surface is flat, the
// pressure hydrostatic and the velocity that of linear theory (SphSettings::initial_wave).
TEST_CASE("SPH free sloshing from a small cosine surface oscillates at the linear first natural frequency",
          "[sph]") {
  SphTank tank(sphtest::settings_from_yaml(slosh_tank("", ", initial_wave: 0.004, probes: [-0.19]")));
  const double w1 = tank.natural_frequency(), T1 = 2 * std::acos(-1.0) / w1;
  // The centre of mass moves across the tank with the odd modes; mode 1 only is excited.
  std::vector<double> t, y, eta;
  slosh::RollMotion a;
  const double dt = T1 / 50;
  for (int k = 1; k <= 150; ++k) {
    slosh::RollMotion b;
    b.t = k * dt;
    tank.advance(a, b);
    a = b;
    t.push_back(b.t);
    y.push_back(tank.system().measure().centre_y);
    eta.push_back(tank.probe_elevation(0));
  }
  // Period from the upward and downward zero crossings (linear interpolation).
  std::vector<double> crossings;
  for (std::size_t k = 1; k < y.size(); ++k)
    if ((y[k - 1] < 0) != (y[k] < 0)) crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * y[k - 1] / (y[k - 1] - y[k]));
  REQUIRE(crossings.size() >= 5);
  const double period = 2 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double w = 2 * std::acos(-1.0) / period;
  INFO("SPH " << w << " rad/s, linear theory " << w1 << " rad/s, " << crossings.size() << " crossings");
  CHECK(std::abs(w / w1 - 1.0) < 0.03);
  // The probe 1 cm from the left wall sees the wave, a sin(sigma_1 t) cos(k_1 0.01 m), a = 4 mm,
  // less what the weak damping takes over three periods.
  double ea, eb;
  sphtest::first_harmonic(t, eta, w, ea, eb);
  const double expected = 0.004 * std::cos(std::acos(-1.0) / 0.4 * 0.01);
  INFO("probe elevation amplitude " << std::hypot(ea, eb) << " m, linear theory " << expected << " m");
  CHECK(std::abs(std::hypot(ea, eb) / expected - 1.0) < 0.15);
}

TEST_CASE("SPH small forced roll moment matches the linear modal oracle in amplitude and phase", "[sph]") {
  const ForcedRun& r = forced_run();
  const sphtest::LinearModalOracle o{0.4, 0.2};
  const double M_ref = o.moment_about_axis(r.theta_a, r.w, 0.2);  // axis at the bottom: l = d
  double a, b;
  sphtest::first_harmonic(r.t, r.m_kin, r.w, a, b);
  // M = M_a sin(w t - eps): a = M_a cos(eps), b = -M_a sin(eps). The oracle is undamped: eps = 0 or 180 deg.
  const double amp = std::hypot(a, b), eps = std::atan2(-b, a);
  const double eps_ref = M_ref >= 0 ? 0.0 : std::acos(-1.0);
  INFO("SPH amplitude " << amp << " N m, phase lag " << eps * 180 / std::acos(-1.0) << " deg; oracle "
                        << std::abs(M_ref) << " N m, " << eps_ref * 180 / std::acos(-1.0) << " deg");
  CHECK(std::abs(amp / std::abs(M_ref) - 1.0) < 0.10);
  CHECK(std::abs(std::remainder(eps - eps_ref, 2 * std::acos(-1.0))) < 0.10 * std::acos(-1.0) / 2);
}

TEST_CASE("SPH moment by the particle-force route agrees with the kinematic route", "[sph]") {
  const ForcedRun& r = forced_run();
  double af, bf, ak, bk;
  sphtest::first_harmonic(r.t, r.m_force, r.w, af, bf);
  sphtest::first_harmonic(r.t, r.m_kin, r.w, ak, bk);
  const double amp = std::hypot(ak, bk);
  INFO("force route (" << af << ", " << bf << "), kinematic route (" << ak << ", " << bk << ") N m");
  CHECK(std::hypot(af - ak, bf - bk) < 0.02 * amp);
}

// The kinematic moment's fit samples H after every step by angular_momentum(),
// which sums only what H needs; it must be measure()'s value to the bit (the
// coupled runs' results depend on its rounding), in a rolling tank (phi' != 0).
TEST_CASE("SPH angular momentum sampled alone equals measure()'s to the bit in a rolling tank", "[sph]") {
  SphTank tank(sphtest::settings_from_yaml(slosh_tank("bottom_z: 0.0,", "")));
  const double w = 0.8 * tank.natural_frequency(), T = 2 * std::acos(-1.0) / w;
  const sphtest::RampedSine motion{2.0 * std::acos(-1.0) / 180.0, w, 0.5 * T};
  slosh::RollMotion a = motion.at(0.0);
  int equal = 0, samples = 0;
  double largest = 0;
  for (int k = 1; k <= 40; ++k) {
    const slosh::RollMotion b = motion.at(k * T / 40);
    tank.advance(a, b);
    a = b;
    const double alone = tank.system().angular_momentum(), all = tank.system().measure().angular_momentum;
    equal += alone == all;
    ++samples;
    largest = std::max(largest, std::abs(all));
  }
  INFO(equal << " of " << samples << " samples equal; largest |H| " << largest << " kg m^2/s/m");
  CHECK(equal == samples);
  CHECK(largest > 1e-3);  // the liquid moves: H is not a trivial zero
}
