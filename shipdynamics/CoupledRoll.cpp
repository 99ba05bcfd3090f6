#include "shipdynamics/CoupledRoll.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slosh {

const std::vector<double>& History::column(const std::string& name) const {
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (channels[i].name == name) return columns[i];
  throw std::out_of_range("no history channel '" + name + "'");
}

CoupledRoll::CoupledRoll(const RollEquation& eq, TankModel& tank, const CoupledSettings& s)
    : eq_(eq), tank_(tank), settings_(s), n_(tank.dof()) {
  if (!(s.sample_interval > 0.0)) throw std::invalid_argument("CoupledRoll: sample interval must be positive");
  load_.resize(n_);
  A_.setZero(n_ + 1, n_ + 1);
  b_.setZero(n_ + 1);
  x_.setZero(n_ + 1);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(n_ + 1);
}

std::vector<Channel> CoupledRoll::channels() const {
  std::vector<Channel> c = {{"t", "s"},
                            {"phi", "rad"},
                            {"phi_dot", "rad/s"},
                            {"phi_ddot", "rad/s^2"},
                            {"M_add", "N m"},
                            {"M_rest", "N m"},
                            {"M_damp_linear", "N m"},
                            {"M_damp_quadratic", "N m"},
                            {"M_wave", "N m"},
                            {"M_fl", "N m"}};
  for (const Channel& t : tank_.channels()) c.push_back(renamed(t, "tank_" + t.name));
  return c;
}

double CoupledRoll::accelerations(double t, const double* y, double* q_ddot) {
  const RollMotion m{t, y[0], y[1], 0.0};
  const double* q = y + 2;
  const double* q_dot = y + 2 + n_;
  const double M_ship = eq_.moments(t, y[0], y[1]).sum();
  tank_.load(m, q, q_dot, load_);
  load_.moment += moment_slope_ * (t - t_k_);  // zero unless a sub-stepped tank is extrapolated
  const double I = eq_.inertia() + load_.inertia;
  if (n_ == 0) return (M_ship + load_.moment) / I;
  // One implicit system for roll and the tank's coordinates.
  A_(0, 0) = I;
  A_.block(0, 1, 1, n_) = load_.coupling.transpose();
  A_.block(1, 0, n_, 1) = load_.coupling;
  A_.block(1, 1, n_, n_) = load_.mass;
  b_[0] = M_ship + load_.moment;
  b_.tail(n_) = load_.force;
  lu_.compute(A_);
  x_.noalias() = lu_.solve(b_);
  for (int i = 0; i < n_; ++i) q_ddot[i] = x_[i + 1];
  return x_[0];
}

void CoupledRoll::rhs(double t, const double* y, double* ydot) {
  ydot[0] = y[1];
  for (int i = 0; i < n_; ++i) ydot[2 + i] = y[2 + n_ + i];
  ydot[1] = accelerations(t, y, ydot + 2 + n_);
  if (!std::isfinite(ydot[1])) throw SolverError("non-finite roll acceleration at t = " + std::to_string(t) + " s");
}

void CoupledRoll::record(double t, const double* y, History& h) {
  std::vector<double> qdd(n_);
  const double phidd = accelerations(t, y, qdd.data());
  const RollMotion m{t, y[0], y[1], phidd};
  tank_.check(m, y + 2, y + 2 + n_);
  const RollMoments mo = eq_.moments(t, y[0], y[1]);
  const double Mfl = liquid_moment(load_, phidd, qdd.data());
  std::vector<double> row = {t,
                             y[0],
                             y[1],
                             phidd,
                             -eq_.coefficients().A44 * phidd,
                             mo.restoring,
                             mo.damping_linear,
                             mo.damping_quadratic,
                             mo.wave,
                             Mfl};
  std::vector<double> tank_values(tank_.channels().size());
  tank_.sample(m, y + 2, y + 2 + n_, qdd.data(), tank_values.data());
  row.insert(row.end(), tank_values.begin(), tank_values.end());
  for (std::size_t c = 0; c < row.size(); ++c) h.columns[c].push_back(row[c]);
}

RollRunResult CoupledRoll::run(double t_end, double phi0, double phi_dot0) {
  RollRunResult r;
  r.history.declare(channels());
  const int ny = 2 + 2 * n_;
  std::vector<double> y(ny, 0.0);
  y[0] = phi0;
  y[1] = phi_dot0;
  tank_.initial_state(y.data() + 2, y.data() + 2 + n_);

  OdeSolver solver(ny, settings_.solver, [this](double t, const double* yy, double* yd) { rhs(t, yy, yd); });
  solver.set_roots(1, [](double, const double* yy, double* g) { g[0] = yy[1]; });  // phi' = 0: roll extrema
  double t = 0.0;
  solver.reset(t, y.data());
  record(t, y.data(), r.history);

  const double dt_s = settings_.sample_interval;
  const double dt_c = settings_.coupling_interval > 0 ? settings_.coupling_interval : tank_.coupling_interval();
  const bool stepped = dt_c > 0.0;
  long k_sample = 1, k_couple = 1;
  std::vector<double> qdd(n_);
  RollMotion last{0.0, y[0], y[1], 0.0};
  moment_slope_ = 0.0;
  t_k_ = 0.0;
  if (stepped) last.phi_ddot = accelerations(t, y.data(), qdd.data());
  double last_moment = load_.moment;

  // Targets are k * interval, computed from integers so that no drift builds up.
  auto next_sample = [&] { return std::min(t_end, k_sample * dt_s); };
  auto next_couple = [&] { return stepped ? std::min(t_end, k_couple * dt_c) : t_end; };
  const double eps = 1e-12 * std::max(1.0, t_end);

  // A failure during the run (a tank leaving its model's range, a capsize
  // beyond the GZ table, the solver giving up) ends it where it happened; the
  // result keeps everything up to there and says why in `failure`.
  try {
  while (t < t_end - eps) {
    const double target = std::min(next_sample(), next_couple());
    const OdeSolver::Event ev = solver.advance(target, t, y.data());
    if (ev == OdeSolver::Event::Root) {
      r.extrema.push_back({t, y[0]});
      if (std::abs(t - target) > eps) continue;
    }
    if (stepped && std::abs(t - next_couple()) <= eps) {
      // Sub-stepped tank: advance it over the interval the ship just covered,
      // then restart the integrator, since the tank's load jumps here.
      const RollMotion now{t, y[0], y[1], accelerations(t, y.data(), qdd.data())};
      tank_.advance(last, now);
      tank_.check(now, nullptr, nullptr);
      // The load the tank measured at t_k, and (linear predictor) its rate
      // over the interval just finished, carried into the next one.
      tank_.load(now, nullptr, nullptr, load_);
      moment_slope_ = settings_.predictor == LoadPredictor::Linear ? (load_.moment - last_moment) / (now.t - last.t) : 0.0;
      last_moment = load_.moment;
      t_k_ = now.t;
      last = now;
      ++k_couple;
      ++r.coupling_steps;
      solver.reset(t, y.data());
    }
    if (std::abs(t - next_sample()) <= eps) {
      record(t, y.data(), r.history);
      if (settings_.progress) settings_.progress(t, t_end);
      if (settings_.stop && settings_.check_every > 0 && k_sample % settings_.check_every == 0 && t < t_end - eps) {
        r.t_end = t;
        if (settings_.stop(r)) {
          r.stopped_early = true;
          break;
        }
      }
      ++k_sample;
    }
  }
  } catch (const std::exception& e) {
    r.failure = e.what();
  }
  r.t_end = r.history.rows() ? r.history.columns[0].back() : 0.0;
  r.stats = solver.stats();
  r.tank_seconds = tank_.advance_seconds();
  r.warnings = tank_.warnings();
  return r;
}

}  // namespace slosh
