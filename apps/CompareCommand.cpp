#include "apps/Commands.hpp"
#include "apps/OutputFolder.hpp"
#include "apps/ResultFiles.hpp"
#include "apps/Signals.hpp"
#include "apps/ResultTables.hpp"
#include "apps/SeaStateOutput.hpp"
#include "apps/Shard.hpp"
#include "shipdynamics/Sweep.hpp"
#include "shipdynamics/SweepRecord.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

namespace slosh::app {

namespace {
const char* kHelp =
    "usage: slosh compare SCENE1 SCENE2 [SCENE3 ...] [--labels L1,L2,...] [--omega W1,...] [--jobs J] [--shard K/N] [--out DIR]\n"
    "Sweeps every scene over the same frequencies (--omega, else the first scene's\n"
    "sweep.omega) and writes DIR/compare.csv: omega, then per scene\n"
    "LABEL_roll_amplitude_deg and LABEL_periodic, and for every scene after the\n"
    "first LABEL_reduction = 1 - phi_LABEL / phi_FIRST (the roll reduction\n"
    "against the first scene, e.g. the ballast condition). Each scene's own\n"
    "sweep.csv goes to DIR/LABEL/. Plot with tools/plot_roll.py DIR/roll.png DIR/compare.csv.\n"
    "When the first scene has a seastate section, every scene is rolled in that sea\n"
    "instead (slosh seastate) and DIR/seastate_compare.csv gives each scene's roll std\n"
    "and its RMS reduction against the first; DIR/LABEL/seastate.h5 and .csv each.\n"
    "--shard K/N runs only tasks j (scene s, frequency i: j = s x frequencies + i;\n"
    "of seastate scenes seed i: j = s x seeds + i)\n"
    "with j mod N = K-1 and writes DIR/compare.shard alone, for `slosh merge`; under\n"
    "mpirun or srun the tasks run as an MPI task farm and rank 0 writes the files.\n";

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string c;
  while (std::getline(ss, c, ',')) out.push_back(c);
  return out;
}

// A label names columns and the folder DIR/LABEL: letters, digits, '_', '-'
// and '.', not starting with '.', at most 64 characters, each label once.
void check_labels(const std::vector<std::string>& labels, bool given) {
  const std::string where = given ? "--labels: " : "labels from the scene file names: ";
  const std::string hint = given ? "" : " (give --labels L1,L2,...)";
  std::set<std::string> seen;
  for (const auto& l : labels) {
    if (l.empty()) throw UsageError(where + "an empty label" + hint);
    if (l.size() > 64) throw UsageError(where + "label '" + l.substr(0, 20) + "...' is longer than 64 characters" + hint);
    if (l[0] == '.') throw UsageError(where + "label '" + l + "' starts with '.'" + hint);
    for (unsigned char c : l)
      if (!std::isalnum(c) && c != '_' && c != '-' && c != '.')
        throw UsageError(where + "label '" + l + "': only letters, digits, '_', '-' and '.' are allowed" + hint);
    if (!seen.insert(l).second) throw UsageError(where + "label '" + l + "' given twice" + hint);
  }
}

std::string stem(const std::string& path) {
  std::string b = path.substr(path.find_last_of('/') + 1);
  return b.substr(0, b.find_last_of('.'));
}
}  // namespace

int cmd_compare(const Args& a) {
  if (a.help()) return std::fputs(kHelp, stdout), kOk;
  return guarded("compare", [&] {
    a.allow_many({"labels", "omega", "jobs", "out", "shard"}, 2);
    if (const auto s = a.get("shard")) ShardSpec::parse(*s);  // a bad --shard is refused before anything is read
    check_output_path(a.out_dir());  // a bad --out is refused before anything is read or computed
    std::vector<RollScene> scenes;
    for (const auto& p : a.positional()) scenes.push_back(load(p));
    std::vector<std::string> labels = a.get("labels") ? split(*a.get("labels")) : std::vector<std::string>{};
    if (a.get("labels") && a.get("labels")->back() == ',') labels.push_back("");  // "a," : an empty last label
    if (!a.get("labels"))
      for (const auto& p : a.positional()) labels.push_back(stem(p));
    if (labels.size() != scenes.size()) throw UsageError("--labels needs one label per scene");
    check_labels(labels, a.get("labels").has_value());
    if (scenes[0].seastate) {  // RMS reduction in an irregular sea
      return compare_seastates(a, scenes, labels);
    }
    const std::vector<double> omegas = a.numbers("omega").value_or(scenes[0].sweep_omegas);
    if (omegas.empty()) throw UsageError("no frequencies: give --omega or a sweep.omega in the first scene");
    for (const auto& sc : scenes) {
      if (!(sc.steepness > 0)) throw SceneError(sc.file + ": key 'waves.steepness': a sweep needs waves");
      check_frequencies(sc, omegas, a.get("omega") ? "--omega" : scenes[0].file + ": sweep.omega");
    }
    int jobs = static_cast<int>(a.number("jobs", 0, 1024).value_or(0));
    if (jobs == 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

    const std::string dir = a.out_dir();
    // Tasks scene x frequency (s * frequencies + i): all here, a shard, the MPI farm or a merge (apps/Shard.hpp).
    const std::size_t nf = omegas.size();
    TaskSplit split(a, "compare", scenes.size() * nf, {"labels", "omega"});
    std::vector<std::string> texts;
    for (const auto& sc : scenes) texts.push_back(scene_yaml(sc));
    split.check_scenes(texts);
    std::optional<OutputFolder> folder;  // checked, created and locked before computing
    if (split.writes_results() || split.mode() == TaskSplit::Mode::Shard) folder.emplace(dir, "compare");
    const InterruptGuard guard("compare");
    std::vector<std::vector<SweepPoint>> all;
    std::vector<std::size_t> done(scenes.size(), 0);
    auto report = [&](std::size_t s, const SweepPoint& p) {
      std::fprintf(stderr, "compare %s %zu/%zu: omega %.4g rad/s, roll %.5g deg (%.2f s)\n", labels[s].c_str(),
                   ++done[s], omegas.size(), p.result.omega, p.result.steady_state.amplitude * 180 / M_PI, p.wall_s);
    };
    if (split.mode() == TaskSplit::Mode::Here) {
      for (std::size_t s = 0; s < scenes.size(); ++s)
        all.push_back(run_sweep(scenes[s], omegas, jobs, [&](std::size_t, const SweepPoint& p) { report(s, p); }));
    } else {
      all.assign(scenes.size(), std::vector<SweepPoint>(nf));
      const std::vector<std::string> results = split.run(
          [&](std::size_t j) { return point_bytes(sweep_point(scenes[j / nf], omegas[j % nf])); },
          [&](std::size_t j, const std::string& b) {
            all[j / nf][j % nf] = point_from_bytes(b, "compare task");
            report(j / nf, all[j / nf][j % nf]);
          },
          [&](std::size_t j) { return "scene " + labels[j / nf] + " at omega " + num(omegas[j % nf]) + " rad/s"; });
      if (split.mode() == TaskSplit::Mode::Shard) {
        split.write_record(dir, texts, results);
        return kOk;
      }
      if (!split.writes_results()) return kOk;  // an MPI worker: rank 0 writes the files
    }

    std::vector<CompareRow> rows;
    for (std::size_t i = 0; i < omegas.size(); ++i) rows.push_back({i, &all});
    const CsvTable cmp = csv_of(compare_table(labels), rows);
    // One result set: every LABEL/sweep.csv, then compare.csv last, with compare.manifest.
    std::vector<std::string> files;
    for (const auto& l : labels) files.push_back(l + "/sweep.csv");
    files.push_back("compare.csv");
    ResultSet set(dir, "compare", files);
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      CsvTable one = csv_of(sweep_table(), all[s]);  // the same columns as slosh sweep
      for (const SweepPoint& p : all[s])
        for (const auto& w : p.result.run.warnings) {
          one.comments.push_back("warning: omega " + num(p.result.omega) + ": " + w);
          std::fprintf(stderr, "slosh compare: warning: %s at omega %.4g rad/s: %s\n", labels[s].c_str(),
                       p.result.omega, w.c_str());
        }
      one.write_to(set.temp(files[s]), dir + "/" + files[s]);
    }
    cmp.write_to(set.temp("compare.csv"), dir + "/compare.csv");
    set.note("state complete");
    set.publish();

    // The table, as the README shows it.
    std::printf("| omega [rad/s] |");
    for (std::size_t s = 0; s < scenes.size(); ++s)
      std::printf(" %s [deg] |%s", labels[s].c_str(), s > 0 ? (" reduction " + labels[s] + " |").c_str() : "");
    std::printf("\n|---|");
    for (std::size_t s = 0; s < scenes.size(); ++s) std::printf(s > 0 ? "---|---|" : "---|");
    std::printf("\n");
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      std::printf("| %.2f |", omegas[i]);
      const double base = all[0][i].result.steady_state.amplitude;
      for (std::size_t s = 0; s < scenes.size(); ++s) {
        const auto& r = all[s][i].result;
        std::printf(" %.4f%s |", r.steady_state.amplitude * 180 / M_PI, r.steady.periodic ? "" : " (np)");
        if (s > 0) std::printf(" %+.1f %% |", 100 * (1 - r.steady_state.amplitude / base));
      }
      std::printf("\n");
    }
    std::printf("(np: not periodic within the tolerance after the simulated periods)\nwrote %s/compare.csv\n",
                dir.c_str());
    int failed = 0;
    for (std::size_t s = 0; s < scenes.size(); ++s)
      for (const auto& p : all[s])
        if (!p.result.run.failure.empty()) {
          ++failed;
          std::fprintf(stderr, "slosh compare: %s at omega %.4g rad/s %s\n", labels[s].c_str(), p.result.omega,
                       p.result.stop_reason.c_str());
        }
    return failed ? kSimulationFailed : kOk;
  });
}

}  // namespace slosh::app
