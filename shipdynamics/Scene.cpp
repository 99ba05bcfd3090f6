#include "shipdynamics/Scene.hpp"

#include "shipdynamics/PeriodicOrbit.hpp"
#include "shipdynamics/RollEquation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace slosh {

void check_tank_in_hull(const SceneSection& tank, const ShipSite& site, double bottom_z, double height) {
  if (!site.on_ship || !(site.deck_z > site.keel_z)) return;
  const double tol = 1e-9;
  if (bottom_z < site.keel_z - tol)
    tank.fail("bottom_z", "the tank bottom (" + std::to_string(bottom_z) + " m) lies below the keel (" +
                              std::to_string(site.keel_z) + " m above G)");
  if (bottom_z + height > site.deck_z + tol)
    tank.fail("height", "the tank roof (" + std::to_string(bottom_z + height) + " m above G) lies above the deck (" +
                            std::to_string(site.deck_z) + " m)");
}

TankModelType no_tank_type() {
  return {[](SceneSection& tank, const ShipSite&) -> std::shared_ptr<const TankParams> {
            tank.finish();
            return std::make_shared<const TankParams>();
          },
          [](const TankParams&) -> std::unique_ptr<TankModel> { return std::make_unique<NoTank>(); }};
}

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kMaxHistoryRows = 2e6;  // rows of one run's history

SolverSettings read_solver(SceneSection s) {
  SolverSettings o;  // defaults from SolverSettings
  o.method = parse_ode_method(
      s.choice("method", {"cvode_adams", "cvode_bdf", "arkode_verner8"}, ode_method_name(o.method)));
  o.rtol = s.number("rtol", o.rtol, Range{1e-14, 1e-2, false, false}, "");
  o.atol = s.number("atol", o.atol, Range{1e-16, 1e-2, false, false}, "rad, rad/s, m, m/s");
  o.max_step = s.number("max_step", o.max_step, Range::interval(), "s");
  s.finish();
  return o;
}

RollScene parse(SceneSection& root, const TankRegistry& tanks) {
  RollScene sc;
  sc.file = root.file();
  ShipSite site;
  if (root.has("ship")) {
    sc.ship_file = root.file_path("ship");
    sc.ship = std::make_shared<const Ship>(load_ship(sc.ship_file));
    site = sc.ship->site();
  } else {
    SceneSection env = root.optional_section("environment");
    site.on_ship = false;
    site.rho = env.number("density", 1000.0, Range::between(500.0, 2000.0), "kg/m^3");
    site.g = env.number("gravity", 9.81, Range::between(1.0, 20.0), "m/s^2");
    env.finish();
  }

  // Tank: its parameters are read and validated once, here (and recorded in
  // the resolved scene); every run builds a fresh tank from them.
  {
    std::vector<std::string> names;
    for (const auto& kv : tanks) names.push_back(kv.first);
    SceneSection t = root.optional_section("tank");
    sc.tank.model = t.choice("model", names, "none");
    const TankModelType& type = tanks.at(sc.tank.model);
    sc.tank.params = type.read(t, site);
    sc.tank.factory = type.make;
  }

  // Waves and the hydrodynamic coefficients.
  SceneSection waves = root.optional_section("waves");
  sc.steepness = waves.number("steepness", 0.0, Range::between(0.0, 0.2), "H/lambda");
  sc.ramp_periods = waves.integer("ramp_periods", 0, Range::between(0, 1000));
  if (waves.has("omega")) sc.run_omega = waves.number("omega", Range::frequency(), "rad/s");
  waves.finish();
  SceneSection hydro = root.optional_section("hydro");
  sc.allow_extrapolation = hydro.flag("allow_extrapolation", false);
  sc.radiation_given = hydro.has("radiation");
  sc.radiation_where = hydro.where("radiation");
  sc.cummins = hydro.choice("radiation", {"frozen", "cummins"}, "frozen") == "cummins";
  if (sc.cummins) {
    if (!sc.ship) hydro.fail("radiation", "the Cummins form needs a ship scene (a ship file with its hydro table)");
    try {
      sc.radiation = ship_radiation(*sc.ship);
    } catch (const std::exception& e) {
      hydro.fail("radiation", std::string("cannot fit the radiation memory: ") + e.what());
    }
  }
  hydro.finish();

  if (root.has("sweep")) {
    SceneSection sw = root.section("sweep");
    sc.sweep_omegas = sw.numbers("omega", Range::frequency(), "rad/s");
    sc.steady.periods = sw.integer("periods", 30, Range::between(1, 100000));
    sc.steady.analysis_periods = sw.integer("analysis_periods", 3, Range::between(1, sc.steady.periods));
    sc.steady.periodic_tolerance = sw.number("periodic_tolerance", 0.005, Range{0.0, 1.0, true, false}, "relative");
    sc.steady.early_stop = sw.flag("early_stop", false);
    sc.steady.protocol =
        sw.choice("protocol", {"steady", "study"}, "steady") == "study" ? SteadyProtocol::Study : SteadyProtocol::Steady;
    sc.jobs = sw.integer("jobs", 0, Range::between(0, 1024));
    sc.steady.min_periods = sw.integer("min_periods", std::min(10, sc.steady.periods),
                                       Range::between(sc.steady.analysis_periods, sc.steady.periods));
    sw.finish();
  }
  if (root.has("free_decay")) {
    SceneSection fd = root.section("free_decay");
    sc.decay_duration = fd.number("duration", Range::duration(), "s");
    if (fd.has("hydro_omega")) sc.decay_omega = fd.number("hydro_omega", Range::frequency(), "rad/s");
    fd.finish();
  }
  SceneSection init = root.optional_section("initial");
  sc.phi0 = init.number("roll_deg", 0.0, Range::between(-89.0, 89.0), "deg") * kDeg;
  sc.phi_dot0 = init.number("roll_rate_deg_s", 0.0, Range::between(-1e4, 1e4), "deg/s") * kDeg;
  init.finish();
  SceneSection out = root.optional_section("output");
  sc.samples_per_period = out.integer("samples_per_period", 64, Range::between(8, 100000));
  // The history a run keeps (every channel at every sample) is bounded, so that
  // a typo cannot ask for gigabytes of rows.
  if (static_cast<double>(sc.samples_per_period) * sc.steady.periods > kMaxHistoryRows)
    out.fail("samples_per_period", "at most " + std::to_string(static_cast<long>(kMaxHistoryRows)) +
                                       " history rows per run (samples_per_period x sweep.periods = " +
                                       std::to_string(static_cast<double>(sc.samples_per_period) * sc.steady.periods) + ")");
  if (sc.decay_duration > 0 && sc.ship) {
    const double w = sc.decay_omega ? *sc.decay_omega : natural_roll_frequency(*sc.ship);
    const double rows = sc.decay_duration * w / (2.0 * M_PI) * sc.samples_per_period;
    if (rows > kMaxHistoryRows)
      out.fail("samples_per_period", "at most " + std::to_string(static_cast<long>(kMaxHistoryRows)) +
                                         " history rows per run (free_decay.duration gives " + std::to_string(rows) + ")");
  }
  out.finish();
  sc.solver = read_solver(root.optional_section("solver"));
  SceneSection cpl = root.optional_section("coupling");
  sc.coupling_interval = cpl.number("interval", 0.0, Range::interval(), "s");
  sc.predictor = cpl.choice("predictor", {"constant", "linear"}, "linear") == "linear" ? LoadPredictor::Linear
                                                                                       : LoadPredictor::Constant;
  sc.coupling_iterations = cpl.integer("iterations", 1, Range::between(1, 50));
  sc.iteration_tolerance = cpl.number("iteration_tolerance", 1e-8, Range{0.0, 0.1, true, false}, "relative");
  cpl.finish();

  if (root.has("forced")) {
    SceneSection f = root.section("forced");
    ForcedRollSettings fs;
    fs.amplitude = f.number("amplitude_deg", Range{0.0, 45.0, true, false}, "deg") * kDeg;
    fs.periods = f.integer("periods", 12, Range::between(1, 100000));
    fs.ramp_periods = f.integer("ramp_periods", 0, Range::between(0, fs.periods - 1));
    fs.analysis_periods = f.integer("analysis_periods", std::min(3, fs.periods - fs.ramp_periods),
                                    Range::between(1, fs.periods - fs.ramp_periods));
    fs.statistics_from_period = f.integer("statistics_from_period", fs.ramp_periods, Range::between(0, fs.periods - 1));
    fs.samples_per_period = f.integer("samples_per_period", 128, Range::between(8, 100000));
    if (static_cast<double>(fs.samples_per_period) * fs.periods > kMaxHistoryRows)
      f.fail("samples_per_period", "at most " + std::to_string(static_cast<long>(kMaxHistoryRows)) +
                                       " history rows per run (samples_per_period x periods)");
    fs.periodic_tolerance = f.number("periodic_tolerance", 0.005, Range{0.0, 1.0, true, false}, "relative");
    fs.steady = f.choice("protocol", {"steady", "study"}, "steady") == "steady";
    fs.solver = sc.solver;
    if (f.has("omega") && f.has("period_ratios")) f.fail("period_ratios", "give either omega or period_ratios, not both");
    if (f.has("period_ratios")) {
      const double w1 = sc.tank.params->natural_frequency();
      if (!(w1 > 0)) f.fail("period_ratios", "needs a tank with a sloshing frequency (use omega)");
      for (double r : f.numbers("period_ratios", Range::between(0.01, 100.0), "T/T1")) sc.forced_omegas.push_back(w1 / r);
    } else if (f.has("omega")) {
      sc.forced_omegas = f.numbers("omega", Range::frequency(), "rad/s");
    }
    f.finish();
    sc.forced = fs;
  }
  if (root.has("seastate")) {
    SceneSection ss = root.section("seastate");
    SeaStateSettings st;
    const std::string kind = ss.choice("spectrum", {"jonswap", "pierson_moskowitz", "ittc"}, "jonswap");
    st.spectrum = kind == "jonswap" ? SpectrumKind::Jonswap
                  : kind == "ittc"  ? SpectrumKind::Ittc
                                    : SpectrumKind::PiersonMoskowitz;
    st.hs = ss.number("hs", Range::between(1e-6, 30.0), "m");
    st.tp = ss.number("tp", Range::between(0.05, 60.0), "s");
    if (st.spectrum == SpectrumKind::Jonswap) st.gamma = ss.number("gamma", 3.3, Range::between(1.0, 10.0), "-");
    st.duration = ss.number("duration", Range::duration(), "s");
    st.ramp_duration = ss.number("ramp_duration", 10.0 * st.tp, Range::between(0.0, 1e6), "s");
    st.sample_interval = ss.number("sample_interval", st.tp / 32.0, Range::interval(), "s");
    st.seeds = ss.integer("seeds", 1, Range::between(1, 10000));
    st.seed_base = static_cast<std::uint64_t>(ss.integer("seed_base", 1, Range::between(0, 2000000000)));
    st.components = ss.integer("components", 300, Range::between(1, 100000));
    st.jobs = ss.integer("jobs", 0, Range::between(0, 1024));
    if ((st.ramp_duration + st.duration) / st.sample_interval > kMaxHistoryRows)
      ss.fail("sample_interval", "at most " + std::to_string(static_cast<long>(kMaxHistoryRows)) +
                                     " history rows per seed ((ramp_duration + duration) / sample_interval)");
    ss.finish();
    sc.seastate = st;
  }
  // A design study's section belongs to `slosh design`, which reads it and
  // loads the scene without it; any other command refuses it by name.
  if (root.has("design")) root.fail("design", "a design study's section: run this scene with `slosh design`");
  root.finish();
  sc.resolved = root.resolved();
  return sc;
}

}  // namespace

RollScene load_scene(const std::string& path, const TankRegistry& tanks) {
  SceneSection root = SceneSection::load_file(path);
  return parse(root, tanks);
}

RollScene load_scene_string(const std::string& text, const std::string& file, const TankRegistry& tanks) {
  SceneSection root = SceneSection::load_string(text, file);
  return parse(root, tanks);
}

namespace {

RollRunResult integrate(const RollScene& sc, const RollEquation& eq, double t_end, double sample_dt,
                        CoupledSettings cs = {}) {
  std::unique_ptr<TankModel> tank = sc.tank.make();
  if (!sc.tank_output.empty()) tank->set_output_folder(sc.tank_output);
  cs.solver = sc.solver;
  cs.coupling_interval = sc.coupling_interval;
  cs.predictor = sc.predictor;
  cs.iterations = sc.coupling_iterations;
  cs.iteration_tolerance = sc.iteration_tolerance;
  cs.sample_interval = sample_dt;
  CoupledRoll sim(eq, *tank, cs);
  return sim.run(t_end, sc.phi0, sc.phi_dot0);
}

void require_ship(const RollScene& sc) {
  if (!sc.ship) throw SceneError(sc.file + ": key 'ship': this command needs a ship scene (a ship file to roll)");
}

}  // namespace

namespace {

/// The per-period amplitudes of every period after the ramp (oldest first).
std::vector<double> periods_after_ramp(const RollRunResult& run, double T, int ramp_periods) {
  const int n = static_cast<int>(std::floor(run.t_end / T + 1e-9)) - ramp_periods;
  if (n < 1) return {};
  return steady_amplitude(run, T, n, 1.0).per_period;
}

/// The steady state from the marching run alone (extrapolated where the fit
/// holds; then r.steady.periodic says whether the predicted remaining change
/// and the uncertainty are within the tolerance).
SteadyEstimate from_marching(WaveRunResult& r, double T, int ramp_periods, double tolerance, const std::string& why) {
  SteadyEstimate e;
  e.floquet_max = std::nan("");
  e.residual = std::nan("");
  const AmplitudeExtrapolation x = extrapolate_amplitude(periods_after_ramp(r.run, T, ramp_periods));
  if (x.good) r.steady.periodic = std::abs(x.remaining) + x.uncertainty <= tolerance * std::abs(x.amplitude);
  if (x.good) {
    e.method = SteadyMethod::Extrapolated;
    e.amplitude = x.amplitude;
    e.uncertainty = x.uncertainty;
    e.note = why + "extrapolated from the per-period amplitudes";
  } else {
    e.method = SteadyMethod::LastPeriods;
    e.amplitude = r.steady.amplitude;
    e.uncertainty = std::nan("");
    e.note = why + "last periods (no extrapolation: " + x.note + ")";
  }
  return e;
}

}  // namespace

RollEquation wave_equation(const RollScene& sc, const HydroCoefficients& coeff, const RegularWave& wave) {
  require_ship(sc);
  if (!sc.cummins) return RollEquation(*sc.ship, coeff, wave);
  std::shared_ptr<const RollExcitation> m;
  if (wave.steepness != 0.0)
    m = std::make_shared<const RegularWaveMoment>(
        RegularWave::moment_amplitude(sc.ship->displacement_weight() * sc.ship->GM, coeff.alpha0, wave.steepness),
        wave);
  return RollEquation(*sc.ship, sc.radiation, m, wave, coeff);
}

namespace {

/// The study's protocol over a run's last periods, and why the run ended.
void analyse_march(WaveRunResult& r, const SteadyStateSettings& st, double T) {
  r.periods_run = static_cast<int>(std::floor(r.run.t_end / T + 1e-9));
  r.steady = steady_amplitude(r.run, T, std::min(st.analysis_periods, r.periods_run), st.periodic_tolerance);
  char why[300];
  if (r.run.stopped_early && st.protocol == SteadyProtocol::Study)
    std::snprintf(why, sizeof why, "periodic after %d periods: last %d per-period amplitudes within %g", r.periods_run,
                  st.analysis_periods, st.periodic_tolerance);
  else if (r.run.stopped_early)
    std::snprintf(why, sizeof why, "stopped after %d periods: the fitted transient leaves less than %g to come",
                  r.periods_run, st.periodic_tolerance);
  else
    std::snprintf(why, sizeof why, "ran the full %d periods; %s", r.periods_run,
                  r.steady.periodic ? "periodic" : "not periodic within the tolerance");
  r.stop_reason = why;
}

void mark_failed(WaveRunResult& r, double T) {
  r.periods_run = static_cast<int>(std::floor(r.run.t_end / T + 1e-9));
  r.steady.amplitude = std::nan("");
  r.steady.spread = std::nan("");
  r.steady.periodic = false;
  r.steady_state.amplitude = r.steady_state.uncertainty = r.steady_state.floquet_max = r.steady_state.residual =
      std::nan("");
  r.steady_state.note = "failed";
  r.stop_reason = "failed at t = " + std::to_string(r.run.t_end) + " s: " + r.run.failure;
}

}  // namespace

namespace {

/// The periodic orbit by shooting (started after the ramp and ps.warmup_periods)
/// as the run's steady state; false, with why, where Newton does not converge.
bool shoot(WaveRunResult& r, const RollScene& sc, const RollEquation& eq, const PeriodicOrbitSettings& ps,
           PeriodicOrbit& o, std::string& failed) {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<TankModel> tank = sc.tank.make();
  try {
    o = find_periodic_orbit(eq, *tank, sc.solver, sc.phi0, sc.phi_dot0, ps);
    if (!o.converged) failed = o.message;
  } catch (const SimulationError& e) {
    failed = std::string("shooting failed: ") + e.what();
  }
  r.steady_state.orbit_periods = o.periods_integrated;
  r.steady_state.orbit_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!failed.empty()) return false;
  SteadyEstimate& e = r.steady_state;
  e.method = SteadyMethod::Shooting;
  e.amplitude = o.amplitude;
  // What the residual left leaves on the amplitude: the distance to the
  // orbit, residual / (1 - |mu|max), in integrator tolerances of phi.
  e.uncertainty = o.residual * (sc.solver.rtol * o.amplitude + sc.solver.atol) /
                  std::max(1e-3, 1.0 - std::min(o.floquet_max, 1.0));
  e.floquet_max = o.floquet_max;
  e.residual = o.residual;
  e.newton_iterations = o.iterations;
  e.note = "shooting";
  // The reported state is a periodic orbit that a march settles on: stable, not barely (floquet_warning).
  r.steady.periodic = o.floquet_max <= ps.floquet_warning;
  for (const std::string& w : o.warnings) r.run.warnings.push_back(w);
  return true;
}

/// The marching run's steady state where shooting did not converge.
void fall_back(WaveRunResult& r, const PeriodicOrbit& o, const std::string& failed, double T, int ramp_periods,
               double tolerance) {
  const long orbit_periods = r.steady_state.orbit_periods;
  const double orbit_wall = r.steady_state.orbit_wall_s;
  r.steady_state = from_marching(r, T, ramp_periods, tolerance, "shooting did not converge (" + failed + "): ");
  r.steady_state.floquet_max = o.floquet.empty() ? std::nan("") : o.floquet_max;
  r.steady_state.orbit_periods = orbit_periods;
  r.steady_state.orbit_wall_s = orbit_wall;
  r.run.warnings.push_back("omega " + std::to_string(r.omega) + " rad/s: " + r.steady_state.note);
}

}  // namespace

WaveRunResult run_wave(const RollScene& sc, double omega, const std::function<void(double, double)>& progress,
                       WaveRunExtent extent) {
  require_ship(sc);
  WaveRunResult r;
  r.omega = omega;
  r.coeff = sc.ship->hydro.at(omega, sc.allow_extrapolation);
  RegularWave wave{omega, sc.steepness, SinSquaredRamp{sc.ramp_periods * 2.0 * M_PI / omega}};
  const RollEquation eq = wave_equation(sc, r.coeff, wave);
  const double T = wave.period();
  const SteadyStateSettings& st = sc.steady;
  const bool study = st.protocol == SteadyProtocol::Study;
  CoupledSettings cs;
  cs.progress = progress;
  if (st.early_stop) {
    // Checked once per excitation period, from min_periods on.
    cs.check_every = sc.samples_per_period;
    cs.stop = [&](const RollRunResult& partial) {
      if (partial.t_end < st.min_periods * T * (1 - 1e-9)) return false;
      if (study) return steady_amplitude(partial, T, st.analysis_periods, st.periodic_tolerance).periodic;
      // Only when the transient's fit predicts less change to come than the tolerance.
      const AmplitudeExtrapolation x = extrapolate_amplitude(periods_after_ramp(partial, T, sc.ramp_periods));
      return x.good && std::abs(x.remaining) + x.uncertainty <= st.periodic_tolerance * std::abs(x.amplitude);
    };
  }
  const bool shooting = !study && st.shooting && sc.tank.make()->coupling_interval() <= 0.0;
  PeriodicOrbitSettings ps;
  ps.warmup_periods = std::max(st.warmup_periods, st.analysis_periods - sc.ramp_periods);
  PeriodicOrbit o;
  std::string failed;

  if (shooting && extent == WaveRunExtent::SteadyOnly) {
    // An ODE tank in a sweep (issue 14): march only the ramp and the warm-up
    // (the history, and the study's protocol over those periods), then shoot
    // from the state there; the full march is made only where Newton fails.
    const int marched = sc.ramp_periods + ps.warmup_periods;
    CoupledSettings short_march = cs;
    short_march.check_every = 0;
    short_march.stop = {};
    r.run = integrate(sc, eq, marched * T, T / sc.samples_per_period, short_march);
    if (!r.run.failure.empty()) {
      mark_failed(r, T);
      return r;
    }
    analyse_march(r, st, T);
    char why[200];
    std::snprintf(why, sizeof why, "marched the ramp and %d warm-up periods (%d in all), the shooting's start",
                  ps.warmup_periods, marched);
    r.stop_reason = why;
    if (!shoot(r, sc, eq, ps, o, failed)) {
      // Fall back to time marching: the full sweep.periods (early_stop as set).
      const SteadyEstimate orbit = r.steady_state;
      r.run = integrate(sc, eq, st.periods * T, T / sc.samples_per_period, cs);
      if (!r.run.failure.empty()) {
        mark_failed(r, T);
        return r;
      }
      analyse_march(r, st, T);
      r.steady_state = orbit;
      fall_back(r, o, failed, T, sc.ramp_periods, st.periodic_tolerance);
    }
  } else {
    r.run = integrate(sc, eq, st.periods * T, T / sc.samples_per_period, cs);
    if (!r.run.failure.empty()) {
      mark_failed(r, T);
      return r;
    }
    analyse_march(r, st, T);
    if (study) {
      r.steady_state.method = SteadyMethod::LastPeriods;
      r.steady_state.amplitude = r.steady.amplitude;
      r.steady_state.uncertainty = r.steady_state.floquet_max = r.steady_state.residual = std::nan("");
      r.steady_state.note = "last periods (sweep.protocol: study)";
    } else if (!shooting) {
      r.steady_state = from_marching(r, T, sc.ramp_periods, st.periodic_tolerance, "");
    } else if (!shoot(r, sc, eq, ps, o, failed)) {
      fall_back(r, o, failed, T, sc.ramp_periods, st.periodic_tolerance);
    }
  }
  r.stop_reason += "; steady state: " + r.steady_state.note;
  if (r.coeff.extrapolated)
    r.run.warnings.push_back("hydrodynamic coefficients extrapolated beyond the table at " + std::to_string(omega) +
                             " rad/s");
  return r;
}

DecayRunResult run_decay(const RollScene& sc) {
  require_ship(sc);
  if (!(sc.decay_duration > 0))
    throw SceneError(sc.file + ": key 'free_decay.duration': a calm-water run (waves.steepness 0) needs a duration");
  DecayRunResult r;
  r.omega_coefficients = sc.decay_omega ? *sc.decay_omega : natural_roll_frequency(*sc.ship);
  r.coeff = sc.ship->hydro.at(r.omega_coefficients, sc.allow_extrapolation);
  RegularWave calm{r.omega_coefficients, 0.0, {}};
  const RollEquation eq = wave_equation(sc, r.coeff, calm);
  r.run = integrate(sc, eq, sc.decay_duration, calm.period() / sc.samples_per_period);
  return r;
}

}  // namespace slosh
