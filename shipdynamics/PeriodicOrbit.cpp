#include "shipdynamics/PeriodicOrbit.hpp"

#include "shipdynamics/CoupledRoll.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace slosh {

namespace {

/// A driver's equations (the ship's, or the rig's) integrated over whole excitation periods.
class PeriodMap {
 public:
  PeriodMap(MotionDriver& driver, TankModel& tank, const SolverSettings& s)
      : driver_(driver), tank_(tank), n_(driver_.state_size()),
        solver_(n_, s, [this](double t, const double* y, double* yd) { driver_.rhs(t, y, yd); }),
        qdd_(std::max(tank.dof(), 0) + 1) {
    if (driver_.feedback())
      solver_.set_roots(1, [](double, const double* y, double* g) { g[0] = y[1]; });  // roll extrema
  }

  int size() const { return n_; }
  void initial_state(double* y) const { driver_.initial_state(y); }
  SolverStats stats() const { return solver_.stats(); }

  /// Integrates y from t0 to t0 + T, stopping at `samples` equal sub-intervals;
  /// returns max |phi| over [t0, t0 + T] (the ends and every extremum).
  /// With maxabs, the largest |y_j| seen at the stops and extrema is kept there;
  /// with check, the tank's validity check runs at the extrema and at the end.
  double period(double t0, double T, std::vector<double>& y, int samples = 1, std::vector<double>* maxabs = nullptr,
                bool check = false) {
    double amp = std::abs(y[0]), t = t0;
    solver_.reset(t0, y.data());
    auto seen = [&] {
      amp = std::max(amp, std::abs(y[0]));
      if (maxabs)
        for (int j = 0; j < n_; ++j) (*maxabs)[j] = std::max((*maxabs)[j], std::abs(y[j]));
      if (check) {
        const RollMotion m = driver_.motion(t, y.data(), qdd_.data());
        tank_.check(m, driver_.q(y.data()), driver_.q_dot(y.data()));
      }
    };
    for (int k = 1; k <= samples; ++k) {
      const double target = k == samples ? t0 + T : t0 + k * T / samples;
      while (solver_.advance(target, t, y.data()) == OdeSolver::Event::Root) {
        seen();
        if (std::abs(t - target) <= 1e-12 * std::max(1.0, target)) break;
      }
      seen();
    }
    ++periods_;
    return amp;
  }
  long periods() const { return periods_; }

  /// Integrates y from t0 over one period T, calling at(t, y) at t0 + k T / samples, k = 0 .. samples - 1.
  void sample(double t0, double T, std::vector<double> y, int samples,
              const std::function<void(double, const double*)>& at) {
    double t = t0;
    solver_.reset(t0, y.data());
    at(t0, y.data());
    for (int k = 1; k < samples; ++k) {
      const double target = t0 + k * T / samples;
      while (solver_.advance(target, t, y.data()) == OdeSolver::Event::Root)
        if (std::abs(t - target) <= 1e-12 * std::max(1.0, target)) break;
      at(target, y.data());
    }
  }

 private:
  MotionDriver& driver_;
  TankModel& tank_;
  int n_;
  OdeSolver solver_;
  std::vector<double> qdd_;
  long periods_ = 0;
};

}  // namespace

namespace {

PeriodicOrbit shoot(PeriodMap& map, const SolverSettings& solver, double T, long ramp_periods,
                    const PeriodicOrbitSettings& s) {
  const int n = map.size();
  PeriodicOrbit o;

  // 1. March through the ramp and the warm-up; the scales s_j from the last period.
  std::vector<double> y(n), scale(n, 0.0);
  map.initial_state(y.data());
  const long warm = ramp_periods + std::max(1, s.warmup_periods);
  for (long k = 0; k < warm; ++k) map.period(k * T, T, y, k + 1 == warm ? 64 : 1, k + 1 == warm ? &scale : nullptr, true);
  o.t0 = warm * T;
  // Residuals in units of the integrator's tolerance on each component.
  std::vector<double> weight(n);
  for (int j = 0; j < n; ++j) weight[j] = 1.0 / (solver.rtol * scale[j] + solver.atol);
  const double tol = s.tolerance > 0 ? s.tolerance : 10.0;
  using Vec = Eigen::VectorXd;
  auto residual = [&](const Vec& G) {
    double r = 0;
    for (int j = 0; j < n; ++j) r = std::max(r, std::abs(G[j]) * weight[j]);
    return r;
  };
  auto P = [&](const Vec& x) {
    std::vector<double> v(x.data(), x.data() + n);
    map.period(o.t0, T, v);
    return Vec(Eigen::Map<Vec>(v.data(), n));
  };

  // 2. Newton on G(y) = P(y) - y. The Jacobian dP/dy by forward differences
  // (one period per component) at the first iterate; then Broyden's rank-one
  // updates of it (one period per iteration), refreshed by differences
  // wherever an iteration cuts the residual less than tenfold.
  Vec x = Eigen::Map<Vec>(y.data(), n), Px = P(x);
  double r = residual(Px - x);
  Eigen::MatrixXd J(n, n);
  bool have_jacobian = false, exact_here = false;  // exact_here: J is the difference Jacobian at x
  auto jacobian = [&] {
    for (int j = 0; j < n; ++j) {
      const double h = 1e-4 * scale[j] + 1e3 * solver.atol;
      Vec xp = x;
      xp[j] += h;
      J.col(j) = (P(xp) - Px) / h;
    }
    have_jacobian = exact_here = true;
  };
  bool refresh = true;
  for (;;) {
    if (r <= tol) {
      o.converged = true;
      break;
    }
    if (o.iterations == s.max_iterations) break;
    if (refresh || !have_jacobian) jacobian();
    const Vec dx = (J - Eigen::MatrixXd::Identity(n, n)).partialPivLu().solve(-(Px - x));
    if (!dx.allFinite()) {
      o.message = "singular Newton system (a Floquet multiplier at 1)";
      break;
    }
    // Halve the step while the residual grows (at most 4 times).
    double lambda = 1.0;
    Vec xn = x + dx, Pn = P(xn);
    double rn = residual(Pn - xn);
    for (int h = 0; h < 4 && !(rn < r); ++h) {
      lambda *= 0.5;
      xn = x + lambda * dx;
      Pn = P(xn);
      rn = residual(Pn - xn);
    }
    // Broyden: J + (dP - J dx) dx^T / dx^T dx, so that J dx = dP holds.
    const Vec step = xn - x, dP = Pn - Px;
    if (step.squaredNorm() > 0) J += (dP - J * step) * step.transpose() / step.squaredNorm();
    exact_here = false;
    refresh = !(rn < 0.5 * r);
    const bool stalled = !(rn < 0.5 * r);
    x = xn;
    Px = Pn;
    r = rn;
    ++o.iterations;
    // The integrator's own error varies with the start: below a few tens of
    // tolerances the residual stops falling. Stalled there, it has converged.
    if (stalled && r <= s.noise_floor * tol) {
      o.converged = true;
      o.at_noise_floor = true;
      break;
    }
  }
  // The multipliers from the difference Jacobian on the orbit itself.
  if (o.converged && !exact_here) jacobian();
  o.residual = r;
  o.y0.assign(x.data(), x.data() + n);
  if (!o.converged && o.message.empty()) {
    char m[200];
    std::snprintf(m, sizeof m, "Newton did not converge in %d iterations (residual %.3g tolerances, needs %.3g)",
                  o.iterations, r, tol);
    o.message = m;
  }

  // 3. The orbit's amplitude (one more period, extrema by root finding) and its multipliers.
  std::vector<double> orbit = o.y0;
  o.amplitude = map.period(o.t0, T, orbit, 1, nullptr, true);
  if (have_jacobian) {
    Eigen::EigenSolver<Eigen::MatrixXd> es(J, false);
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) o.floquet.push_back(es.eigenvalues()[i]);
    std::sort(o.floquet.begin(), o.floquet.end(),
              [](const std::complex<double>& a, const std::complex<double>& b) { return std::abs(a) > std::abs(b); });
    o.floquet_max = o.floquet.empty() ? 0.0 : std::abs(o.floquet.front());
    char m[240];
    if (o.floquet_max >= 1.0) {
      std::snprintf(m, sizeof m,
                    "periodic orbit unstable: Floquet multiplier of modulus %.4f (a marching run would leave it)",
                    o.floquet_max);
      o.warnings.push_back(m);
    } else if (o.floquet_max > s.floquet_warning) {
      std::snprintf(m, sizeof m,
                    "Floquet multiplier of modulus %.4f near the unit circle: transient barely damped, or near a "
                    "bifurcation (jump, subharmonic)",
                    o.floquet_max);
      o.warnings.push_back(m);
    }
  } else {
    o.floquet_max = std::nan("");
  }
  o.periods_integrated = map.periods();
  o.stats = map.stats();
  return o;
}

}  // namespace

PeriodicOrbit find_periodic_orbit(const RollEquation& eq, TankModel& tank, const SolverSettings& solver,
                                  double phi0, double phi_dot0, const PeriodicOrbitSettings& s) {
  if (tank.coupling_interval() > 0.0)
    throw std::invalid_argument("find_periodic_orbit: the " + tank.kind() + " tank is sub-stepped (no ODE state)");
  const double T = eq.wave().period();
  ShipDriver driver(eq, tank, phi0, phi_dot0);
  PeriodMap map(driver, tank, solver);
  return shoot(map, solver, T, std::lround(std::ceil(eq.wave().ramp.duration / T - 1e-9)), s);
}

PeriodicOrbit find_periodic_orbit(MotionDriver& driver, TankModel& tank, const SolverSettings& solver, double T,
                                  long ramp_periods, const PeriodicOrbitSettings& s,
                                  const std::function<void(double, const double*)>& sample_orbit, int samples) {
  if (tank.coupling_interval() > 0.0 || driver.state_size() == 0)
    throw std::invalid_argument("find_periodic_orbit: the " + tank.kind() + " tank has no ODE state");
  PeriodMap map(driver, tank, solver);
  PeriodicOrbit o = shoot(map, solver, T, ramp_periods, s);
  if (sample_orbit && samples > 0) map.sample(o.t0, T, o.y0, samples, sample_orbit);
  return o;
}

}  // namespace slosh
