#include "shipdynamics/CoupledRoll.hpp"

#include <cmath>
#include <string>

namespace slosh {

ShipDriver::ShipDriver(const RollEquation& eq, const TankModel& tank, double phi0, double phi_dot0)
    : eq_(eq), tank_(tank), n_(tank.dof()), r_(eq.memory_order()), phi0_(phi0), phi_dot0_(phi_dot0) {
  load_.resize(n_);
  A_.setZero(n_ + 1, n_ + 1);
  b_.setZero(n_ + 1);
  x_.setZero(n_ + 1);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(n_ + 1);
}

std::vector<Channel> ShipDriver::channels() const {
  std::vector<Channel> c = {{"t", "s"},          {"phi", "rad"},         {"phi_dot", "rad/s"},
                            {"phi_ddot", "rad/s^2"}, {"M_add", "N m"},    {"M_rest", "N m"},
                            {"M_damp_linear", "N m"}, {"M_damp_quadratic", "N m"}, {"M_wave", "N m"},
                            {"M_fl", "N m"}};
  if (r_ > 0) c.push_back({"M_radiation_memory", "N m"});
  return c;
}

void ShipDriver::initial_state(double* y) const {
  y[0] = phi0_;
  y[1] = phi_dot0_;
  tank_.initial_state(y + 2, y + 2 + n_);
  for (int i = 0; i < r_; ++i) y[2 + 2 * n_ + i] = 0.0;  // no radiation memory at rest
}

// Solves for phi'' and q'' at (t, y); leaves the tank load in load_.
RollMotion ShipDriver::motion(double t, const double* y, double* q_ddot) {
  const RollMotion m{t, y[0], y[1], 0.0};
  const double M_ship = eq_.moments(t, y[0], y[1], y + 2 + 2 * n_).sum();
  tank_.load(m, q(y), q_dot(y), load_);
  load_.moment += moment_extrapolation(t);  // zero unless a sub-stepped tank is extrapolated
  const double I = eq_.inertia() + load_.inertia;
  if (n_ == 0) return {t, y[0], y[1], (M_ship + load_.moment) / I};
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
  return {t, y[0], y[1], x_[0]};
}

void ShipDriver::rhs(double t, const double* y, double* ydot) {
  ydot[0] = y[1];
  for (int i = 0; i < n_; ++i) ydot[2 + i] = y[2 + n_ + i];
  ydot[1] = motion(t, y, ydot + 2 + n_).phi_ddot;
  eq_.memory_rate(y + 2 + 2 * n_, y[1], ydot + 2 + 2 * n_);
  if (!std::isfinite(ydot[1])) throw SolverError("non-finite roll acceleration at t = " + std::to_string(t) + " s");
}

void ShipDriver::row(const RollMotion& m, const double* y, const double* q_ddot, std::vector<double>& out) const {
  const RollMoments mo = eq_.moments(m.t, m.phi, m.phi_dot, y + 2 + 2 * n_);
  out.insert(out.end(), {m.t, m.phi, m.phi_dot, m.phi_ddot, -eq_.added_inertia() * m.phi_ddot, mo.restoring,
                         mo.damping_linear, mo.damping_quadratic, mo.wave, liquid_moment(load_, m.phi_ddot, q_ddot)});
  if (r_ > 0) out.push_back(mo.radiation_memory);
}

CoupledRoll::CoupledRoll(const RollEquation& eq, TankModel& tank, const CoupledSettings& s)
    : eq_(eq), tank_(tank), settings_(s) {
  if (!(s.sample_interval > 0.0)) throw std::invalid_argument("CoupledRoll: sample interval must be positive");
}

std::vector<Channel> CoupledRoll::channels() const { return coupled_channels(ShipDriver(eq_, tank_, 0, 0), tank_); }

RollRunResult CoupledRoll::run(double t_end, double phi0, double phi_dot0) {
  ShipDriver ship(eq_, tank_, phi0, phi_dot0);
  return run_coupled(ship, tank_, settings_, t_end);
}

}  // namespace slosh
