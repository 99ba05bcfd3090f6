// The Cummins form of the roll equation (docs/roll-model.md, "The Cummins
// form"): in a regular wave its steady state must be the frequency-domain
// response with the radiation coefficients of its own memory fit,
//   A(w) = A44_inf + Im K_fit(iw) / w,   B(w) = Re K_fit(iw),
// (the reference barge's table is not Kramers-Kronig consistent with its own
// tails, so the table's A44 cannot be reproduced by any causal kernel; the
// difference to the table's frozen response is printed, docs/roll-model.md).
#include <catch2/catch.hpp>

#include "TestShips.hpp"
#include "shipdynamics/CoupledRoll.hpp"
#include "shipdynamics/PeriodicOrbit.hpp"
#include "shipdynamics/RollEquation.hpp"
#include "shipdynamics/Scene.hpp"
#include "shipdynamics/TankRegistry.hpp"

#include <cmath>
#include <complex>
#include <cstdio>

using namespace slosh;
using cd = std::complex<double>;

namespace {

SolverSettings tight() {
  SolverSettings s;
  s.rtol = 1e-10;
  s.atol = 1e-12;
  return s;
}

}  // namespace

TEST_CASE("CumminsSteadyStateEqualsTheFrequencyResponseOfItsFitAtEveryTableFrequency", "[ship][cummins]") {
  const Ship s = test::linear_barge();  // linear GZ, Bq = 0: a linear equation
  const auto rad = ship_radiation(s);
  REQUIRE(rad->memory.order > 0);
  const double C = s.displacement_weight() * s.GM;
  double worst = 0.0, worst_table = 0.0;
  std::printf("Cummins regular-wave steady state against the frequency domain (reference barge, linear):\n");
  std::printf("  omega    phi_cummins    phi_fit_fd   error     phi_table_frozen  cummins/table-1\n");
  for (double w : s.hydro.omegas()) {
    const HydroCoefficients c = s.hydro.at(w);
    const RegularWave wave{w, 7.35e-3, {}};
    const double Ma = RegularWave::moment_amplitude(C, c.alpha0, wave.steepness);
    const RollEquation eq(s, rad, std::make_shared<const RegularWaveMoment>(Ma, wave), wave, c);
    NoTank none;
    const PeriodicOrbit o = find_periodic_orbit(eq, none, tight(), 0.0, 0.0);
    REQUIRE(o.converged);
    // The independent oracle: the linear response with the fit's own coefficients.
    const cd K = rad->memory.transfer(w);
    const double A = rad->A_inf + K.imag() / w, B = K.real();
    const double fd = Ma / std::abs(cd(C - (s.roll_inertia + A) * w * w, B * w));
    const double frozen = Ma / std::abs(cd(C - (s.roll_inertia + c.A44) * w * w, c.B44 * w));
    const double err = o.amplitude / fd - 1.0;
    worst = std::max(worst, std::abs(err));
    worst_table = std::max(worst_table, std::abs(o.amplitude / frozen - 1.0));
    std::printf("  %5.2f  %.6e  %.6e  %+.2e  %.6e      %+.4f\n", w, o.amplitude, fd, err, frozen,
                o.amplitude / frozen - 1.0);
    CHECK(std::abs(err) < 0.005);
  }
  std::printf("  largest error against the fit's frequency response %.3g; largest difference to the table's "
              "frozen response %.3g\n",
              worst, worst_table);
}

TEST_CASE("CumminsFormCarriesAnOdeTankInsideTheImplicitSystem", "[ship][cummins][coupling]") {
  // Roll with the memory states + one linear liquid mode: the steady roll is
  // the 2x2 frequency-domain system with the fit's A(w), B(w)
  //   [C - (J + A(w) + I_l) w^2 + i B(w) w , -c w^2          ] [phi]   [M_w]
  //   [-c w^2                             , k - m w^2 + i d w] [q] = [0  ]
  const Ship s = test::linear_barge();
  const auto rad = ship_radiation(s);
  const double C = s.displacement_weight() * s.GM;
  for (double w : {5.37, 6.14, 7.29}) {
    const HydroCoefficients c = s.hydro.at(w);
    const RegularWave wave{w, 7.35e-3, {}};
    const double Ma = RegularWave::moment_amplitude(C, c.alpha0, wave.steepness);
    const RollEquation eq(s, rad, std::make_shared<const RegularWaveMoment>(Ma, wave), wave, c);
    const double Il = 2.0 * eq.inertia(), cc = 0.4, m = 1.0, k = 11.0 * 11.0, d = 2 * 0.05 * std::sqrt(k * m);
    test::OneModeTank tank(Il, cc, m, k, d);
    const PeriodicOrbit o = find_periodic_orbit(eq, tank, tight(), 0.0, 0.0);
    REQUIRE(o.converged);
    REQUIRE(o.y0.size() == static_cast<std::size_t>(4 + rad->memory.order));
    const cd K = rad->memory.transfer(w);
    const double A = rad->A_inf + K.imag() / w, B = K.real();
    const cd a11(C - (s.roll_inertia + A + Il) * w * w, B * w), a12 = -cc * w * w, a22(k - m * w * w, d * w);
    const double phi = std::abs(Ma * a22 / (a11 * a22 - a12 * a12));
    CHECK(o.amplitude == Approx(phi).epsilon(0.005));
  }
}

TEST_CASE("CumminsFreeDecayLosesTheEnergyTheMemoryAbsorbs", "[ship][cummins]") {
  // Free decay from 2 deg in the linear Cummins form: the ship's energy
  // E = (J + A_inf) phi'^2 / 2 + C phi^2 / 2 falls by exactly the work of the
  // memory moment, int mu phi' dt (trapezoidal rule on the history at dt =
  // 2 ms), and it falls: the radiation memory only takes energy out.
  const Ship s = test::linear_barge();
  const auto rad = ship_radiation(s);
  const RollEquation eq(s, rad, nullptr);
  NoTank none;
  const RollRunResult r = test::simulate(eq, none, 10.0, 2.0 * M_PI / 180, 1e-11, 0.002);
  const History& h = r.history;
  const auto& phi = h.column("phi");
  const auto& v = h.column("phi_dot");
  const auto& mem = h.column("M_radiation_memory");
  const double C = s.displacement_weight() * s.GM, I = eq.inertia();
  auto energy = [&](std::size_t i) { return 0.5 * I * v[i] * v[i] + 0.5 * C * phi[i] * phi[i]; };
  double work = 0.0;
  for (std::size_t i = 1; i < phi.size(); ++i) work += 0.5 * 0.002 * (mem[i] * v[i] + mem[i - 1] * v[i - 1]);
  const double E0 = energy(0), E1 = energy(phi.size() - 1);
  CHECK(E1 < 0.5 * E0);
  CHECK(E1 - E0 == Approx(work).epsilon(1e-3));
}

TEST_CASE("HydroRadiationKeySelectsTheCumminsFormForEveryRun", "[ship][cummins][scene]") {
  TankRegistry none;
  none.emplace("none", no_tank_type());
  const std::string ship = test::data("ships/reference_barge.yaml");
  const RollScene frozen = load_scene_string("ship: " + ship + "\nwaves: {steepness: 7.35e-3}\n", "f.yaml", none);
  CHECK_FALSE(frozen.cummins);
  const RollScene c =
      load_scene_string("ship: " + ship + "\nwaves: {steepness: 7.35e-3}\nhydro: {radiation: cummins}\n", "c.yaml", none);
  REQUIRE(c.cummins);
  REQUIRE(c.radiation);
  const WaveRunResult r = run_wave(c, 6.14);
  CHECK(r.run.failure.empty());
  CHECK(r.steady_state.method == SteadyMethod::Shooting);
  CHECK_NOTHROW(r.run.history.column("M_radiation_memory"));
  // A wrong value is refused naming the key.
  CHECK_THROWS_WITH(
      load_scene_string("ship: " + ship + "\nhydro: {radiation: convolution}\n", "bad.yaml", none),
      Catch::Contains("bad.yaml") && Catch::Contains("radiation"));
}
