// slosh seastate: roll in an irregular sea, per seed and over the seeds
// (README "Roll in irregular seas"; physics in shipdynamics/SeaState.hpp).

#include "apps/OutputFolder.hpp"
#include "apps/ResultTables.hpp"
#include "apps/SeaStateOutput.hpp"
#include "apps/Shard.hpp"
#include "apps/Signals.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace slosh::app {

namespace {
const char* kHelp =
    "usage: slosh seastate SCENE [--hs H] [--tp T] [--gamma G] [--duration S] [--seeds N] [--jobs J]\n"
    "                      [--shard K/N] [--out DIR]\n"
    "Rolls the scene's ship (and its tank) in a long-crested irregular sea: the\n"
    "scene's seastate section (spectrum jonswap | pierson_moskowitz | ittc, hs,\n"
    "tp, gamma, duration, seeds, ...), the options overriding it. Always the\n"
    "Cummins form of the roll equation (hydro.radiation: frozen is refused).\n"
    "Each of the N seeds is one realisation, run through a ramp and then over\n"
    "the record of S seconds; seeds run on J threads (0 = one per core).\n"
    "Writes DIR/seastate.csv (one row per seed: seed, roll_std_deg,\n"
    "roll_significant_deg, roll_max_deg, wave_std_m; then the row seed = all;\n"
    "slosh columns seastate.csv) and DIR/seastate.h5 (the roll record of every\n"
    "seed, the Welch roll spectrum, the wave spectrum, the confidence interval\n"
    "over seeds). Plot with tools/plot_seastate.py OUT.png DIR/seastate.h5.\n"
    "Across machines: --shard K/N runs only the seeds i (from 0) with i mod N =\n"
    "K-1 (on J threads) and writes DIR/seastate.shard alone; `slosh merge DIR1\n"
    "... --out DIR` joins the N shards into the seastate.csv and seastate.h5 of\n"
    "one run. Under mpirun or srun the seeds run as an MPI task farm and rank 0\n"
    "writes the files. Either way the numbers are those of a single run, bit\n"
    "for bit (but each seed's measured wall_s).\n";
}  // namespace

SeaStateSettings seastate_settings(const Args& a, const RollScene& sc) {
  SeaStateSettings s = sc.seastate.value_or(SeaStateSettings{});
  const bool had = sc.seastate.has_value();
  if (auto v = a.number("hs", 1e-6, 30)) s.hs = *v;
  if (auto v = a.number("tp", 0.05, 60)) {
    if (had && sc.seastate->ramp_duration == s.ramp_duration && s.ramp_duration == 10.0 * sc.seastate->tp)
      s.ramp_duration = 10.0 * *v;  // the default ramp follows the period
    if (had && s.sample_interval == sc.seastate->tp / 32.0) s.sample_interval = *v / 32.0;
    s.tp = *v;
  }
  if (auto v = a.number("gamma", 1, 10)) {
    if (s.spectrum != SpectrumKind::Jonswap) throw UsageError("--gamma applies to the jonswap spectrum only");
    s.gamma = *v;
  }
  if (auto v = a.number("duration", 1e-3, 1e6)) s.duration = *v;
  if (auto v = a.number("seeds", 1, 10000)) s.seeds = static_cast<int>(*v);
  if (auto v = a.number("jobs", 0, 1024)) s.jobs = static_cast<int>(*v);
  if (!(s.hs > 0)) throw UsageError("no wave height: give --hs or seastate.hs in the scene");
  if (!(s.tp > 0)) throw UsageError("no peak period: give --tp or seastate.tp in the scene");
  if (!(s.duration > 0)) throw UsageError("no record duration: give --duration or seastate.duration in the scene");
  if (!had) {
    s.ramp_duration = 0.0;  // the defaults (10 Tp, Tp / 32)
    s.sample_interval = 0.0;
  }
  return s;
}

void write_seastate_csv(const std::string& csv_path, const std::string& name, const SeaStateResult& r) {
  std::vector<SeaStateRow> rows;
  for (std::size_t i = 0; i < r.seeds.size(); ++i) rows.push_back({&r, static_cast<int>(i)});
  rows.push_back({&r, -1});
  CsvTable csv = csv_of(seastate_table(), rows);
  csv.rows.back().front() = "all";
  char c[400];
  std::snprintf(c, sizeof c,
                "%s Hs %g m, Tp %g s, gamma %g; record %g s after a %g s ramp, %d components, %zu seeds from %llu",
                spectrum_kind_name(r.settings.spectrum), r.settings.hs, r.settings.tp, r.settings.gamma,
                r.settings.duration, r.settings.ramp_duration, r.settings.components, r.seeds.size(),
                static_cast<unsigned long long>(r.settings.seed_base));
  csv.comments.push_back(c);
  for (const std::string& w : r.warnings) csv.comments.push_back("warning: " + w);
  csv.write_to(csv_path, name);
}

void write_seastate_h5(const std::string& h5_path, const RollScene& sc, const SeaStateResult& r) {
  constexpr double kDeg = 180.0 / M_PI;
  H5Writer w(h5_path);
  const hid_t root = w.root();
  w.attribute(root, "scene_file", sc.file);
  w.attribute(root, "scene", scene_yaml(sc));
  w.attribute(root, "radiation", std::string("cummins"));
  w.attribute(root, "spectrum", std::string(spectrum_kind_name(r.settings.spectrum)));
  w.attribute(root, "hs", r.settings.hs);
  w.attribute(root, "tp", r.settings.tp);
  w.attribute(root, "gamma", r.settings.gamma);
  w.attribute(root, "duration", r.settings.duration);
  w.attribute(root, "ramp_duration", r.settings.ramp_duration);
  w.attribute(root, "sample_interval", r.settings.sample_interval);
  w.attribute(root, "components", static_cast<long>(r.settings.components));
  w.attribute(root, "seed_base", static_cast<long>(r.settings.seed_base));
  w.attribute(root, "band_low", r.band_low);
  w.attribute(root, "band_high", r.band_high);
  w.attribute(root, "table_share", r.table_share);
  w.attribute(root, "predicted_ballast_roll_std_deg", kDeg * r.predicted_roll_std);
  w.attribute(root, "predicted_ballast_roll_variance_error_synthesis_deg2", kDeg * kDeg * r.roll_variance_error_synthesis);
  w.attribute(root, "predicted_ballast_roll_variance_error_gaussian_deg2", kDeg * kDeg * r.roll_variance_error_gaussian);
  std::string warn;
  for (const auto& s : r.warnings) warn += s + "\n";
  w.attribute(root, "warnings", warn);
  // Statistics over the seeds: mean, std, 95 % Student-t interval of the mean.
  const hid_t st = w.group(root, "statistics");
  auto spread = [&](const char* name, const SeedSpread& s, double scale, const char* unit) {
    const hid_t g = w.group(st, name);
    w.attribute(g, "unit", std::string(unit));
    w.attribute(g, "count", static_cast<long>(s.count));
    w.attribute(g, "mean", scale * s.mean);
    w.attribute(g, "std", scale * s.std);
    w.attribute(g, "ci_low", scale * s.ci_low);
    w.attribute(g, "ci_high", scale * s.ci_high);
    w.attribute(g, "confidence", s.confidence);
  };
  spread("roll_std", r.roll_std, kDeg, "deg");
  spread("roll_significant", r.roll_significant, kDeg, "deg");
  spread("roll_max", r.roll_max, kDeg, "deg");
  spread("wave_std", r.wave_std, 1.0, "m");
  w.attribute(st, "roll_std_pooled_deg", kDeg * pooled_roll_std(r));
  // The target wave spectrum and the seeds' mean Welch spectra.
  const hid_t ws = w.group(root, "wave_spectrum");
  w.dataset(ws, "omega", r.spectrum_omega, "rad/s");
  w.dataset(ws, "density", r.spectrum_density, "m^2 s/rad", "the target spectrum S(w)");
  if (!r.seeds.empty()) {
    const std::size_t k = r.seeds[0].roll_spectrum.omega.size();
    std::vector<double> roll(k, 0.0), wave(k, 0.0);
    for (const SeaStateSeed& s : r.seeds)
      for (std::size_t i = 0; i < k; ++i) {
        roll[i] += s.roll_spectrum.density[i] / r.seeds.size();
        wave[i] += s.wave_spectrum.density[i] / r.seeds.size();
      }
    w.dataset(ws, "welch_omega", r.seeds[0].wave_spectrum.omega, "rad/s");
    w.dataset(ws, "welch_density", wave, "m^2 s/rad", "Welch spectrum of the elevation, mean over the seeds");
    const hid_t rs = w.group(root, "roll_spectrum");
    w.dataset(rs, "omega", r.seeds[0].roll_spectrum.omega, "rad/s");
    w.dataset(rs, "density", roll, "rad^2 s/rad", "Welch spectrum of roll, mean over the seeds");
  }
  std::vector<SeaStateRow> rows;
  for (std::size_t i = 0; i < r.seeds.size(); ++i) rows.push_back({&r, static_cast<int>(i)});
  write_table(w, w.group(root, "table"), seastate_table(), rows);
  for (std::size_t i = 0; i < r.seeds.size(); ++i) {
    const SeaStateSeed& s = r.seeds[i];
    char name[32];
    std::snprintf(name, sizeof name, "seed_%03zu", i);
    const hid_t g = w.group(root, name);
    w.attribute(g, "seed", static_cast<long>(s.seed));
    w.attribute(g, "roll_std_deg", kDeg * s.roll_stats.std);
    w.attribute(g, "roll_max_deg", kDeg * s.roll_stats.max_abs);
    w.attribute(g, "wave_std_m", s.wave_stats.std);
    w.attribute(g, "wall_s", s.wall_s);
    w.stats(g, s.solver);
    w.dataset(g, "t", s.time, "s");
    w.dataset(g, "phi", s.roll, "rad");
    w.dataset(g, "elevation", s.elevation, "m", "incident wave elevation at the ship");
    w.dataset(g, "roll_spectrum", s.roll_spectrum.density, "rad^2 s/rad", "Welch spectrum of this record");
  }
  w.close();
}

int cmd_seastate(const Args& a) {
  if (a.help()) return std::fputs(kHelp, stdout), kOk;
  return guarded("seastate", [&] {
    a.allow({"hs", "tp", "gamma", "duration", "seeds", "jobs", "out", "shard"});
    if (const auto v = a.get("shard")) ShardSpec::parse(*v);  // a bad --shard is refused before anything is read
    check_output_path(a.out_dir());
    const RollScene sc = load(a.scene());
    const SeaStateSettings s = seastate_settings(a, sc);
    const std::string dir = a.out_dir();
    // The seeds: all here, a shard, the MPI farm or a merge (apps/Shard.hpp); options that change the numbers recorded.
    TaskSplit split(a, "seastate", static_cast<std::size_t>(s.seeds), {"hs", "tp", "gamma", "duration", "seeds"});
    const std::vector<std::string> texts = {scene_yaml(sc)};
    split.check_scenes(texts);
    const std::vector<SeaStatePlan> plans = {plan_seastate(sc, s)};
    std::optional<OutputFolder> folder;  // checked, created and locked before computing
    if (split.writes_results() || split.mode() == TaskSplit::Mode::Shard) folder.emplace(dir, "seastate");
    const InterruptGuard guard("seastate");
    std::optional<std::vector<SeaStateResult>> results = run_seastate_tasks(split, plans, {sc.file}, texts, dir);
    if (!results) return kOk;  // a shard (its record written) or an MPI worker
    const SeaStateResult& r = results->front();
    ResultSet set(dir, "seastate", {"seastate.h5", "seastate.csv"});
    write_seastate_h5(set.temp("seastate.h5"), sc, r);
    write_seastate_csv(set.temp("seastate.csv"), dir + "/seastate.csv", r);
    set.note("state complete");
    set.publish();
    for (const std::string& w : r.warnings) std::fprintf(stderr, "slosh seastate: warning: %s\n", w.c_str());
    double largest = 0.0;
    for (const SeaStateSeed& x : r.seeds) largest = std::max(largest, x.roll_stats.max_abs);
    std::printf("roll std %.4g deg (95 %% interval of the seed mean %.4g-%.4g), significant %.4g deg, largest %.4g deg, "
                "wave std %.4g m, %zu seeds\n",
                pooled_roll_std(r) * 180 / M_PI, r.roll_std.ci_low * 180 / M_PI, r.roll_std.ci_high * 180 / M_PI,
                4 * pooled_roll_std(r) * 180 / M_PI, largest * 180 / M_PI, r.wave_std.mean, r.seeds.size());
    return kOk;
  });
}

}  // namespace slosh::app
