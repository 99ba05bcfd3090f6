#pragma once
// Scenes (YAML): a ship scene for `run` and `sweep`, and a rig scene for
// `forced` (a ship scene also works there: its roll axis is G). Every key is
// documented in README.md ("Scene format"). The ship side never knows the
// concrete tanks: a TankRegistry (TankRegistry.hpp), filled by the
// application, reads their parameters and builds them by the scene's
// `tank.model` name.

#include "shipdynamics/CoupledRoll.hpp"
#include "shipdynamics/ForcedRoll.hpp"
#include "shipdynamics/OdeSolver.hpp"
#include "shipdynamics/SceneSection.hpp"
#include "shipdynamics/SeaStateSettings.hpp"
#include "shipdynamics/Ship.hpp"
#include "shipdynamics/SteadyState.hpp"
#include "shipdynamics/TankModel.hpp"
#include "shipdynamics/TankRegistry.hpp"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace slosh {

/// A tank recipe: the model's validated parameters and its factory, so that
/// every run gets a fresh tank in its initial state (thread-safe: no YAML kept).
struct TankSpec {
  std::string model = "none";
  std::shared_ptr<const TankParams> params;
  std::function<std::unique_ptr<TankModel>(const TankParams&)> factory;
  std::unique_ptr<TankModel> make() const { return factory(*params); }
};

/// What a wave run reports as the steady amplitude (sweep.protocol).
enum class SteadyProtocol {
  Steady,  ///< the periodic orbit (shooting, ODE tanks) or the extrapolated amplitude (sub-stepped tanks)
  Study,   ///< the study's protocol: max |phi| over the last analysis_periods of the run
};

/// Settings of the steady-state analysis (sweep protocol).
struct SteadyStateSettings {
  SteadyProtocol protocol = SteadyProtocol::Steady;
  int periods = 30;               ///< simulated excitation periods per frequency (the most, with early_stop)
  /// Stop early: protocol study, once the last analysis_periods repeat within
  /// the tolerance; protocol steady, once the extrapolation's predicted
  /// remaining change plus its uncertainty is within the tolerance.
  bool early_stop = false;
  int min_periods = 10;           ///< never stop before this many periods
  int analysis_periods = 3;       ///< last periods for the amplitude and the periodic test
  double periodic_tolerance = 0.005;
  /// Protocol steady, ODE tanks: find the periodic orbit by shooting (false:
  /// march and extrapolate, as for a sub-stepped tank; benchmarks and tests).
  bool shooting = true;
  /// Periods marched after the ramp before the first Newton step (at least
  /// analysis_periods in all): the fewest that start Newton well on the
  /// ballast and case-1 barges (benchmarks/results/steady_state_warmup.txt).
  int warmup_periods = 4;
};

struct RollScene {
  std::string file;
  std::string ship_file;
  std::shared_ptr<const Ship> ship;
  TankSpec tank;
  double steepness = 0.0;           ///< s_w; 0 = calm water (free decay)
  int ramp_periods = 0;
  std::optional<double> run_omega;  ///< waves.omega, for `run`
  std::vector<double> sweep_omegas;
  SteadyStateSettings steady;
  int jobs = 0;                     ///< sweep.jobs: frequencies run at once; 0 = one per core
  int samples_per_period = 64;
  bool allow_extrapolation = false;
  /// hydro.radiation: frozen (A44, B44 at the run's frequency; the default)
  /// or cummins (A44_inf and the radiation memory; docs/roll-model.md).
  bool cummins = false;
  std::shared_ptr<const CumminsRoll> radiation;  ///< the memory fit, with cummins
  bool radiation_given = false;  ///< the scene names hydro.radiation
  std::string radiation_where;   ///< FILE:LINE: key 'hydro.radiation', for messages
  std::optional<SeaStateSettings> seastate;  ///< the `seastate:` section, if any (slosh seastate)
  double decay_duration = 0.0;         ///< s, free decay only
  std::optional<double> decay_omega;   ///< coefficients' frequency for free decay; unset = natural
  double phi0 = 0.0, phi_dot0 = 0.0;   ///< rad, rad/s
  SolverSettings solver;
  double coupling_interval = 0.0;      ///< s, 0 = the tank's own
  LoadPredictor predictor = LoadPredictor::Linear;  ///< coupling.predictor
  int coupling_iterations = 1;         ///< coupling.iterations: passes per interval of a sub-stepped tank (1: staggered)
  double iteration_tolerance = 1e-8;   ///< coupling.iteration_tolerance, relative
  std::optional<ForcedRollSettings> forced;  ///< the `forced:` section, if any
  std::vector<double> forced_omegas;         ///< from forced.omega or forced.period_ratios
  YAML::Node resolved;                       ///< every value used, defaults included
  /// Where tanks write files of their own (SPH snapshots): a sweep gives
  /// each frequency FOLDER/omega_NN (NN its index), a single run FOLDER;
  /// empty: where the scene says. Set by the application, not by the scene.
  std::string tank_output;
};

/// Loads a scene file; throws SceneError naming the file, key and expectation.
RollScene load_scene(const std::string& path, const TankRegistry& tanks);
RollScene load_scene_string(const std::string& text, const std::string& file, const TankRegistry& tanks);

/// The result of one frequency of a wave run.
struct WaveRunResult {
  double omega = 0.0;
  HydroCoefficients coeff;
  RollRunResult run;
  SteadyAmplitude steady;        ///< the study's protocol over the run (last analysis_periods periods)
  SteadyEstimate steady_state;   ///< what the run reports as its steady amplitude (sweep.protocol)
  int periods_run = 0;        ///< excitation periods simulated
  std::string stop_reason;    ///< why the run ended where it did
};

/// How much of a wave run to make.
enum class WaveRunExtent {
  Full,        ///< the march of scene.steady.periods periods (`slosh run`), and the steady state besides
  SteadyOnly,  ///< only what the steady state needs (sweeps: sweep, compare, design)
};

/// One wave run at w (with the tank the scene names) and its steady state.
/// Protocol study: the march of scene.steady.periods periods (early_stop as
/// set) and its last periods. Protocol steady, sub-stepped tank: that march
/// and its extrapolated amplitude (extrapolate_amplitude; the last periods
/// where the fit does not hold). Protocol steady, ODE tank: the periodic
/// orbit by shooting (PeriodicOrbit.hpp), started after the ramp and
/// warmup_periods; with extent Full beside the full march, with SteadyOnly
/// after a march of the ramp and warm-up only (its history and `steady`,
/// the study's protocol over those periods), the full march being made only
/// where Newton does not converge (then its extrapolation). progress(t,
/// t_end), if given, is called at every history sample of the marching run.
WaveRunResult run_wave(const RollScene& scene, double omega,
                       const std::function<void(double, double)>& progress = {},
                       WaveRunExtent extent = WaveRunExtent::Full);

/// One free-decay run (steepness 0) over scene.decay_duration.
struct DecayRunResult {
  double omega_coefficients = 0.0;
  HydroCoefficients coeff;
  RollRunResult run;
};
DecayRunResult run_decay(const RollScene& scene);

/// The roll equation of a regular-wave run at w in the scene's radiation form.
RollEquation wave_equation(const RollScene& scene, const HydroCoefficients& coeff, const RegularWave& wave);

}  // namespace slosh
