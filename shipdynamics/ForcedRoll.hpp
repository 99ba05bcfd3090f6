#pragma once
// The sloshing rig: a tank rolled alone with a prescribed motion
//   theta(t) = theta_a D(t) sin(w t)
// about its roll axis (the ship's G for a ship scene), D the sin^2 ramp, and
// the first harmonic of the liquid moment over the last whole periods
// (docs/forced-rig.md section 2):  M1(t) = M_a sin(w t - eps),
//   in-phase  M_a cos(eps) = (2/tau) int M sin(w t) dt,
//   quadrature M_a sin(eps) = -(2/tau) int M cos(w t) dt  (> 0: the liquid damps).
// The projections use the rectangle rule on whole periods sampled uniformly,
// exact for every harmonic below half the sampling rate.
// An ODE tank is integrated with SUNDIALS (mass q'' = force - coupling theta'');
// a sub-stepped tank is advanced from sample to sample (the glue, TankCoupling.hpp). Channels that a tank
// aggregates over its own steps (ChannelKind) get per-cycle statistics over
// whole periods; the samples t = i T/n contain every period boundary.

#include "shipdynamics/History.hpp"
#include "shipdynamics/CycleStatistics.hpp"
#include "shipdynamics/OdeSolver.hpp"
#include "shipdynamics/Ramp.hpp"
#include "shipdynamics/SteadyState.hpp"
#include "shipdynamics/TankModel.hpp"

#include <functional>
#include <vector>

namespace slosh {

struct ForcedRollSettings {
  double amplitude = 0.0;       ///< theta_a, rad
  double omega = 0.0;           ///< rad/s
  int periods = 12;             ///< simulated excitation periods
  int ramp_periods = 0;         ///< sin^2 ramp length in periods (0 = impulsive start)
  int analysis_periods = 3;     ///< last whole periods analysed
  /// First period (0-based) of the per-cycle statistics of aggregated
  /// channels (sensor peaks and impulses); every whole period from it to the
  /// end is a cycle. -1: the first period after the ramp.
  int statistics_from_period = -1;
  int samples_per_period = 128;
  double periodic_tolerance = 0.005;  ///< relative, per-period first-harmonic amplitudes
  /// true (forced.protocol: steady): the reported harmonic is the steady
  /// state's (shooting for an ODE tank, extrapolated for a sub-stepped one);
  /// false (study): the last analysis_periods'.
  bool steady = true;
  SolverSettings solver;
  std::function<void(double, double)> progress;  ///< (t, t_end) at every sample, if set
};

struct FirstHarmonic {
  double amplitude = 0.0;   ///< M_a, N m
  double phase_lag = 0.0;   ///< eps, rad, in (-pi, pi]
  double in_phase = 0.0;    ///< M_a cos eps, N m
  double quadrature = 0.0;  ///< M_a sin eps, N m
};

/// First harmonic of uniformly sampled m(t) over [t0, t0 + k T) (samples
/// t0 + i dt, i < k T/dt, whole periods).
FirstHarmonic first_harmonic(const std::vector<double>& t, const std::vector<double>& m, double omega,
                             double t0, double t1);

struct ForcedRollResult {
  double omega = 0.0;
  /// The reported first harmonic, by steady_method: of the tank's periodic
  /// orbit (shooting), extrapolated from the per-period harmonics, or the last
  /// analysis periods' (= last_periods).
  FirstHarmonic harmonic;
  FirstHarmonic last_periods;  ///< over the last analysis_periods of the march (the study's protocol)
  SteadyMethod steady_method = SteadyMethod::LastPeriods;
  double amplitude_uncertainty = 0.0;  ///< N m, error estimate of harmonic.amplitude; NaN for last periods
  double phase_uncertainty = 0.0;      ///< rad, of harmonic.phase_lag; NaN for last periods
  double floquet_max = 0.0;            ///< shooting: largest Floquet multiplier modulus; NaN otherwise
  long orbit_periods = 0;              ///< shooting: one-period integrations it took
  std::string steady_note;             ///< the method, and a fall-back's reason
  std::vector<double> per_period_amplitude;  ///< N m, M_a of each analysed period
  bool periodic = false;
  History history;  ///< t, theta, theta_dot, theta_ddot, moment, tank channels
  /// One entry per MaxSinceSample / IntegralSinceSample channel of the history
  /// (in channel order), over the periods statistics_from_period .. periods-1;
  /// empty after a failure.
  std::vector<CycleStatistics> cycle_stats;
  int first_statistics_period = 0;  ///< the period the statistics start at
  SolverStats stats;
  std::vector<std::string> warnings;
  std::string failure;  ///< empty, or why the run ended early (history kept up to there)
};

/// The prescribed motion at t.
RollMotion forced_motion(const ForcedRollSettings& s, double t);

/// The march of s.periods periods (history, per-cycle statistics, the last
/// periods' harmonic) and, with s.steady, the steady harmonic: an ODE tank's
/// periodic orbit by shooting (PeriodicOrbit.hpp, started after the ramp and
/// 4 periods; the moment sampled over the orbit), a sub-stepped tank's
/// per-period amplitudes and phase lags after the ramp extrapolated
/// (extrapolate_amplitude); the last periods where neither holds (said in
/// steady_note; a shooting that did not converge also in warnings).
ForcedRollResult run_forced_roll(TankModel& tank, const ForcedRollSettings& s);

}  // namespace slosh
