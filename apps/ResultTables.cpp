#include "apps/ResultTables.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slosh::app {

namespace {
constexpr double kDeg = 180.0 / M_PI;
double flag(bool b) { return b ? 1.0 : 0.0; }

// The run's out-of-band density repairs or exclusions of an SPH tank: the
// last (largest) value of its cumulative channel tank_sph_repairs or
// tank_sph_excluded (docs/sph.md "Out-of-band densities"); 0 for a tank
// without that channel.
double sph_count(const History& h, const char* channel) {
  double n = 0.0;
  for (std::size_t c = 0; c < h.channels.size(); ++c)
    if (h.channels[c].name == channel)
      for (double v : h.columns[c])
        if (std::isfinite(v)) n = std::max(n, v);
  return n;
}
// What sweep.csv and forced.csv say of those two counts.
constexpr const char* kRepairsMeaning =
    "SPH tank: particle densities repaired back into the band (`sph.out_of_band: repair`) up to the run's last "
    "sample; 0 for other tanks";
constexpr const char* kExcludedMeaning =
    "SPH tank: particles removed from the liquid for a density out of the band (`sph.out_of_band: exclude`) up to "
    "the run's last sample; 0 for other tanks";
}  // namespace

const Table<SweepPoint>& sweep_table() {
  using P = SweepPoint;
  static const Table<P> t = {
      {"omega", "rad/s", "wave frequency", [](const P& p) { return p.result.omega; }},
      {"roll_amplitude_deg", "deg",
       "steady roll amplitude by `steady_method`: max abs(phi) over the periodic orbit, the extrapolated "
       "amplitude, or (`sweep.protocol: study`) `last_periods_amplitude_deg`",
       [](const P& p) { return p.result.steady_state.amplitude * kDeg; }},
      {"periodic", "0/1",
       "1 when the reported amplitude is of a periodic response: shooting, a converged orbit whose largest Floquet "
       "multiplier is at most 0.99; extrapolated, a fit whose remaining change and uncertainty are within "
       "`sweep.periodic_tolerance`; last periods, when the per-period amplitudes of the last "
       "`sweep.analysis_periods` periods run agree within it",
       [](const P& p) { return flag(p.result.steady.periodic); }, true},
      {"steady_method", "code",
       "how `roll_amplitude_deg` was found: 1 shooting (periodic orbit, ODE tanks), 2 extrapolated from the "
       "per-period amplitudes, 0 last periods (the study's protocol, or no fit held)",
       [](const P& p) { return double(static_cast<int>(p.result.steady_state.method)); }, true},
      {"steady_uncertainty_deg", "deg",
       "error estimate of `roll_amplitude_deg`: shooting, what the period-map residual leaves; extrapolated, the "
       "fit's; NaN for last periods",
       [](const P& p) { return p.result.steady_state.uncertainty * kDeg; }},
      {"floquet_max", "",
       "largest modulus of the orbit's Floquet multipliers (per-period decay of the slowest transient; >= 1 "
       "unstable); NaN without shooting",
       [](const P& p) { return p.result.steady_state.floquet_max; }},
      {"last_periods_amplitude_deg", "deg",
       "the study's protocol applied to the periods run (`periods_run`): max abs(phi) over the last "
       "`sweep.analysis_periods` of them; the study's 30-period figure where 30 periods were marched (`sweep.protocol: "
       "study`, sub-stepped tanks), but with shooting only the ramp and warm-up before Newton's start, a measure of "
       "the transient still left there",
       [](const P& p) { return p.result.steady.amplitude * kDeg; }},
      {"orbit_periods", "", "shooting: one-period integrations it took (warm-up and Jacobians included); 0 otherwise",
       [](const P& p) { return double(p.result.steady_state.orbit_periods); }, true},
      {"orbit_residual", "", "shooting: max abs(P(y) - y) on the orbit, in integrator tolerances; NaN otherwise",
       [](const P& p) { return p.result.steady_state.residual; }},
      {"period_spread", "", "relative spread (max - min) / max of those last per-period amplitudes",
       [](const P& p) { return p.result.steady.spread; }},
      {"periods_run", "", "excitation periods marched (with shooting: the ramp and warm-up; `orbit_periods` come on top)",
       [](const P& p) { return double(p.result.periods_run); }, true},
      {"stopped_early", "0/1", "1 when `sweep.early_stop` ended the run before `sweep.periods`",
       [](const P& p) { return flag(p.result.run.stopped_early); }, true},
      {"failed", "0/1", "1 when the run failed (the amplitude is then NaN; the reason is on stderr and in sweep.h5)",
       [](const P& p) { return flag(!p.result.run.failure.empty()); }, true},
      {"A44", "kg m^2", "added roll inertia at this frequency", [](const P& p) { return p.result.coeff.A44; }},
      {"B44", "N m s", "linear (radiation) roll damping at this frequency", [](const P& p) { return p.result.coeff.B44; }},
      {"alpha0", "", "effective wave slope coefficient at this frequency", [](const P& p) { return p.result.coeff.alpha0; }},
      {"hydro_extrapolated", "0/1", "1 when the frequency lies outside the hydrodynamic table",
       [](const P& p) { return flag(p.result.coeff.extrapolated); }, true},
      {"steps", "", "integrator steps", [](const P& p) { return double(p.result.run.stats.steps); }, true},
      {"rhs_evals", "", "right-hand-side evaluations", [](const P& p) { return double(p.result.run.stats.rhs_evals); },
       true},
      {"error_test_failures", "", "integrator steps rejected by the error test",
       [](const P& p) { return double(p.result.run.stats.error_test_failures); }, true},
      {"coupling_passes", "", "advances of a sub-stepped tank, repeated passes of iterated intervals included",
       [](const P& p) { return double(p.result.run.coupling_passes); }, true},
      {"sph_repairs", "", kRepairsMeaning,
       [](const P& p) { return sph_count(p.result.run.history, "tank_sph_repairs"); }, true},
      {"sph_excluded", "", kExcludedMeaning,
       [](const P& p) { return sph_count(p.result.run.history, "tank_sph_excluded"); }, true},
      {"wall_s", "s", "wall time of this frequency", [](const P& p) { return p.wall_s; }},
  };
  return t;
}

const Table<ForcedRow>& forced_table() {
  using R = ForcedRow;
  static const Table<R> t = {
      {"omega", "rad/s", "roll frequency of the rig", [](const R& r) { return r.result->omega; }},
      {"moment_amplitude", "N m",
       "M_a of the first harmonic M1 = M_a sin(w t - eps) of the liquid moment, by `steady_method`: over the "
       "tank's periodic orbit, extrapolated, or (`forced.protocol: study`) `last_periods_moment_amplitude`",
       [](const R& r) { return r.result->harmonic.amplitude; }},
      {"phase_lag_deg", "deg", "eps, in (-180, 180]", [](const R& r) { return r.result->harmonic.phase_lag * kDeg; }},
      {"moment_in_phase", "N m", "M_a cos eps", [](const R& r) { return r.result->harmonic.in_phase; }},
      {"moment_quadrature", "N m", "M_a sin eps (> 0: the liquid damps the motion)",
       [](const R& r) { return r.result->harmonic.quadrature; }},
      {"periodic", "0/1", "1 when the per-period M_a of the analysed periods agree within `forced.periodic_tolerance`",
       [](const R& r) { return flag(r.result->periodic); }, true},
      {"steady_method", "code",
       "how the harmonic was found: 1 shooting (periodic orbit, ODE tanks), 2 extrapolated from the per-period "
       "harmonics after the ramp (sub-stepped tanks), 0 last periods (the study's protocol, or no fit held)",
       [](const R& r) { return double(static_cast<int>(r.result->steady_method)); }, true},
      {"moment_amplitude_uncertainty", "N m",
       "error estimate of `moment_amplitude`: shooting, what the period-map residual leaves; extrapolated, the fit's; "
       "NaN for last periods",
       [](const R& r) { return r.result->amplitude_uncertainty; }},
      {"phase_lag_uncertainty_deg", "deg", "the same for `phase_lag_deg`",
       [](const R& r) { return r.result->phase_uncertainty * kDeg; }},
      {"floquet_max", "", "largest modulus of the orbit's Floquet multipliers (shooting); NaN otherwise",
       [](const R& r) { return r.result->floquet_max; }},
      {"last_periods_moment_amplitude", "N m", "M_a over the last `forced.analysis_periods` periods run (the study's protocol)",
       [](const R& r) { return r.result->last_periods.amplitude; }},
      {"last_periods_phase_lag_deg", "deg", "eps over those periods",
       [](const R& r) { return r.result->last_periods.phase_lag * kDeg; }},
      {"orbit_periods", "", "shooting: one-period integrations it took (warm-up and Jacobians included); 0 otherwise",
       [](const R& r) { return double(r.result->orbit_periods); }, true},
      {"period_spread", "", "relative spread of those per-period M_a",
       [](const R& r) {
         const auto& v = r.result->per_period_amplitude;
         if (v.empty()) return std::nan("");
         const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
         return *hi > 0 ? (*hi - *lo) / *hi : 0.0;
       }},
      {"amplitude_deg", "deg", "prescribed roll amplitude", [](const R& r) { return r.amplitude * kDeg; }},
      {"failed", "0/1", "1 when the run failed (NaN harmonic; the reason is on stderr and in forced.h5)",
       [](const R& r) { return flag(!r.result->failure.empty()); }, true},
      {"steps", "", "integrator steps (ODE tanks)", [](const R& r) { return double(r.result->stats.steps); }, true},
      {"rhs_evals", "", "right-hand-side evaluations (ODE tanks)",
       [](const R& r) { return double(r.result->stats.rhs_evals); }, true},
      {"sph_repairs", "", kRepairsMeaning,
       [](const R& r) { return sph_count(r.result->history, "tank_sph_repairs"); }, true},
      {"sph_excluded", "", kExcludedMeaning,
       [](const R& r) { return sph_count(r.result->history, "tank_sph_excluded"); }, true},
      {"wall_s", "s", "wall time of this frequency", [](const R& r) { return r.wall_s; }},
  };
  return t;
}

Table<CompareRow> compare_table(const std::vector<std::string>& labels) {
  using R = CompareRow;
  // The same steady amplitude as sweep.csv's roll_amplitude_deg.
  static const auto amplitude = sweep_table().at(1).value;
  auto at = [](const R& r, std::size_t s) -> const SweepPoint& { return (*r.all)[s][r.i]; };
  Table<R> t = {{"omega", "rad/s", "wave frequency", [at](const R& r) { return at(r, 0).result.omega; }}};
  for (std::size_t s = 0; s < labels.size(); ++s) {
    const std::string& l = labels[s];
    t.push_back({l + "_roll_amplitude_deg", "deg", "the `roll_amplitude_deg` of scene " + l + "'s sweep.csv",
                 [at, s](const R& r) { return amplitude(at(r, s)); }});
    t.push_back({l + "_periodic", "0/1", "its `periodic`",
                 [at, s](const R& r) { return flag(at(r, s).result.steady.periodic); }, true});
    if (s > 0)
      t.push_back({l + "_reduction", "", "roll reduction against the first scene, 1 - roll / roll of " + labels[0],
                   [at, s](const R& r) { return 1.0 - amplitude(at(r, s)) / amplitude(at(r, 0)); }});
  }
  return t;
}

double pooled_roll_std(const SeaStateResult& r) {
  double v = 0.0;
  for (const SeaStateSeed& s : r.seeds) v += s.roll_stats.std * s.roll_stats.std;
  return std::sqrt(v / std::max<std::size_t>(1, r.seeds.size()));
}

namespace {
double pooled_wave_std(const SeaStateResult& r) {
  double v = 0.0;
  for (const SeaStateSeed& s : r.seeds) v += s.wave_stats.std * s.wave_stats.std;
  return std::sqrt(v / std::max<std::size_t>(1, r.seeds.size()));
}
double largest_roll(const SeaStateResult& r) {
  double m = 0.0;
  for (const SeaStateSeed& s : r.seeds) m = std::max(m, s.roll_stats.max_abs);
  return m;
}
}  // namespace

const Table<SeaStateRow>& seastate_table() {
  using R = SeaStateRow;
  auto seed = [](const R& r) -> const SeaStateSeed& { return r.result->seeds[r.index]; };
  static const Table<R> t = {
      {"seed", "", "the realisation's seed (`all`: every seed together)",
       [seed](const R& r) { return r.index < 0 ? std::nan("") : static_cast<double>(seed(r).seed); }, true},
      {"roll_std_deg", "deg", "standard deviation of roll over the record (`all`: sqrt of the mean variance)",
       [seed](const R& r) { return kDeg * (r.index < 0 ? pooled_roll_std(*r.result) : seed(r).roll_stats.std); }},
      {"roll_significant_deg", "deg", "significant roll, 4 roll_std_deg",
       [seed](const R& r) { return 4 * kDeg * (r.index < 0 ? pooled_roll_std(*r.result) : seed(r).roll_stats.std); }},
      {"roll_max_deg", "deg", "largest abs(roll) over the record (`all`: over every record)",
       [seed](const R& r) { return kDeg * (r.index < 0 ? largest_roll(*r.result) : seed(r).roll_stats.max_abs); }},
      {"wave_std_m", "m", "standard deviation of the wave elevation at the ship (Hs / 4 for a long record)",
       [seed](const R& r) { return r.index < 0 ? pooled_wave_std(*r.result) : seed(r).wave_stats.std; }},
  };
  return t;
}

const Table<SeaStateCompareRow>& seastate_compare_table() {
  using R = SeaStateCompareRow;
  static const Table<R> t = {
      {"scene", "", "the scene's position on the command line (0: the first, the reference; labels in the comment line)",
       [](const R& r) { return static_cast<double>(r.index); }, true},
      {"roll_std_deg", "deg", "pooled roll standard deviation of every seed (seastate.csv's `all` row)",
       [](const R& r) { return kDeg * pooled_roll_std(*r.result); }},
      {"roll_std_ci_low_deg", "deg", "95 % confidence interval of the mean per-seed roll std, low end",
       [](const R& r) { return kDeg * r.result->roll_std.ci_low; }},
      {"roll_std_ci_high_deg", "deg", "its high end",
       [](const R& r) { return kDeg * r.result->roll_std.ci_high; }},
      {"rms_reduction", "", "RMS roll reduction against the first scene, 1 - roll_std / roll_std of the first",
       [](const R& r) { return 1.0 - pooled_roll_std(*r.result) / pooled_roll_std(*r.first); }},
  };
  return t;
}

std::vector<std::string> table_names() {
  return {"sweep.csv", "forced.csv", "compare.csv", "seastate.csv", "seastate_compare.csv"};
}

std::string table_markdown(const std::string& name) {
  if (name == "sweep.csv") return markdown_of(sweep_table());
  if (name == "forced.csv") return markdown_of(forced_table());
  if (name == "compare.csv") return markdown_of(compare_table({"FIRST", "OTHER"}));
  if (name == "seastate.csv") return markdown_of(seastate_table());
  if (name == "seastate_compare.csv") return markdown_of(seastate_compare_table());
  throw std::invalid_argument("no result table '" + name + "'");
}

}  // namespace slosh::app

#include "apps/Commands.hpp"

#include <cstdio>

namespace slosh::app {

int cmd_columns(const Args& a) {
  if (a.help()) {
    std::puts("usage: slosh columns TABLE   (TABLE: sweep.csv, forced.csv, compare.csv, seastate.csv or seastate_compare.csv)\n"
              "Prints the columns of a result table, with units and meaning, as the\n"
              "markdown table that README.md shows.");
    return kOk;
  }
  return guarded("columns", [&] {
    a.allow({});
    const std::vector<std::string> names = table_names();
    if (std::find(names.begin(), names.end(), a.scene()) == names.end())
      throw UsageError("unknown table '" + a.scene() + "' (expected sweep.csv, forced.csv, compare.csv, seastate.csv or seastate_compare.csv)");
    std::fputs(table_markdown(a.scene()).c_str(), stdout);
    return kOk;
  });
}

}  // namespace slosh::app
