#include "shipdynamics/ForcedRoll.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slosh {

RollMotion forced_motion(const ForcedRollSettings& s, double t) {
  SinSquaredRamp ramp{s.ramp_periods * 2.0 * M_PI / s.omega};
  const double D = ramp.value(t), Dd = ramp.rate(t), Ddd = ramp.curvature(t);
  const double w = s.omega, sn = std::sin(w * t), cs = std::cos(w * t), a = s.amplitude;
  return {t, a * D * sn, a * (Dd * sn + D * w * cs), a * (Ddd * sn + 2.0 * Dd * w * cs - D * w * w * sn)};
}

FirstHarmonic first_harmonic(const std::vector<double>& t, const std::vector<double>& m, double omega, double t0,
                             double t1) {
  double a = 0.0, b = 0.0;
  int n = 0;
  const double eps = 1e-9 * (t1 - t0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 - eps || t[i] >= t1 - eps) continue;  // half-open window [t0, t1)
    a += m[i] * std::sin(omega * t[i]);
    b += m[i] * std::cos(omega * t[i]);
    ++n;
  }
  if (n < 4) throw std::invalid_argument("first_harmonic: too few samples in the window");
  a *= 2.0 / n;
  b *= 2.0 / n;
  FirstHarmonic h;
  h.in_phase = a;
  h.quadrature = -b + 0.0;  // + 0.0: no "-0" in the tables
  h.amplitude = std::hypot(a, b);
  h.phase_lag = h.amplitude > 0 ? std::atan2(-b, a) : 0.0;
  if (h.phase_lag <= -M_PI) h.phase_lag += 2.0 * M_PI;
  return h;
}

ForcedRollResult run_forced_roll(TankModel& tank, const ForcedRollSettings& s) {
  if (!(s.omega > 0) || s.periods < 1 || s.analysis_periods < 1 || s.analysis_periods > s.periods ||
      s.samples_per_period < 8 || s.statistics_from_period < -1 || s.statistics_from_period >= s.periods)
    throw std::invalid_argument("run_forced_roll: inconsistent settings");
  ForcedRollResult r;
  r.omega = s.omega;
  const int n = tank.dof();
  std::vector<Channel> ch = {{"t", "s"}, {"theta", "rad"}, {"theta_dot", "rad/s"}, {"theta_ddot", "rad/s^2"},
                             {"moment", "N m"}};
  for (const Channel& c : tank.channels()) ch.push_back(renamed(c, "tank_" + c.name));
  r.history.declare(ch);

  const double T = 2.0 * M_PI / s.omega;
  const double dt = T / s.samples_per_period;
  const long samples = static_cast<long>(s.periods) * s.samples_per_period;
  TankLoad load;
  load.resize(n);
  std::vector<double> y(2 * n, 0.0), qdd(n, 0.0), vals(tank.channels().size());
  tank.initial_state(y.data(), y.data() + n);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(std::max(n, 1));
  Eigen::VectorXd rhs_b(n), x(n);

  // Tank accelerations under the prescribed motion: mass q'' = force - c theta''.
  auto solve = [&](const RollMotion& m, const double* yy, double* out) {
    tank.load(m, yy, yy + n, load);
    if (n == 0) return;
    rhs_b = load.force - load.coupling * m.phi_ddot;
    lu.compute(load.mass);
    x.noalias() = lu.solve(rhs_b);
    for (int i = 0; i < n; ++i) out[i] = x[i];
  };
  const double t_total = samples * dt;
  auto record = [&](double t) {
    const RollMotion m = forced_motion(s, t);
    solve(m, y.data(), qdd.data());
    tank.check(m, y.data(), y.data() + n);
    std::vector<double> row = {t, m.phi, m.phi_dot, m.phi_ddot, liquid_moment(load, m.phi_ddot, qdd.data())};
    tank.sample(m, y.data(), y.data() + n, qdd.data(), vals.data());
    row.insert(row.end(), vals.begin(), vals.end());
    for (std::size_t c = 0; c < row.size(); ++c) r.history.columns[c].push_back(row[c]);
    if (s.progress) s.progress(t, t_total);
  };

  try {
  if (n > 0) {
    OdeSolver solver(2 * n, s.solver, [&](double t, const double* yy, double* yd) {
      const RollMotion m = forced_motion(s, t);
      for (int i = 0; i < n; ++i) yd[i] = yy[n + i];
      solve(m, yy, yd + n);
    });
    double t = 0.0;
    solver.reset(t, y.data());
    record(0.0);
    for (long k = 1; k <= samples; ++k) {
      solver.advance(k * dt, t, y.data());
      record(k * dt);
    }
    r.stats = solver.stats();
  } else {
    // Sub-stepped tank: advance between samples (split where the tank asks for shorter intervals).
    const double dc = tank.coupling_interval();
    const int split = dc > 0 ? std::max(1, static_cast<int>(std::ceil(dt / dc - 1e-9))) : 1;
    record(0.0);
    RollMotion last = forced_motion(s, 0.0);
    for (long k = 1; k <= samples; ++k) {
      for (int j = 1; j <= split; ++j) {
        const RollMotion now = forced_motion(s, (k - 1) * dt + j * dt / split);
        tank.advance(last, now);
        last = now;
      }
      record(k * dt);
    }
  }

  } catch (const std::exception& e) {
    // A tank that left its model's range (or a solver failure): keep the
    // history up to there and say why; no harmonic is computed.
    r.failure = e.what();
    r.warnings = tank.warnings();
    r.harmonic.amplitude = r.harmonic.phase_lag = r.harmonic.in_phase = r.harmonic.quadrature = std::nan("");
    return r;
  }
  const auto& t = r.history.column("t");
  const auto& M = r.history.column("moment");
  const double t_end = samples * dt;
  r.harmonic = first_harmonic(t, M, s.omega, t_end - s.analysis_periods * T, t_end);
  for (int j = s.analysis_periods; j >= 1; --j)
    r.per_period_amplitude.push_back(first_harmonic(t, M, s.omega, t_end - j * T, t_end - (j - 1) * T).amplitude);
  const auto [lo, hi] = std::minmax_element(r.per_period_amplitude.begin(), r.per_period_amplitude.end());
  r.periodic = *hi > 0 ? (*hi - *lo) / *hi <= s.periodic_tolerance : true;
  // Per-cycle peaks and integrals of the aggregated channels.
  r.first_statistics_period = s.statistics_from_period >= 0 ? s.statistics_from_period : std::min(s.ramp_periods, s.periods - 1);
  for (std::size_t c = 0; c < r.history.channels.size(); ++c) {
    const Channel& ch_c = r.history.channels[c];
    if (ch_c.kind == ChannelKind::Instant) continue;
    r.cycle_stats.push_back(cycle_statistics(ch_c, t, r.history.columns[c], r.first_statistics_period * T, T,
                                             s.periods - r.first_statistics_period));
  }
  r.warnings = tank.warnings();
  return r;
}

}  // namespace slosh
