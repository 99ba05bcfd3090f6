#include "apps/Commands.hpp"
#include "apps/OutputFolder.hpp"
#include "apps/ResultFiles.hpp"
#include "apps/Signals.hpp"
#include "apps/ResultTables.hpp"
#include "apps/Shard.hpp"
#include "shipdynamics/SweepRecord.hpp"

#include <chrono>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <optional>
#include <signal.h>

namespace slosh::app {

namespace {
const char* kHelp =
    "usage: slosh forced SCENE [--omega W1,W2,...] [--amplitude-deg A] [--periods N] [--shard K/N] [--out DIR]\n"
    "Rolls the scene's tank alone, theta = A sin(w t) (with the forced.ramp_periods\n"
    "sin^2 ramp), about its roll axis (G for a ship scene; the ship's hydrodynamic\n"
    "table plays no part), and reports the first harmonic of the liquid moment\n"
    "M1 = M_a sin(w t - eps), of the steady state (forced.protocol: steady, the\n"
    "default): for an ODE tank (multimodal) the tank's periodic orbit by shooting,\n"
    "for a sub-stepped tank (SPH, shallow water) extrapolated from the per-period\n"
    "harmonics after the ramp; with forced.protocol: study, and in the\n"
    "last_periods_* columns, over the last forced.analysis_periods periods.\n"
    "Writes DIR/forced.csv (omega, moment_amplitude [N m], phase_lag_deg in\n"
    "(-180, 180], moment_in_phase = M_a cos eps, moment_quadrature = M_a sin eps\n"
    "(> 0: the liquid damps the motion), periodic, ...) and DIR/forced.h5.\n"
    "Channels that the tank aggregates over its own steps (SPH wall-pressure\n"
    "sensors: <ch> = tank_sph_p_<wall>_<at>_peak and ..._impulse) get per-cycle\n"
    "statistics over every whole period from forced.statistics_from_period\n"
    "(default: the first after the ramp): columns <ch>_cycles, <ch>_mean and\n"
    "<ch>_std (sample std, n - 1) dimensionless (peak / P0, impulse / (P0 T),\n"
    "P0 = rho g d), <ch>_mean_<unit> dimensional, and for an impulse\n"
    "<ch>_wet_cycles (cycles in which the sensor was wetted).\n"
    "--shard K/N runs only frequencies i with i mod N = K-1 and writes DIR/forced.shard\n"
    "alone, for `slosh merge`; under mpirun or srun the frequencies run as an MPI\n"
    "task farm and rank 0 writes the files.\n";

// A unit as a column-name suffix: "Pa s" -> "Pa_s".
std::string unit_suffix(const std::string& unit) {
  std::string u;
  for (char c : unit) u += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return u;
}

// Per-cycle statistics columns of one aggregated channel (ForcedRoll.hpp).
std::vector<std::string> statistics_header(const Channel& c) {
  std::vector<std::string> h = {c.name + "_cycles"};
  if (c.kind == ChannelKind::IntegralSinceSample) h.push_back(c.name + "_wet_cycles");
  for (const char* s : {"_mean", "_std"}) h.push_back(c.name + s);
  h.push_back(c.name + "_mean_" + unit_suffix(c.unit));
  return h;
}

std::vector<std::string> statistics_row(const Channel& c, const CycleStatistics* st) {
  if (!st) return std::vector<std::string>(statistics_header(c).size(), num(std::nan("")));
  const MeanStd& m = c.reference > 0 ? st->dimensionless_stats : st->dimensional_stats;
  std::vector<std::string> r = {std::to_string(st->per_cycle.size())};
  if (c.kind == ChannelKind::IntegralSinceSample) r.push_back(std::to_string(st->wetted_cycles));
  r.push_back(num(m.mean));
  r.push_back(num(m.std));
  r.push_back(num(st->dimensional_stats.mean));
  return r;
}

const CycleStatistics* find_statistics(const ForcedRollResult& r, const std::string& name) {
  for (const CycleStatistics& s : r.cycle_stats)
    if (s.channel.name == name) return &s;
  return nullptr;
}

// forced.h5 and forced.csv as one result set; partial: as in SweepCommand.cpp.
void write_forced(const std::string& dir, const RollScene& sc, const ForcedRollSettings& fs,
                  const std::vector<ForcedRollResult>& results, const std::vector<double>& walls,
                  const std::string& partial) {
    std::vector<ForcedRow> rows;
    for (std::size_t i = 0; i < results.size(); ++i) rows.push_back({&results[i], fs.amplitude, walls[i]});
    CsvTable csv = csv_of(forced_table(), rows);
    // Per-cycle statistics columns, one block per aggregated channel (the
    // same tank, so the same channels, at every frequency; NaN after a failure).
    std::vector<Channel> aggregated;
    for (const Channel& c : results.front().history.channels)
      if (c.kind != ChannelKind::Instant) aggregated.push_back(c);
    for (const Channel& c : aggregated) {
      const auto h = statistics_header(c);
      csv.header.insert(csv.header.end(), h.begin(), h.end());
      for (std::size_t i = 0; i < results.size(); ++i) {
        const auto v = statistics_row(c, find_statistics(results[i], c.name));
        csv.rows[i].insert(csv.rows[i].end(), v.begin(), v.end());
      }
    }
    const std::string base = partial.empty() ? "forced" : "forced.partial";
    ResultSet set(dir, base, {base + ".h5", base + ".csv"});  // published together, with the manifest
    if (!partial.empty()) csv.comments.push_back("partial result: " + partial);
    for (const auto& r : results)
      for (const auto& s : r.warnings) csv.comments.push_back("warning: omega " + num(r.omega) + ": " + s);
    {
      H5Writer w(set.temp(base + ".h5"));
      w.attribute(w.root(), "partial", static_cast<long>(!partial.empty()));
      if (!partial.empty()) w.attribute(w.root(), "partial_reason", partial);
      w.attribute(w.root(), "scene_file", sc.file);
      w.attribute(w.root(), "scene", scene_yaml(sc));
      w.attribute(w.root(), "amplitude", fs.amplitude);
      w.attribute(w.root(), "periodic_tolerance", fs.periodic_tolerance);
      write_table(w, w.group(w.root(), "table"), forced_table(), rows);  // the forced.csv columns (without the sensor statistics)
      for (std::size_t i = 0; i < results.size(); ++i) {
        const ForcedRollResult& r = results[i];
        char name[32];
        std::snprintf(name, sizeof name, "omega_%02zu", i);
        const hid_t g = w.group(w.root(), name);
        w.attribute(g, "omega", r.omega);
        w.attribute(g, "moment_amplitude", r.harmonic.amplitude);
        w.attribute(g, "phase_lag", r.harmonic.phase_lag);
        w.attribute(g, "steady_method", std::string(steady_method_name(r.steady_method)));
        w.attribute(g, "steady_note", r.steady_note);
        w.attribute(g, "periodic", static_cast<long>(r.periodic));
        std::string warn;
        for (const auto& s : r.warnings) warn += s + "\n";
        w.attribute(g, "warnings", warn);
        w.attribute(g, "failure", r.failure);
        w.stats(g, r.stats);
        w.dataset(g, "per_period_moment_amplitude", r.per_period_amplitude, "N m");
        if (!r.cycle_stats.empty()) {
          // Per-cycle peaks and impulses, dimensional and dimensionless.
          const hid_t cs = w.group(g, "cycle_statistics");
          w.attribute(cs, "first_period", static_cast<long>(r.first_statistics_period));
          w.attribute(cs, "period", 2.0 * M_PI / r.omega);
          for (const CycleStatistics& st : r.cycle_stats) {
            const Channel& c = st.channel;
            w.dataset(cs, c.name, st.per_cycle, c.unit);
            if (c.reference > 0) {
              w.dataset(cs, c.name + "_dimensionless", st.dimensionless, "1");
              w.attribute(cs, c.name + "_reference", c.reference);
            }
            if (c.kind == ChannelKind::IntegralSinceSample) {
              w.attribute(cs, c.name + "_threshold", c.threshold);
              if (c.reference > 0) w.attribute(cs, c.name + "_threshold_fraction", c.threshold / c.reference);
              w.attribute(cs, c.name + "_wet_cycles", static_cast<long>(st.wetted_cycles));
            }
          }
        }
        w.history(g, r.history);
      }
      w.close();
    }
    csv.write_to(set.temp(base + ".csv"), dir + "/" + base + ".csv");
    set.note(partial.empty() ? "state complete" : "state partial: " + partial);
    set.publish();
    if (partial.empty())
      for (const char* f : {"forced.partial.manifest", "forced.partial.csv", "forced.partial.h5"})
        std::remove((dir + "/" + f).c_str());
}
}  // namespace

int cmd_forced(const Args& a) {
  if (a.help()) return std::fputs(kHelp, stdout), kOk;
  return guarded("forced", [&] {
    a.allow({"omega", "amplitude-deg", "periods", "out", "shard"});
    if (const auto s = a.get("shard")) ShardSpec::parse(*s);  // a bad --shard is refused before anything is read
    check_output_path(a.out_dir());  // a bad --out is refused before anything is read or computed
    RollScene sc = load(a.scene());
    ForcedRollSettings fs = sc.forced.value_or(ForcedRollSettings{});
    if (!sc.forced) {
      fs.solver = sc.solver;
      fs.analysis_periods = 3;
    }
    if (auto A = a.number("amplitude-deg", 1e-9, 45)) fs.amplitude = *A * M_PI / 180.0;
    if (auto p = a.number("periods", 1, 1e6)) fs.periods = static_cast<int>(*p);
    if (!(fs.amplitude > 0)) throw UsageError("no amplitude: give --amplitude-deg A or forced.amplitude_deg");
    if (fs.periods < fs.ramp_periods + fs.analysis_periods)
      throw UsageError("--periods must cover the ramp and the analysed periods");
    if (fs.statistics_from_period >= fs.periods)
      throw UsageError("--periods must exceed forced.statistics_from_period (" +
                       std::to_string(fs.statistics_from_period) + ")");
    const std::vector<double> omegas = a.numbers("omega").value_or(sc.forced_omegas);
    if (omegas.empty()) throw UsageError("no frequencies: give --omega W1,... or forced.omega");

    const std::string dir = a.out_dir();
    // Tasks: the frequencies, all here, a shard, the MPI farm or a merge (apps/Shard.hpp).
    TaskSplit split(a, "forced", omegas.size(), {"omega", "amplitude-deg", "periods"});
    const std::vector<std::string> texts = {scene_yaml(sc)};
    split.check_scenes(texts);
    const bool writes = split.writes_results();
    std::optional<OutputFolder> folder;  // checked, created and locked before computing
    if (writes || split.mode() == TaskSplit::Mode::Shard) folder.emplace(dir, "forced");
    InterruptGuard guard("forced");
    // Tank files (SPH snapshots): omega_NN/, published with the set (where this process writes the files).
    std::optional<ResultFolder> snapshots;
    if (writes) snapshots.emplace(dir, "forced_snapshots");
    std::vector<ForcedRollResult> results;
    std::vector<double> walls;
    std::mutex results_mutex;  // the signal handler reads the finished frequencies
    if (split.mode() == TaskSplit::Mode::Here)
      guard.on_interrupt([&](int sig) -> std::string {
        std::lock_guard<std::mutex> lock(results_mutex);
        if (results.empty()) return "no frequency had finished";
        const std::string why = std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") + " after " +
                                std::to_string(results.size()) + " of " + std::to_string(omegas.size()) + " frequencies";
        write_forced(dir, sc, fs, results, walls, why);
        return "the " + std::to_string(results.size()) + " finished frequencies are in " + dir +
               "/forced.partial.csv and .h5 (marked partial)";
      });
    // One frequency, with its tank in a fresh state.
    auto run_one = [&](std::size_t i) {
      ForcedRollSettings one = fs;
      one.omega = omegas[i];
      one.progress = progress_printer("slosh forced " + std::to_string(i + 1) + "/" + std::to_string(omegas.size()));
      auto tank = sc.tank.make();
      if (snapshots) {
        char sub[32];
        std::snprintf(sub, sizeof sub, "/omega_%02zu", i);
        tank->set_output_folder(snapshots->temp() + sub);
      }
      ForcedRun r;
      const auto t0 = std::chrono::steady_clock::now();
      r.result = run_forced_roll(*tank, one);
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return r;
    };
    auto report = [&](std::size_t i, const ForcedRollResult& r, double wall) {
      for (const auto& s : r.warnings) std::fprintf(stderr, "slosh forced: warning: omega %.4g rad/s: %s\n", r.omega, s.c_str());
      std::fprintf(stderr, "forced %zu/%zu: omega %.4g rad/s, M_a %.5g N m, eps %.4g deg (%s), periodic %d (%.2f s)\n",
                   i + 1, omegas.size(), r.omega, r.harmonic.amplitude, r.harmonic.phase_lag * 180 / M_PI,
                   steady_method_name(r.steady_method), r.periodic ? 1 : 0, wall);
    };
    if (split.mode() == TaskSplit::Mode::Here) {
      for (std::size_t i = 0; i < omegas.size(); ++i) {
        ForcedRun one = run_one(i);
        {
          std::lock_guard<std::mutex> lock(results_mutex);
          results.push_back(std::move(one.result));
          walls.push_back(one.wall_s);
        }
        report(i, results.back(), walls.back());
      }
    } else {
      results.resize(omegas.size());
      walls.resize(omegas.size());
      const std::vector<std::string> bytes = split.run(
          [&](std::size_t i) { return forced_bytes(run_one(i)); },
          [&](std::size_t i, const std::string& b) {
            ForcedRun one = forced_from_bytes(b, "forced task");
            results[i] = std::move(one.result);
            walls[i] = one.wall_s;
            report(i, results[i], walls[i]);
          },
          [&](std::size_t i) { return "omega " + num(omegas[i]) + " rad/s"; });
      if (split.mode() == TaskSplit::Mode::Shard) {
        split.write_record(dir, texts, bytes);
        return kOk;
      }
      if (!writes) return kOk;  // an MPI worker: rank 0 writes the files
    }
    guard.on_interrupt({});  // from here on a signal removes what is being written
    write_forced(dir, sc, fs, results, walls, "");
    if (snapshots) snapshots->publish();
    std::printf("wrote %s/forced.csv and %s/forced.h5\n", dir.c_str(), dir.c_str());
    int failed = 0;
    for (const auto& r : results)
      if (!r.failure.empty()) {
        ++failed;
        std::fprintf(stderr, "slosh forced: omega %.4g rad/s failed: %s\n", r.omega, r.failure.c_str());
      }
    return failed ? kSimulationFailed : kOk;
  });
}

}  // namespace slosh::app
