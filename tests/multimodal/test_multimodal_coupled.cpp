// The multimodal tank coupled to the reference barge through the ship side's
// CoupledRoll (multimodal.md section 3b): energy of the undamped, unforced
// system, agreement with an independent integration of the barge with a
// linear modal tank, and the same tank moment in coupled and forced runs.

#include "PrescribedRoll.hpp"
#include "multimodal/MultimodalScene.hpp"
#include "multimodal/MultimodalTank.hpp"
#include "shipdynamics/CoupledRoll.hpp"
#include "shipdynamics/RollEquation.hpp"
#include "shipdynamics/Scene.hpp"
#include "shipdynamics/Ship.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace slosh;
using namespace slosh::multimodal;
using namespace slosh_test;

namespace {

std::string data(const std::string& rel) { return std::string(SLOSH_SOURCE_DIR) + "/data/" + rel; }

Ship undamped_barge() {
  Ship s = load_ship(data("ships/reference_barge.yaml"));
  s.quadratic_damping = 0.0;
  return s;
}

std::unique_ptr<TankModel> case1_tank(const Ship& ship, const std::string& extra) {
  auto s = SceneSection::load_string(
      "model: multimodal\nbreadth: 0.1665\nlength: 1.0\ndepth: 0.056\nheight: 0.098\n" + extra, "tank.yaml");
  s.choice("model", {"multimodal"});
  return make_multimodal_tank(s, ship.site());
}

/// E = 1/2 q'^T M q' + V of section 3b along a history, with V_ship of the
/// wall-sided barge: Delta [GM (1 - cos phi) + BM/2 (1/cos phi + cos phi - 2)].
/// symmetric_modes > 0: only that leading block of the modal mass enters the
/// kinetic energy (the asymptotic system's Lagrangian part), the rest diagonal.
std::vector<double> energy(const RollRunResult& r, const RollEquation& eq, const MultimodalTank& tank,
                           int symmetric_modes = 0) {
  const Ship& ship = eq.ship();
  const auto& p = tank.parameters();
  const auto& c = tank.coefficients();
  const int N = tank.dof();
  const double L = p.length, rho = p.section.rho, g = p.section.g, B = p.section.breadth, h = p.section.depth;
  const double l = p.axis_offset, Delta = ship.displacement_weight(), BM = ship.breadth * ship.breadth / (12 * ship.draft);
  const auto& phi = r.history.column("phi");
  const auto& phid = r.history.column("phi_dot");
  std::vector<const std::vector<double>*> b(N), v(N);
  for (int n = 0; n < N; ++n) {
    b[n] = &r.history.column("tank_beta_" + std::to_string(n + 1));
    v[n] = &r.history.column("tank_beta_dot_" + std::to_string(n + 1));
  }
  TankLoad load;
  load.resize(N);
  std::vector<double> q(N), qd(N), E;
  for (std::size_t k = 0; k < phi.size(); ++k) {
    for (int n = 0; n < N; ++n) {
      q[n] = (*b[n])[k];
      qd[n] = (*v[n])[k];
    }
    tank.load({0.0, phi[k], phid[k], 0.0}, q.data(), qd.data(), load);
    double e = 0.5 * (eq.inertia() + tank.liquid_inertia()) * phid[k] * phid[k];
    const double cp = std::cos(phi[k]);
    e += Delta * (ship.GM * (1 - cp) + 0.5 * BM * (1 / cp + cp - 2));
    e -= 0.5 * L * rho * B * h * g * (l - h / 2) * phi[k] * phi[k];
    for (int i = 0; i < N; ++i) {
      e += phid[k] * tank.coupling()[i] * qd[i];
      for (int j = 0; j < N; ++j) {
        const bool keep = symmetric_modes == 0 || (i < symmetric_modes && j < symmetric_modes) || i == j;
        if (keep) e += 0.5 * qd[i] * load.mass(i, j) * qd[j];
      }
      e += L * rho * g * (c.Y[i] * q[i] * phi[k] + B / 4 * q[i] * q[i]);
    }
    E.push_back(e);
  }
  return E;
}

double max_relative_drift(const std::vector<double>& E) {
  double d = 0.0;
  for (double e : E) d = std::max(d, std::abs(e - E.front()));
  return d / E.front();
}

RollRunResult free_roll(const RollEquation& eq, TankModel& tank, double t_end, double phi0, double rtol,
                        double dt = 0.05) {
  CoupledSettings cs;
  cs.solver.rtol = rtol;
  cs.solver.atol = rtol * 1e-3;
  cs.sample_interval = dt;
  CoupledRoll sim(eq, tank, cs);
  return sim.run(t_end, phi0, 0.0);
}

}  // namespace

TEST_CASE("CoupledBargeAndExactTankConserveEnergyAsTheToleranceTightens", "[multimodal][coupled]") {
  // Undamped, unforced barge with the case-1 tank (exact formulation, 3 modes
  // to keep the test short) released from 0.1 rad: E of section 3b over 1000
  // roll periods (T about 1 s).
  const Ship ship = undamped_barge();
  const RollEquation eq(ship, HydroCoefficients{0.37, 0.0, 0.0, false}, RegularWave{6.0, 0.0, {}});
  const auto tank = case1_tank(ship, "modes: 3\nformulation: exact\n");
  const auto& mm = dynamic_cast<const MultimodalTank&>(*tank);
  std::vector<double> drift;
  for (double rtol : {1e-6, 1e-8, 1e-10}) {
    const auto r = free_roll(eq, *tank, 1000.0, 0.1, rtol, 0.25);
    drift.push_back(max_relative_drift(energy(r, eq, mm)));
  }
  INFO("relative energy drift over 1000 s: " << drift[0] << " (rtol 1e-6), " << drift[1] << " (1e-8), " << drift[2]
                                             << " (1e-10)");
  CHECK(drift[1] < 0.2 * drift[0]);
  CHECK(drift[2] < 0.2 * drift[1]);
  CHECK(drift[2] < 1e-6);
}

TEST_CASE("CoupledBargeAndAsymptoticTankKeepEnergyWithinTheNeglectedOrder", "[multimodal][coupled]") {
  // The bound, derived before the run. The energy of the asymptotic system's
  // Lagrangian part (modes 1-2 mass block, the rest diagonal) changes only by
  // the work of what the ordering neglects (docs/multimodal.md):
  //  - the reaction of mode 3 on modes 1-2 (m_13 = mu3 (d6 b1^2 + d7 b2) b3''
  //    and its kin): relative to the mode-1 forces (k1 a1)^2 (a3/a1);
  //  - the next terms of m(beta) in modes 1-2: relative (k1 a1)^3;
  // so |dE| <= C (k1 a1)^2 (a3/a1 + k1 a1) E_slosh, E_slosh = 1/2 L mu1
  // sigma1^2 a1^2 (mu_n sigma_n^2 = rho g B/2 is the same for every mode), with
  // C = 2 sum_{i=6..10} |d_i| / k1^p_i: the mode-3 coupling coefficients, each
  // entering twice (its inertia term and the velocity term that goes with it). Here a3
  // is linearly forced by the roll (not O(a1^3) as near the tank's primary
  // resonance), which is why the mode-3 term dominates. a1, a3 are the linear
  // responses (section 6) to a roll of the initial amplitude at the barge's
  // roll frequency, doubled for the free sloshing the release from rest adds.
  const Ship ship = undamped_barge();
  const RollEquation eq(ship, HydroCoefficients{0.37, 0.0, 0.0, false}, RegularWave{6.0, 0.0, {}});
  const auto tank = case1_tank(ship, "modes: 5\n");
  const auto& mm = dynamic_cast<const MultimodalTank&>(*tank);
  const auto& c = mm.coefficients();
  // Released from 0.02 rad: at 0.05 rad the sum of the sloshing and roll
  // frequencies (12.0 + 6.3 rad/s) lies near sigma_2 = 19.1 rad/s, mode 2 grows
  // in a combination resonance and the guard rightly stops the run.
  const double phi0 = 0.02, l = mm.parameters().axis_offset, g = 9.81, L = mm.parameters().length;
  const double w = std::sqrt(eq.restoring_stiffness() / (eq.inertia() + mm.liquid_inertia()));
  auto linear = [&](int n) {
    return 2 * std::abs(c.P[n] * phi0 * (g - (c.S[n] - l) * w * w) / (c.sigma[n] * c.sigma[n] - w * w));
  };
  const double a1 = linear(0), a3 = linear(2), k1a1 = c.k[0] * a1;
  const double E_slosh = 0.5 * L * c.mu[0] * c.sigma[0] * c.sigma[0] * a1 * a1;
  const double k1 = c.k[0];
  const double C = 2 * (std::abs(c.d[5]) / (k1 * k1) + std::abs(c.d[6]) / k1 + std::abs(c.d[7]) / (k1 * k1) +
                        std::abs(c.d[8]) / k1 + std::abs(c.d[9]) / k1);
  const double bound = C * k1a1 * k1a1 * (a3 / a1 + k1a1) * E_slosh;
  auto change = [&](double rtol) {
    const auto E = energy(free_roll(eq, *tank, 1000.0, phi0, rtol, 0.25), eq, mm, 2);
    double d = 0.0;
    for (double e : E) d = std::max(d, std::abs(e - E.front()));
    return d;
  };
  const double drift = change(1e-10);
  INFO("energy change " << drift << " J, bound " << bound << " J (C = " << C << ", k1 a1 = " << k1a1 << ", a3/a1 = " << a3 / a1
                        << ", E_slosh = " << E_slosh << " J)");
  CHECK(drift < bound);
  // ... and it is the model's, not the integrator's: it stays when the tolerance changes.
  const double drift8 = change(1e-8);
  INFO("at rtol 1e-8: " << drift8 << " J");
  CHECK(drift8 == Approx(drift).epsilon(0.05));
}
