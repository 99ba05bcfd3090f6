#include "apps/Commands.hpp"
#include "apps/OutputFolder.hpp"
#include "apps/ResultFiles.hpp"
#include "apps/ResultTables.hpp"
#include "apps/Shard.hpp"
#include "apps/Signals.hpp"
#include "shipdynamics/Sweep.hpp"

#include <thread>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <optional>
#include <signal.h>

namespace slosh::app {

namespace {
const char* kHelp =
    "usage: slosh sweep SCENE [--omega W1,W2,...] [--periods N] [--jobs J] [--out DIR]\n"
    "For each wave frequency (--omega, else sweep.omega) reports the steady roll\n"
    "amplitude (sweep.protocol: steady, the default): for an ODE tank (ballast,\n"
    "multimodal) the periodic orbit by shooting, started after the ramp and 4\n"
    "periods (only those are marched; the full N periods only where Newton does\n"
    "not converge); for a sub-stepped tank (SPH, shallow water) N periods\n"
    "(--periods, else sweep.periods, default 30) and the amplitude extrapolated\n"
    "from the per-period amplitudes. sweep.protocol: study reports max |phi| over\n"
    "the last sweep.analysis_periods (3) of N periods instead. `periodic` is 1\n"
    "when the per-period amplitudes of the last 3 periods run agree within\n"
    "sweep.periodic_tolerance (0.5 %). With sweep.early_stop a march stops once\n"
    "its amplitude is known (never before sweep.min_periods). Frequencies run on J\n"
    "threads (--jobs, else sweep.jobs, 0 = one per core); results do not depend on J.\n"
    "Writes DIR/sweep.csv (omega [rad/s], roll_amplitude_deg, periodic, ...; the\n"
    "columns: slosh columns sweep.csv) and DIR/sweep.h5 (every time series, and\n"
    "the same table under table/). DIR defaults to ./out.\n"
    "--shard K/N runs only frequencies i with i mod N = K-1 and adds DIR/sweep.shard\n"
    "for `slosh merge`; under mpirun or srun the frequencies run as an MPI task farm\n"
    "and rank 0 writes the files (README: Running a sweep on a cluster).\n";

// Writes sweep.h5 and sweep.csv as one result set (ResultSet): into a
// temporary folder, then published h5 first, csv last, with sweep.manifest.
// partial: empty for the whole sweep; else why it is partial, and the set is
// sweep.partial.{h5,csv,manifest} instead, beside the previous result.
void write_sweep(const std::string& dir, const RollScene& sc, const std::vector<SweepPoint>& points,
                 const std::string& partial) {
  const std::string base = partial.empty() ? "sweep" : "sweep.partial";
  ResultSet set(dir, base, {base + ".h5", base + ".csv"});
  CsvTable csv = csv_of(sweep_table(), points);
  if (!partial.empty()) csv.comments.push_back("partial result: " + partial);
  for (const SweepPoint& p : points)
    for (const auto& s : p.result.run.warnings) csv.comments.push_back("warning: omega " + num(p.result.omega) + ": " + s);
  {
    H5Writer w(set.temp(base + ".h5"));
    w.attribute(w.root(), "scene_file", sc.file);
    w.attribute(w.root(), "scene", scene_yaml(sc));
    w.attribute(w.root(), "partial", static_cast<long>(!partial.empty()));
    if (!partial.empty()) w.attribute(w.root(), "partial_reason", partial);
    w.attribute(w.root(), "periodic_tolerance", sc.steady.periodic_tolerance);
    w.attribute(w.root(), "analysis_periods", static_cast<long>(sc.steady.analysis_periods));
    w.attribute(w.root(), "periods", static_cast<long>(sc.steady.periods));
    w.attribute(w.root(), "early_stop", static_cast<long>(sc.steady.early_stop));
    w.attribute(w.root(), "min_periods", static_cast<long>(sc.steady.min_periods));
    std::vector<double> om, amp;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const WaveRunResult& r = points[i].result;
      om.push_back(r.omega);
      amp.push_back(r.steady_state.amplitude);  // sweep.csv's roll_amplitude_deg, in rad
      char name[32];
      std::snprintf(name, sizeof name, "omega_%02zu", i);
      const hid_t g = w.group(w.root(), name);
      w.attribute(g, "omega", r.omega);
      w.attribute(g, "roll_amplitude", r.steady_state.amplitude);
      w.attribute(g, "steady_method", std::string(steady_method_name(r.steady_state.method)));
      w.attribute(g, "last_periods_amplitude", r.steady.amplitude);
      w.attribute(g, "periodic", static_cast<long>(r.steady.periodic));
      w.attribute(g, "period_spread", r.steady.spread);
      w.attribute(g, "periods_run", static_cast<long>(r.periods_run));
      w.attribute(g, "stopped_early", static_cast<long>(r.run.stopped_early));
      w.attribute(g, "stop_reason", r.stop_reason);
      w.attribute(g, "hydro_extrapolated", static_cast<long>(r.coeff.extrapolated));
      std::string warn;
      for (const auto& s : r.run.warnings) warn += s + "\n";
      w.attribute(g, "warnings", warn);
      w.attribute(g, "wall_s", points[i].wall_s);
      w.stats(g, r.run.stats);
      w.dataset(g, "per_period_amplitude", r.steady.per_period, "rad");
      w.history(g, r.run.history);
    }
    w.dataset(w.root(), "omega", om, "rad/s");
    w.dataset(w.root(), "roll_amplitude", amp, "rad");
    write_table(w, w.group(w.root(), "table"), sweep_table(), points);  // the sweep.csv columns
    w.close();
  }
  csv.write_to(set.temp(base + ".csv"), dir + "/" + base + ".csv");
  set.note(partial.empty() ? "state complete" : "state partial: " + partial);
  set.publish();
  if (partial.empty())  // a stale partial set from an interrupted run is superseded
    for (const char* f : {"sweep.partial.manifest", "sweep.partial.csv", "sweep.partial.h5"})
      std::remove((dir + "/" + f).c_str());
}
}  // namespace

int cmd_sweep(const Args& a) {
  if (a.help()) return std::fputs(kHelp, stdout), kOk;
  return guarded("sweep", [&] {
    a.allow({"omega", "periods", "jobs", "out", "shard"});
    if (const auto s = a.get("shard")) ShardSpec::parse(*s);  // a bad --shard is refused before anything is read
    check_output_path(a.out_dir());  // a bad --out is refused before anything is read or computed
    RollScene sc = load(a.scene());
    if (auto p = a.number("periods", 1, 1e6)) {
      sc.steady.periods = static_cast<int>(*p);
      if (sc.steady.periods < sc.steady.analysis_periods)
        throw UsageError("--periods must be at least sweep.analysis_periods");
    }
    std::vector<double> omegas = a.numbers("omega").value_or(sc.sweep_omegas);
    if (omegas.empty()) throw UsageError("the scene has no sweep.omega list: give --omega W1,W2,...");
    if (!(sc.steepness > 0)) throw SceneError(sc.file + ": key 'waves.steepness': a sweep needs waves (steepness > 0)");
    check_frequencies(sc, omegas, a.get("omega") ? "--omega" : "sweep.omega");  // refuse before running anything
    const SweepSplit split(a, omegas);  // --shard K/N, or the MPI task farm (apps/Shard.hpp)
    omegas = split.run_omegas();
    const std::string dir = a.out_dir();
    std::optional<OutputFolder> folder;  // checked, created and locked before computing
    if (sweep_writes_results()) folder.emplace(dir, "sweep");
    InterruptGuard guard("sweep");
    // Tank files (SPH snapshots): DIR/sweep_snapshots/omega_NN/, published with the set.
    std::optional<ResultFolder> snapshots;
    if (folder) sc.tank_output = snapshots.emplace(dir, "sweep_snapshots").temp();
    // A signal while computing: the frequencies finished so far become sweep.partial.*.
    std::mutex finished_mutex;
    std::vector<std::optional<SweepPoint>> finished(omegas.size());
    if (folder)
      guard.on_interrupt([&](int sig) -> std::string {
        std::vector<SweepPoint> done_points;
        {
          std::lock_guard<std::mutex> lock(finished_mutex);
          for (const auto& p : finished)
            if (p) done_points.push_back(*p);
        }
        if (done_points.empty()) return "no frequency had finished";
        const std::string why = std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") + " after " +
                                std::to_string(done_points.size()) + " of " + std::to_string(omegas.size()) +
                                " frequencies";
        write_sweep(dir, sc, done_points, why);
        return "the " + std::to_string(done_points.size()) + " finished frequencies are in " + dir +
               "/sweep.partial.csv and .h5 (marked partial)";
      });

    int jobs = static_cast<int>(a.number("jobs", 0, 1024).value_or(sc.jobs));
    if (jobs == 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

    std::size_t done = 0;
    const std::vector<SweepPoint> points = run_sweep(sc, omegas, jobs, [&](std::size_t i, const SweepPoint& p) {
      {
        std::lock_guard<std::mutex> lock(finished_mutex);
        finished[i] = p;
      }
      const WaveRunResult& r = p.result;
      for (const auto& s : r.run.warnings) std::fprintf(stderr, "slosh sweep: warning: omega %.4g rad/s: %s\n", r.omega, s.c_str());
      std::fprintf(stderr, "sweep %zu/%zu: omega %.4g rad/s, roll %.5g deg (%s), periodic %d, %d periods (%.2f s)\n",
                   ++done, omegas.size(), r.omega, r.steady_state.amplitude * 180 / M_PI,
                   steady_method_name(r.steady_state.method), r.steady.periodic ? 1 : 0, r.periods_run, p.wall_s);
    });
    if (!sweep_writes_results()) return kOk;  // an MPI worker: rank 0 writes the files
    guard.on_interrupt({});  // from here on a signal removes what is being written
    write_sweep(dir, sc, points, "");
    if (snapshots) snapshots->publish();
    split.write_record(dir, sc, points);  // a shard's sweep.shard, for slosh merge
    std::printf("omega[rad/s]  roll_amplitude[deg]  steady_method\n");
    for (const SweepPoint& p : points)
      std::printf("%8.4f      %12.6f        %s\n", p.result.omega, p.result.steady_state.amplitude * 180 / M_PI,
                  steady_method_name(p.result.steady_state.method));
    std::printf("wrote %s/sweep.csv and %s/sweep.h5\n", dir.c_str(), dir.c_str());
    int failed = 0;
    for (const SweepPoint& p : points)
      if (const WaveRunResult& r = p.result; !r.run.failure.empty()) {
        ++failed;
        std::fprintf(stderr, "slosh sweep: omega %.4g rad/s %s\n", r.omega, r.stop_reason.c_str());
      }
    return failed ? kSimulationFailed : kOk;
  });
}

}  // namespace slosh::app
