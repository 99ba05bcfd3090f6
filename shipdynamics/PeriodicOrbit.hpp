#pragma once
// The periodic steady state of a ship with an ODE tank (ballast, multimodal)
// by single shooting (docs/roll-model.md section 3, "The true steady state").
//
// The state y = [phi, phi', q, q'] of the ShipDriver (CoupledRoll.hpp) under
// a periodic wave (the ramp finished) obeys y(t0 + T) = P(y(t0)), P the
// one-period map. The steady state is the fixed point P(y*) = y*, found by
// Newton's method on G(y) = P(y) - y:
//   1. march the ODE from the scene's initial state for the ramp and a few
//      warm-up periods: the start y_0 (and per-component scales);
//   2. iterate the Newton step (dP/dy - I) dy = -G(y), halved while the
//      residual grows; dP/dy by forward differences (one period per
//      component) at the first iterate, then Broyden's rank-one updates (one
//      period per iteration), by differences again where an iteration cuts
//      the residual less than tenfold;
//   3. on the converged orbit: its amplitude max |phi| over one period (roll
//      extrema located by root finding on phi' = 0), and the Floquet
//      multipliers, the eigenvalues of dP/dy by differences on the orbit: all inside the unit circle for
//      a stable orbit; the largest modulus is the per-period decay of the
//      slowest transient (near 1: a lightly damped transient, or a
//      bifurcation: jump, subharmonic).
// A run that does not converge says why; the caller then falls back to time
// marching.

#include "shipdynamics/OdeSolver.hpp"
#include "shipdynamics/RollEquation.hpp"
#include "shipdynamics/TankCoupling.hpp"
#include "shipdynamics/TankModel.hpp"

#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace slosh {

struct PeriodicOrbitSettings {
  int warmup_periods = 4;      ///< marched after the ramp before the first Newton step (benchmarks/results/steady_state_warmup.txt)
  int max_iterations = 10;     ///< Newton iterations
  /// Converged when max_j |P_j(y) - y_j| / s_j is below this (s_j: the
  /// component's largest magnitude over the last warm-up period) in units of
  /// the integrator's tolerance on it, rtol s_j + atol; 0 = 10.
  double tolerance = 0.0;
  /// An iteration that cuts the residual less than twofold while it is within
  /// noise_floor x tolerance has reached the integrator's noise: converged.
  double noise_floor = 10.0;
  double floquet_warning = 0.99;  ///< a warning when the largest multiplier's modulus exceeds this
};

struct PeriodicOrbit {
  bool converged = false;
  bool at_noise_floor = false;            ///< converged by stalling within noise_floor x tolerance
  double t0 = 0.0;                        ///< s, start of the orbit period (a whole number of periods)
  std::vector<double> y0;                 ///< the state at t0 on the orbit (the last iterate if not converged)
  double amplitude = 0.0;                 ///< rad, max |phi| over one period of the orbit
  double residual = 0.0;                  ///< max_j |P_j(y0) - y0_j| / (rtol s_j + atol) at the end
  int iterations = 0;                     ///< Newton iterations done
  long periods_integrated = 0;            ///< one-period integrations, warm-up and Jacobian included (the cost)
  std::vector<std::complex<double>> floquet;  ///< multipliers, largest modulus first
  double floquet_max = 0.0;               ///< largest modulus
  SolverStats stats;
  std::string message;                    ///< why it did not converge (empty when it did)
  std::vector<std::string> warnings;      ///< e.g. a multiplier near or outside the unit circle
};

/// The periodic orbit of eq (its wave must be periodic after its ramp) with
/// the given tank (dof() >= 0, coupling_interval() == 0), started from roll
/// (phi0, phi_dot0) and the tank at rest at t = 0. The tank's check() is
/// called at every period boundary of the warm-up and at the orbit's extrema;
/// a TankModelError (the model's range left) propagates.
PeriodicOrbit find_periodic_orbit(const RollEquation& eq, TankModel& tank, const SolverSettings& solver,
                                  double phi0, double phi_dot0, const PeriodicOrbitSettings& s = {});

/// The same for any driver of the glue (TankCoupling.hpp) whose forcing has
/// period T from ramp_periods T on, e.g. the sloshing rig (ForcedRoll.hpp):
/// its state from driver.initial_state() at t = 0; `amplitude` is then max
/// |y_0| at the period's ends and (a ship: feedback()) its roll extrema.
/// With sample_orbit, it is called at the orbit's t0 + k T / samples, k = 0
/// .. samples - 1, with the state there (e.g. for the rig's moment).
PeriodicOrbit find_periodic_orbit(MotionDriver& driver, TankModel& tank, const SolverSettings& solver, double T,
                                  long ramp_periods, const PeriodicOrbitSettings& s,
                                  const std::function<void(double, const double*)>& sample_orbit = {},
                                  int samples = 0);

}  // namespace slosh
