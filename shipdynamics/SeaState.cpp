#include "shipdynamics/SeaState.hpp"

#include "shipdynamics/Sweep.hpp"  // ThreadedTankParams, choose_split

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

namespace slosh {

ExcitationRao roll_excitation_rao(const Ship& ship) {
  if (ship.roll_excitation.size() != ship.hydro.omegas().size())
    throw SceneError(ship.hydro.source() + ": no roll excitation for an irregular sea");
  return tabulated_rao(ship.hydro.omegas(), ship.roll_excitation, RaoTail::Zero);
}

ExcitationRao linear_roll_rao(const Ship& ship, const CumminsRoll& radiation) {
  const ExcitationRao X = roll_excitation_rao(ship);
  const double C = ship.displacement_weight() * ship.GM, J = ship.roll_inertia, Bv = ship.viscous_damping;
  const CumminsRoll rad = radiation;
  return [X, C, J, Bv, rad](double w) {
    const std::complex<double> K = rad.memory.transfer(w);
    const double A = rad.A_inf + K.imag() / w, B = K.real() + Bv;
    return X(w) / std::complex<double>(C - (J + A) * w * w, B * w);
  };
}

namespace {


/// The largest power of two <= n / 4 (at least 8): Welch segments of a
/// quarter to an eighth of the record (7 to 15 averaged, half-overlapping),
/// fine enough in frequency for a lightly damped roll resonance.
int welch_segment(std::size_t n) {
  int L = 8;
  while (static_cast<std::size_t>(2 * L) <= n / 4) L *= 2;
  return L;
}

SeaStateSeed run_seed(const RollScene& sc, const SeaStateSettings& s, const SeaSpectrum& spectrum,
                      const ExcitationRao& X, const ExcitationRao& H, std::uint64_t seed) {
  const auto t0 = std::chrono::steady_clock::now();
  SeaStateSeed out;
  out.seed = seed;
  IrregularWaveSettings ws;
  ws.components = s.components;
  ws.seed = seed;
  ws.ramp_duration = s.ramp_duration;
  auto sea = std::make_shared<const IrregularWave>(spectrum, ws, X);
  out.linear_roll_variance = sea->response_variance(H);
  const RollEquation eq(*sc.ship, sc.radiation, std::make_shared<const SeaStateMoment>(sea));
  std::unique_ptr<TankModel> tank = sc.tank.make();
  CoupledSettings cs;
  cs.solver = sc.solver;
  cs.coupling_interval = sc.coupling_interval;
  cs.predictor = sc.predictor;
  cs.iterations = sc.coupling_iterations;
  cs.iteration_tolerance = sc.iteration_tolerance;
  cs.sample_interval = s.sample_interval;
  CoupledRoll sim(eq, *tank, cs);
  const RollRunResult run = sim.run(s.ramp_duration + s.duration, sc.phi0, sc.phi_dot0);
  if (!run.failure.empty())
    throw SolverError("seed " + std::to_string(seed) + ": failed at t = " + std::to_string(run.t_end) + " s: " +
                      run.failure);
  const auto& t = run.history.column("t");
  const auto& phi = run.history.column("phi");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < s.ramp_duration - 1e-9 * s.duration) continue;
    out.time.push_back(t[i]);
    out.roll.push_back(phi[i]);
    out.elevation.push_back(sea->elevation(t[i]));
  }
  out.roll_stats = record_statistics(out.roll);
  out.wave_stats = record_statistics(out.elevation);
  const int L = welch_segment(out.roll.size());
  out.roll_spectrum = welch(out.roll, s.sample_interval, L);
  out.wave_spectrum = welch(out.elevation, s.sample_interval, L);
  out.solver = run.stats;
  out.warnings = run.warnings;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace

SeaStatePlan plan_seastate(const RollScene& given, const SeaStateSettings& settings) {
  if (!given.ship) throw SceneError(given.file + ": key 'ship': a sea state needs a ship scene");
  // Always the Cummins form: frozen coefficients mean nothing in an irregular sea.
  if (given.radiation_given && !given.cummins)
    throw SceneError(given.radiation_where +
                     ": a sea state needs the Cummins form (frozen coefficients hold at one frequency only); "
                     "set it to cummins or remove the key");
  RollScene sc = given;
  if (!sc.radiation) {
    sc.radiation = ship_radiation(*sc.ship);
    sc.cummins = true;
  }
  SeaStateSettings s = settings;
  if (!(s.hs > 0) || !(s.tp > 0)) throw SceneError(sc.file + ": a sea state needs seastate.hs and seastate.tp (> 0)");
  if (!(s.duration > 0)) throw SceneError(sc.file + ": a sea state needs seastate.duration (> 0 s)");
  if (s.ramp_duration <= 0) s.ramp_duration = 10.0 * s.tp;
  if (s.sample_interval <= 0) s.sample_interval = s.tp / 32.0;
  if (s.duration / s.sample_interval < 64)
    throw SceneError(sc.file + ": seastate.duration holds fewer than 64 samples of the record");
  SeaSpectrum spectrum(s.spectrum, s.hs, s.tp, s.gamma);
  const ExcitationRao X = roll_excitation_rao(*sc.ship);

  SeaStateResult r;
  r.settings = s;
  const auto band = spectrum.band(IrregularWaveSettings{}.band_fraction);
  r.band_low = band.first;
  r.band_high = band.second;
  const double lo = std::max(band.first, sc.ship->hydro.omega_min()), hi = std::min(band.second, sc.ship->hydro.omega_max());
  r.table_share = hi > lo ? spectrum.band_fraction(lo, hi) / spectrum.band_fraction(band.first, band.second) : 0.0;
  if (r.table_share < 0.99) {
    char m[300];
    std::snprintf(m, sizeof m,
                  "%.1f %% of the wave variance lies outside the excitation table [%g, %g] rad/s, where the sea "
                  "excites no roll",
                  100 * (1 - r.table_share), sc.ship->hydro.omega_min(), sc.ship->hydro.omega_max());
    r.warnings.push_back(m);
  }
  for (int k = 0; k <= 400; ++k) {
    const double w = band.first + (band.second - band.first) * k / 400.0;
    r.spectrum_omega.push_back(w);
    r.spectrum_density.push_back(spectrum.density(w));
  }
  const ExcitationRao H = linear_roll_rao(*sc.ship, *sc.radiation);
  const double var = response_variance(spectrum, H, band.first, band.second);
  r.predicted_roll_std = std::sqrt(var);
  r.roll_variance_error_gaussian = sample_variance_error(spectrum, H, band.first, band.second, s.duration);
  r.roll_variance_error_synthesis =
      synthesis_variance_error(spectrum, H, band.first, band.second, s.components, s.duration);
  return SeaStatePlan{std::move(sc), s, spectrum, X, H, std::move(r)};
}

SeaStateSeed run_seastate_seed(const SeaStatePlan& p, int i) {
  return run_seed(p.scene, p.settings, p.spectrum, p.X, p.H, p.settings.seed_base + static_cast<std::uint64_t>(i));
}

std::vector<SeaStateSeed> run_seastate_seeds(const SeaStatePlan& p, const std::vector<int>& which,
                                             const std::function<void(int, int)>& progress) {
  // The seeds at once, each in its own slot.
  const int n = static_cast<int>(which.size());
  std::vector<SeaStateSeed> out(n);
  RollScene sc = p.scene;
  const auto* threaded = dynamic_cast<const ThreadedTankParams*>(sc.tank.params.get());
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int asked = p.settings.jobs > 0 ? p.settings.jobs : cores;
  const ParallelSplit split = threaded ? choose_split(n, asked, threaded->threads(), cores, true)
                                       : ParallelSplit{std::max(1, std::min(asked, n)), 1, false};
  if (threaded && split.threads != threaded->threads()) sc.tank.params = threaded->with_threads(split.threads);
  std::atomic<int> next{0}, done{0};
  std::mutex m;
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      const int j = next++;
      if (j >= n) return;
      {
        std::lock_guard<std::mutex> g(m);
        if (error) return;
      }
      try {
        out[j] = run_seed(sc, p.settings, p.spectrum, p.X, p.H,
                          p.settings.seed_base + static_cast<std::uint64_t>(which[j]));
      } catch (...) {
        std::lock_guard<std::mutex> g(m);
        if (!error) error = std::current_exception();
        return;
      }
      std::lock_guard<std::mutex> g(m);
      ++done;
      if (progress) progress(done, n);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < split.jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  return out;
}

SeaStateResult finish_seastate(const SeaStatePlan& p, std::vector<SeaStateSeed> seeds) {
  SeaStateResult r = p.head;
  r.seeds = std::move(seeds);
  std::vector<double> sd, sig, mx, ws;
  for (const SeaStateSeed& x : r.seeds) {
    sd.push_back(x.roll_stats.std);
    sig.push_back(x.roll_stats.significant);
    mx.push_back(x.roll_stats.max_abs);
    ws.push_back(x.wave_stats.std);
    for (const std::string& w : x.warnings) r.warnings.push_back("seed " + std::to_string(x.seed) + ": " + w);
  }
  r.roll_std = seed_spread(sd);
  r.roll_significant = seed_spread(sig);
  r.roll_max = seed_spread(mx);
  r.wave_std = seed_spread(ws);
  return r;
}

SeaStateResult run_seastate(const RollScene& scene, const SeaStateSettings& settings,
                            const std::function<void(int, int)>& progress) {
  const SeaStatePlan p = plan_seastate(scene, settings);
  std::vector<int> all(p.settings.seeds);
  for (int i = 0; i < p.settings.seeds; ++i) all[i] = i;
  return finish_seastate(p, run_seastate_seeds(p, all, progress));
}

}  // namespace slosh
