#include "shipdynamics/ForcedRoll.hpp"

#include "shipdynamics/Errors.hpp"
#include "shipdynamics/PeriodicOrbit.hpp"
#include "shipdynamics/TankCoupling.hpp"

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

namespace {

/// The rig: the tank rolled with the prescribed motion; the glue integrates
/// an ODE tank's q (mass q'' = force - coupling theta'') or advances a
/// sub-stepped one. State y = [q_1..q_n, q_1'..q_n'].
class RigDriver final : public MotionDriver {
 public:
  RigDriver(const ForcedRollSettings& s, const TankModel& tank) : s_(s), tank_(tank), n_(tank.dof()) {
    load_.resize(n_);
    lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(std::max(n_, 1));
    b_.setZero(n_);
    x_.setZero(n_);
  }
  /// t, theta, theta_dot, theta_ddot, moment.
  std::vector<Channel> channels() const override {
    return {{"t", "s"}, {"theta", "rad"}, {"theta_dot", "rad/s"}, {"theta_ddot", "rad/s^2"}, {"moment", "N m"}};
  }
  int state_size() const override { return 2 * n_; }
  void initial_state(double* y) const override { tank_.initial_state(y, y + n_); }
  bool feedback() const override { return false; }
  RollMotion motion(double t, const double* y, double* q_ddot) override {
    const RollMotion m = forced_motion(s_, t);
    tank_.load(m, q(y), q_dot(y), load_);
    if (n_ == 0) return m;
    b_ = load_.force - load_.coupling * m.phi_ddot;
    lu_.compute(load_.mass);
    x_.noalias() = lu_.solve(b_);
    for (int i = 0; i < n_; ++i) q_ddot[i] = x_[i];
    return m;
  }
  void rhs(double t, const double* y, double* ydot) override {
    for (int i = 0; i < n_; ++i) ydot[i] = y[n_ + i];
    motion(t, y, ydot + n_);
  }
  const TankLoad& load() const override { return load_; }
  const double* q(const double* y) const override { return y; }
  const double* q_dot(const double* y) const override { return y + n_; }
  void row(const RollMotion& m, const double*, const double* q_ddot, std::vector<double>& out) const override {
    out.insert(out.end(), {m.t, m.phi, m.phi_dot, m.phi_ddot, liquid_moment(load_, m.phi_ddot, q_ddot)});
  }

 private:
  const ForcedRollSettings& s_;
  const TankModel& tank_;
  int n_;
  TankLoad load_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd b_, x_;
};

FirstHarmonic harmonic_of(double amplitude, double phase_lag) {
  FirstHarmonic h;
  h.amplitude = amplitude;
  h.phase_lag = std::remainder(phase_lag, 2.0 * M_PI);
  if (h.phase_lag <= -M_PI) h.phase_lag += 2.0 * M_PI;
  h.in_phase = amplitude * std::cos(h.phase_lag);
  h.quadrature = amplitude * std::sin(h.phase_lag) + 0.0;
  return h;
}

/// The steady harmonic (issue 14) into r: shooting for an ODE tank, else the
/// per-period harmonics after the ramp extrapolated; r keeps the last
/// periods' where neither holds.
void steady_harmonic(ForcedRollResult& r, TankModel& tank, const ForcedRollSettings& s, double T) {
  const auto& t = r.history.column("t");
  const auto& M = r.history.column("moment");
  std::string why;
  if (tank.dof() > 0 && tank.coupling_interval() <= 0.0) {
    RigDriver rig(s, tank);
    std::vector<double> ts, ms, qdd(tank.dof());
    PeriodicOrbit o;
    try {
      o = find_periodic_orbit(rig, tank, s.solver, T, s.ramp_periods, PeriodicOrbitSettings{},
                              [&](double tk, const double* y) {
                                const RollMotion m = rig.motion(tk, y, qdd.data());
                                ts.push_back(tk);
                                ms.push_back(liquid_moment(rig.load(), m.phi_ddot, qdd.data()));
                              },
                              s.samples_per_period);
      if (!o.converged) why = o.message;
    } catch (const SimulationError& e) {
      why = std::string("shooting failed: ") + e.what();
    }
    r.orbit_periods = o.periods_integrated;
    if (why.empty()) {
      r.harmonic = first_harmonic(ts, ms, s.omega, o.t0, o.t0 + T);
      r.steady_method = SteadyMethod::Shooting;
      r.floquet_max = o.floquet_max;
      // The residual left, carried to the orbit (1 / (1 - |mu|max)), relative to the moment.
      const double rel = o.residual * s.solver.rtol / std::max(1e-3, 1.0 - std::min(o.floquet_max, 1.0));
      r.amplitude_uncertainty = rel * r.harmonic.amplitude;
      r.phase_uncertainty = rel;
      r.steady_note = "shooting";
      for (const std::string& w : o.warnings) r.warnings.push_back(w);
      return;
    }
    r.floquet_max = o.floquet.empty() ? std::nan("") : o.floquet_max;
    why = "shooting did not converge (" + why + "): ";
  }
  // The per-period first harmonics after the ramp: amplitude and (unwrapped) phase lag extrapolated.
  std::vector<double> amp, lag;
  for (int j = s.ramp_periods; j < s.periods; ++j) {
    const FirstHarmonic h = first_harmonic(t, M, s.omega, j * T, (j + 1) * T);
    double e = h.phase_lag;
    if (!lag.empty()) e = lag.back() + std::remainder(e - lag.back(), 2.0 * M_PI);
    amp.push_back(h.amplitude);
    lag.push_back(e);
  }
  const AmplitudeExtrapolation xa = extrapolate_amplitude(amp), xe = extrapolate_amplitude(lag);
  if (xa.good && xe.good) {
    r.harmonic = harmonic_of(xa.amplitude, xe.amplitude);
    r.steady_method = SteadyMethod::Extrapolated;
    r.amplitude_uncertainty = xa.uncertainty;
    r.phase_uncertainty = xe.uncertainty;
    r.steady_note = why + "extrapolated from the per-period harmonics";
  } else {
    r.steady_note = why + "last periods (no extrapolation: " + (xa.good ? xe.note + " (phase)" : xa.note) + ")";
  }
  if (!why.empty()) r.warnings.push_back("steady harmonic: " + r.steady_note);  // as a sweep: a failed shooting is said
}

}  // namespace

ForcedRollResult run_forced_roll(TankModel& tank, const ForcedRollSettings& s) {
  if (!(s.omega > 0) || s.periods < 1 || s.analysis_periods < 1 || s.analysis_periods > s.periods ||
      s.samples_per_period < 8 || s.statistics_from_period < -1 || s.statistics_from_period >= s.periods)
    throw std::invalid_argument("run_forced_roll: inconsistent settings");
  ForcedRollResult r;
  r.omega = s.omega;
  const double T = 2.0 * M_PI / s.omega;
  const double dt = T / s.samples_per_period;
  const long samples = static_cast<long>(s.periods) * s.samples_per_period;

  RigDriver rig(s, tank);
  CouplingSettings cs;
  cs.solver = s.solver;
  cs.sample_interval = dt;
  // A sub-stepped tank is advanced from sample to sample, split where it asks
  // for shorter intervals; an ODE tank's q is integrated by SUNDIALS.
  const double dc = tank.coupling_interval();
  if (tank.dof() == 0) cs.couplings_per_sample = dc > 0 ? std::max(1, static_cast<int>(std::ceil(dt / dc - 1e-9))) : 1;
  cs.progress = s.progress;
  RollRunResult run = run_coupled(rig, tank, cs, samples * dt);
  r.history = std::move(run.history);
  r.stats = run.stats;
  r.warnings = std::move(run.warnings);
  if (!run.failure.empty()) {
    // A tank that left its model's range (or a solver failure): the history
    // is kept up to there and says why; no harmonic is computed.
    r.failure = run.failure;
    r.harmonic.amplitude = r.harmonic.phase_lag = r.harmonic.in_phase = r.harmonic.quadrature = std::nan("");
    r.last_periods = r.harmonic;
    r.amplitude_uncertainty = r.phase_uncertainty = r.floquet_max = std::nan("");
    r.steady_note = "failed";
    return r;
  }
  const auto& t = r.history.column("t");
  const auto& M = r.history.column("moment");
  const double t_end = samples * dt;
  r.harmonic = r.last_periods = first_harmonic(t, M, s.omega, t_end - s.analysis_periods * T, t_end);
  for (int j = s.analysis_periods; j >= 1; --j)
    r.per_period_amplitude.push_back(first_harmonic(t, M, s.omega, t_end - j * T, t_end - (j - 1) * T).amplitude);
  const auto [lo, hi] = std::minmax_element(r.per_period_amplitude.begin(), r.per_period_amplitude.end());
  r.periodic = *hi > 0 ? (*hi - *lo) / *hi <= s.periodic_tolerance : true;
  r.steady_method = SteadyMethod::LastPeriods;
  r.amplitude_uncertainty = r.phase_uncertainty = r.floquet_max = std::nan("");
  r.steady_note = "last periods";
  if (s.steady) steady_harmonic(r, tank, s, T);
  // Per-cycle peaks and integrals of the aggregated channels.
  r.first_statistics_period = s.statistics_from_period >= 0 ? s.statistics_from_period : std::min(s.ramp_periods, s.periods - 1);
  for (std::size_t c = 0; c < r.history.channels.size(); ++c) {
    const Channel& ch_c = r.history.channels[c];
    if (ch_c.kind == ChannelKind::Instant) continue;
    r.cycle_stats.push_back(cycle_statistics(ch_c, t, r.history.columns[c], r.first_statistics_period * T, T,
                                             s.periods - r.first_statistics_period));
  }
  return r;
}

}  // namespace slosh
