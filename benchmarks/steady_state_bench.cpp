// The steady roll amplitude three ways against the converged value, per
// frequency (issue 14): the study's protocol (max |phi| over the last 3 of
// 30 periods), the steady protocol (sweep.protocol steady: for an ODE tank
// the march of the ramp and warm-up, then shooting from there; periods: the
// march's plus the shooting's one-period integrations), and
// marching with early stopping on the extrapolated amplitude
// (sweep.protocol steady, sweep.early_stop). The converged value is a long
// march (protocol study) of N periods with floquet_max^N below 1e-9, at most
// --max-periods. Prints a Markdown table: periods run, wall time and the
// amplitude error of each.
//
//   steady_state_bench SCENE [--max-periods N] [--omega W1,W2,...]
//   steady_state_bench SCENE --replay N [--omega W1,...]
//   steady_state_bench SCENE --warmup-scan [--omega W1,...]
//   steady_state_bench SCENE --sweep-timing [--omega W1,...]
//
// --replay (a sub-stepped tank, SPH): one march of N periods per frequency,
// replayed period by period: where the study's early stop (last 3 periods
// within the tolerance, from min_periods on) and the extrapolation's (fit
// good, predicted remaining change plus uncertainty within the tolerance)
// would have stopped, and what each reports there, against the last 3 of
// the N periods (an early-stopped run is this run's prefix, bit for bit).

#include "benchmarks/BenchOptions.hpp"
#include "multimodal/MultimodalScene.hpp"
#include "shipdynamics/PeriodicOrbit.hpp"
#include "shipdynamics/Scene.hpp"
#include "solver/SphScene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

using namespace slosh;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The run cut at n periods (what an early stop there would have kept).
RollRunResult prefix(const RollRunResult& run, double t_end) {
  RollRunResult p;
  p.history.declare(run.history.channels);
  const auto& t = run.history.columns[0];
  std::vector<double> row(run.history.channels.size());
  for (std::size_t i = 0; i < t.size() && t[i] <= t_end * (1 + 1e-12); ++i) {
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = run.history.columns[c][i];
    p.history.append(row);
  }
  for (const RollExtremum& e : run.extrema)
    if (e.t <= t_end) p.extrema.push_back(e);
  p.t_end = t_end;
  return p;
}

int replay(const RollScene& base, const std::vector<double>& omegas, int periods) {
  constexpr double deg = 180 / M_PI;
  const SteadyStateSettings& st = base.steady;
  std::printf("| omega | %d periods [deg] | 30 periods [deg] | error | study stop: period | [deg] | error | "
              "extrapolated stop: period | [deg] | +- [deg] | error | wall [s] for %d periods |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
              periods, periods);
  for (double w : omegas) {
    RollScene sc = base;
    sc.steady.protocol = SteadyProtocol::Study;
    sc.steady.early_stop = false;
    sc.steady.periods = periods;
    const auto t0 = std::chrono::steady_clock::now();
    const WaveRunResult r = run_wave(sc, w);
    const double wall = seconds_since(t0);
    if (!r.run.failure.empty()) {
      std::printf("| %.2f | failed: %s |\n", w, r.run.failure.c_str());
      continue;
    }
    const double T = 2 * M_PI / w, A = r.steady.amplitude;
    auto err = [&](double a) { return 100 * (a - A) / A; };
    const double a30 = steady_amplitude(prefix(r.run, 30 * T), T, st.analysis_periods, 1.0).amplitude;
    int n_study = 0, n_ex = 0;
    double a_study = std::nan(""), a_ex = std::nan(""), u_ex = std::nan("");
    for (int n = st.min_periods; n < periods && (!n_study || !n_ex); ++n) {
      const RollRunResult p = prefix(r.run, n * T);
      if (!n_study) {
        const SteadyAmplitude s = steady_amplitude(p, T, st.analysis_periods, st.periodic_tolerance);
        if (s.periodic) n_study = n, a_study = s.amplitude;
      }
      if (!n_ex) {
        const AmplitudeExtrapolation x =
            extrapolate_amplitude(steady_amplitude(p, T, n - base.ramp_periods, 1.0).per_period);
        if (x.good && std::abs(x.remaining) + x.uncertainty <= st.periodic_tolerance * std::abs(x.amplitude))
          n_ex = n, a_ex = x.amplitude, u_ex = x.uncertainty;
      }
    }
    std::printf("| %.2f | %.4f | %.4f | %+.2f %% | %d | %.4f | %+.2f %% | %d | %.4f | %.4f | %+.2f %% | %.0f |\n", w, A * deg,
                a30 * deg, err(a30), n_study, a_study * deg, err(a_study), n_ex, a_ex * deg, u_ex * deg, err(a_ex), wall);
    std::fflush(stdout);
  }
  return 0;
}

/// How many warm-up periods (after the ramp) start Newton well: for each
/// count, at every frequency, whether shooting converged, its Newton
/// iterations, its one-period integrations (warm-up included) and the
/// amplitude against the orbit started after 12 warm-up periods.
int warmup_scan(const RollScene& base, const std::vector<double>& omegas) {
  const int counts[] = {1, 2, 3, 4, 6, 8};
  std::vector<double> ref;
  for (double w : omegas) {
    const HydroCoefficients c = base.ship->hydro.at(w, base.allow_extrapolation);
    const RegularWave wave{w, base.steepness, SinSquaredRamp{base.ramp_periods * 2.0 * M_PI / w}};
    const RollEquation eq(*base.ship, c, wave);
    auto tank = base.tank.make();
    PeriodicOrbitSettings ps;
    ps.warmup_periods = 12;
    const PeriodicOrbit o = find_periodic_orbit(eq, *tank, base.solver, base.phi0, base.phi_dot0, ps);
    ref.push_back(o.converged ? o.amplitude : std::nan(""));
  }
  std::printf("| warm-up periods | converged | Newton iterations (max) | periods per frequency (mean) | max | wall [s] "
              "all frequencies | max amplitude difference to the 12-period start |\n|---|---|---|---|---|---|---|\n");
  for (int k : counts) {
    int conv = 0, it_max = 0;
    long per_sum = 0, per_max = 0;
    double dmax = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      const double w = omegas[i];
      const HydroCoefficients c = base.ship->hydro.at(w, base.allow_extrapolation);
      const RegularWave wave{w, base.steepness, SinSquaredRamp{base.ramp_periods * 2.0 * M_PI / w}};
      const RollEquation eq(*base.ship, c, wave);
      auto tank = base.tank.make();
      PeriodicOrbitSettings ps;
      ps.warmup_periods = k;
      const PeriodicOrbit o = find_periodic_orbit(eq, *tank, base.solver, base.phi0, base.phi_dot0, ps);
      conv += o.converged;
      it_max = std::max(it_max, o.iterations);
      per_sum += o.periods_integrated;
      per_max = std::max(per_max, o.periods_integrated);
      if (o.converged) dmax = std::max(dmax, std::abs(o.amplitude - ref[i]) / ref[i]);
    }
    std::printf("| %d | %d/%zu | %d | %.1f | %ld | %.3f | %.2e |\n", k, conv, omegas.size(), it_max,
                double(per_sum) / omegas.size(), per_max, seconds_since(t0), dmax);
    std::fflush(stdout);
  }
  return 0;
}

/// A sweep's wall time before and after issue 14's change, side by side in
/// one process: "before" is the path the sweep took at aa1ad64 (the march
/// of sweep.periods periods, then shooting from its own warm-up:
/// WaveRunExtent::Full), "after" the sweep's path now (WaveRunExtent::
/// SteadyOnly: the march of the ramp and warm-up, then shooting). Every
/// frequency on one thread, the two interleaved, 3 repetitions; medians.
int sweep_timing(const RollScene& base, const std::vector<double>& omegas) {
  std::vector<double> before, after;
  long periods_before = 0, periods_after = 0;
  RollScene old = base;
  old.steady.warmup_periods = 3;  // aa1ad64's shooting started after 3 warm-up periods
  double max_diff = 0;
  for (int rep = 0; rep < 3; ++rep)
    for (WaveRunExtent e : {WaveRunExtent::Full, WaveRunExtent::SteadyOnly}) {
      const auto t0 = std::chrono::steady_clock::now();
      long periods = 0;
      std::vector<double> amp;
      for (double w : omegas) {
        const WaveRunResult r = run_wave(e == WaveRunExtent::Full ? old : base, w, {}, e);
        periods += r.periods_run + r.steady_state.orbit_periods;
        amp.push_back(r.steady_state.amplitude);
      }
      const double wall = seconds_since(t0);
      (e == WaveRunExtent::Full ? before : after).push_back(wall);
      (e == WaveRunExtent::Full ? periods_before : periods_after) = periods;
      static std::vector<double> first;
      if (e == WaveRunExtent::Full) first = amp;
      else
        for (std::size_t i = 0; i < amp.size(); ++i) max_diff = std::max(max_diff, std::abs(amp[i] - first[i]) / first[i]);
    }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("| sweep path | wall [s] (3 runs) | median [s] | periods integrated (all %zu frequencies) |\n|---|---|---|---|\n",
              omegas.size());
  std::printf("| before (march %d periods + shooting) | %.3f, %.3f, %.3f | %.3f | %ld |\n", base.steady.periods,
              before[0], before[1], before[2], median(before), periods_before);
  std::printf("| after (ramp + warm-up march, shooting) | %.3f, %.3f, %.3f | %.3f | %ld |\n", after[0], after[1],
              after[2], median(after), periods_after);
  std::printf("\nafter / before: %.3f (medians); largest relative difference of roll_amplitude_deg: %.2e\n",
              median(after) / median(before), max_diff);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: steady_state_bench SCENE [--max-periods N | --replay N | --warmup-scan] [--omega W1,W2,...]\n");
    return 2;
  }
  int max_periods = 2000, replay_periods = 0;
  bool scan = false, timing = false;
  std::vector<double> omegas;
  try {
    for (int i = 2; i < argc; i += 2) {
      const std::string k = argv[i];
      if (k == "--warmup-scan" || k == "--sweep-timing") {
        (k == "--warmup-scan" ? scan : timing) = true, --i;
        continue;
      }
      const std::string v = bench::option_value(argc, argv, i);
      if (k == "--max-periods") max_periods = bench::option_integer(k, v);
      else if (k == "--replay") replay_periods = bench::option_integer(k, v);
      else if (k == "--omega") {
        std::stringstream ss(v);
        for (std::string w; std::getline(ss, w, ',');) omegas.push_back(bench::option_number(k, w));
      } else
        throw std::invalid_argument("unknown option " + k);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "steady_state_bench: %s\n", e.what());
    return 2;
  }
  const TankRegistry tanks = {
      {"none", no_tank_type()}, {"multimodal", multimodal_tank_type()}, {"sph", sph_tank_type()}};
  const RollScene base = load_scene(argv[1], tanks);
  if (omegas.empty()) omegas = base.sweep_omegas;
  if (replay_periods > 0) return replay(base, omegas, replay_periods);
  if (scan) return warmup_scan(base, omegas);
  if (timing) return sweep_timing(base, omegas);
  constexpr double deg = 180 / M_PI;
  std::printf("scene %s, solver rtol %g atol %g; errors against the converged value (a long march)\n\n", argv[1],
              base.solver.rtol, base.solver.atol);
  std::printf("| omega | converged [deg] | N long | 30 periods [deg] | error | wall [s] | steady protocol [deg] | error | "
              "periods | wall [s] | floquet_max | early stop, extrapolated [deg] | error | periods | wall [s] |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (double w : omegas) {
    // The study's protocol, 30 periods.
    RollScene study = base;
    study.steady.protocol = SteadyProtocol::Study;
    study.steady.periods = 30;
    study.steady.early_stop = false;
    auto t0 = std::chrono::steady_clock::now();
    const WaveRunResult s30 = run_wave(study, w);
    const double wall30 = seconds_since(t0);

    // The steady protocol (sweep.protocol steady): for an ODE tank the march
    // of the ramp and the warm-up, then shooting from there.
    RollScene steady = base;
    steady.steady.protocol = SteadyProtocol::Steady;
    steady.steady.early_stop = false;
    t0 = std::chrono::steady_clock::now();
    const WaveRunResult sw = run_wave(steady, w, {}, WaveRunExtent::SteadyOnly);  // what a sweep runs
    const double wall_shoot = seconds_since(t0);
    const SteadyEstimate& o = sw.steady_state;
    const long periods_steady = sw.periods_run + o.orbit_periods;
    std::fprintf(stderr, "omega %g: %s, %d Newton iterations, residual %.3g tolerances\n", w,
                 steady_method_name(o.method), o.newton_iterations, o.residual);

    // Marching with early stopping on the extrapolation (no shooting: study protocol off, sub-stepped path).
    RollScene ex = base;
    ex.steady.protocol = SteadyProtocol::Steady;
    ex.steady.early_stop = true;
    ex.steady.shooting = false;
    ex.steady.periods = 200;
    ex.steady.min_periods = 10;
    t0 = std::chrono::steady_clock::now();
    WaveRunResult rex = run_wave(ex, w);
    const double wall_ex = seconds_since(t0);
    const double T = 2 * M_PI / w;
    const std::vector<double> pp = steady_amplitude(rex.run, T, rex.periods_run - base.ramp_periods, 1.0).per_period;
    const AmplitudeExtrapolation x = extrapolate_amplitude(pp);

    // The converged value: a long march.
    RollScene lng = study;
    const double rho = o.method == SteadyMethod::Shooting ? o.floquet_max : 0.99;
    lng.steady.periods = std::min(max_periods, base.ramp_periods + 30 +
                                                   static_cast<int>(std::ceil(std::log(1e-9) / std::log(std::min(rho, 0.999)))));
    const WaveRunResult L = run_wave(lng, w);
    const double A = L.steady.amplitude;
    auto err = [&](double a) { return 100 * (a - A) / A; };
    std::printf("| %.2f | %.6f | %d | %.4f | %+.3f %% | %.3f | %.6f%s | %+.2e %% | %ld | %.3f | %.4f | %.4f%s | %+.3f %% | %d "
                "| %.3f |\n",
                w, A * deg, lng.steady.periods, s30.steady.amplitude * deg, err(s30.steady.amplitude), wall30,
                o.amplitude * deg, o.method == SteadyMethod::Shooting ? "" : " (nc)", err(o.amplitude), periods_steady, wall_shoot,
                o.floquet_max, x.amplitude * deg, x.good ? "" : " (no fit)", err(x.amplitude), rex.periods_run, wall_ex);
    std::fflush(stdout);
  }
  return 0;
}
