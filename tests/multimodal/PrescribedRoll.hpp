#pragma once
// Test helper: a tank rolled with a prescribed phi(t), integrated here with
// GSL's rk8pd (independent of the ship side's SUNDIALS driver). State
// y = (q, q'); each right-hand side solves mass q'' = force - coupling phi''.

#include "shipdynamics/TankModel.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <Eigen/Dense>

#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

namespace slosh_test {

struct RollHistory {
  std::function<double(double)> phi, phi_dot, phi_ddot;
  static RollHistory at_rest() {
    auto z = [](double) { return 0.0; };
    return {z, z, z};
  }
  static RollHistory harmonic_cos(double amp, double w) {
    return {[=](double t) { return amp * std::cos(w * t); }, [=](double t) { return -amp * w * std::sin(w * t); },
            [=](double t) { return -amp * w * w * std::cos(w * t); }};
  }
  static RollHistory constant(double a) {
    return {[=](double) { return a; }, [](double) { return 0.0; }, [](double) { return 0.0; }};
  }
};

class PrescribedRoll {
 public:
  PrescribedRoll(const slosh::TankModel& tank, RollHistory roll, double eps_rel = 1e-11, double eps_abs = 1e-14)
      : tank_(tank), roll_(std::move(roll)), n_(tank.dof()) {
    load_.resize(n_);
    qdd_.resize(n_);
    y_.assign(2 * n_, 0.0);
    tank.initial_state(y_.data(), y_.data() + n_);
    sys_ = {&PrescribedRoll::rhs, nullptr, static_cast<size_t>(2 * n_), this};
    driver_.reset(gsl_odeiv2_driver_alloc_y_new(&sys_, gsl_odeiv2_step_rk8pd, 1e-4, eps_abs, eps_rel));
  }

  double* q() { return y_.data(); }
  double* q_dot() { return y_.data() + n_; }
  double t() const { return t_; }

  /// Advances to t1; throws if GSL fails.
  void advance_to(double t1) {
    const int s = gsl_odeiv2_driver_apply(driver_.get(), &t_, t1, y_.data());
    if (s != GSL_SUCCESS) throw std::runtime_error("rk8pd failed: " + std::string(gsl_strerror(s)));
  }
  void reset_driver() { gsl_odeiv2_driver_reset(driver_.get()); }

  slosh::RollMotion motion() const { return {t_, roll_.phi(t_), roll_.phi_dot(t_), roll_.phi_ddot(t_)}; }

  /// Modal accelerations and the liquid moment M_fl at the current state.
  double moment(Eigen::VectorXd* q_ddot = nullptr) {
    accelerations(t_, y_.data());
    if (q_ddot) *q_ddot = qdd_;
    return slosh::liquid_moment(load_, roll_.phi_ddot(t_), qdd_.data());
  }

  std::size_t rhs_calls() const { return calls_; }

 private:
  const slosh::TankModel& tank_;
  RollHistory roll_;
  int n_;
  std::vector<double> y_;
  double t_ = 0.0;
  slosh::TankLoad load_;
  Eigen::VectorXd qdd_;
  std::size_t calls_ = 0;
  gsl_odeiv2_system sys_{};
  std::unique_ptr<gsl_odeiv2_driver, decltype(&gsl_odeiv2_driver_free)> driver_{nullptr, gsl_odeiv2_driver_free};

  void accelerations(double t, const double* y) {
    const slosh::RollMotion m{t, roll_.phi(t), roll_.phi_dot(t), 0.0};
    tank_.load(m, y, y + n_, load_);
    qdd_ = load_.mass.partialPivLu().solve(load_.force - load_.coupling * roll_.phi_ddot(t));
  }

  static int rhs(double t, const double y[], double dydt[], void* self) {
    auto* r = static_cast<PrescribedRoll*>(self);
    ++r->calls_;
    r->accelerations(t, y);
    for (int i = 0; i < r->n_; ++i) {
      dydt[i] = y[r->n_ + i];
      dydt[r->n_ + i] = r->qdd_[i];
    }
    return GSL_SUCCESS;
  }
};

/// First-harmonic complex amplitude X with x(t) ~ Re(X e^{i w t}), from
/// samples x_k = x(t0 + k dt), k = 0..K-1, covering whole periods (K dt = m T);
/// the trapezoidal (rectangle, periodic) rule is spectrally accurate here.
inline std::complex<double> first_harmonic(const std::vector<double>& x, double t0, double dt, double w) {
  std::complex<double> s = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) s += x[k] * std::exp(std::complex<double>(0.0, -w * (t0 + k * dt)));
  return 2.0 * s / static_cast<double>(x.size());
}

}  // namespace slosh_test
