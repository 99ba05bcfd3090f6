// slosh compare for seastate scenes: the RMS roll of each scene in the first
// scene's sea, and its reduction against the first (README "Roll in irregular seas").

#include "apps/OutputFolder.hpp"
#include "apps/ResultTables.hpp"
#include "apps/SeaStateOutput.hpp"
#include "apps/Shard.hpp"
#include "apps/Signals.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

namespace slosh::app {

ExitCode compare_seastates(const Args& a, const std::vector<RollScene>& scenes, const std::vector<std::string>& labels) {
  if (a.get("omega")) throw UsageError("--omega: seastate scenes are compared in their sea, not at frequencies");
  // One sea for all: the first scene's section (jobs from --jobs).
  SeaStateSettings s = *scenes[0].seastate;
  if (auto v = a.number("jobs", 0, 1024)) s.jobs = static_cast<int>(*v);
  const std::string dir = a.out_dir();
  // Tasks scene x seed (s * seeds + i): all here, a shard, the MPI farm or a merge (apps/Shard.hpp).
  TaskSplit split(a, "compare", scenes.size() * static_cast<std::size_t>(s.seeds), {"labels"});
  std::vector<std::string> texts;
  for (const auto& sc : scenes) texts.push_back(scene_yaml(sc));
  split.check_scenes(texts);
  std::vector<SeaStatePlan> plans;
  for (const auto& sc : scenes) plans.push_back(plan_seastate(sc, s));
  std::optional<OutputFolder> folder;  // checked, created and locked before computing
  if (split.writes_results() || split.mode() == TaskSplit::Mode::Shard) folder.emplace(dir, "compare");
  const InterruptGuard guard("compare");
  std::optional<std::vector<SeaStateResult>> ran = run_seastate_tasks(split, plans, labels, texts, dir);
  if (!ran) return kOk;  // a shard (its record written) or an MPI worker
  const std::vector<SeaStateResult>& results = *ran;
  for (std::size_t i = 0; i < scenes.size(); ++i)
    for (const std::string& w : results[i].warnings)
      std::fprintf(stderr, "slosh compare: warning: %s: %s\n", labels[i].c_str(), w.c_str());

  // Every scene's seastate.h5 and seastate.csv under LABEL/, then seastate_compare.csv last.
  std::vector<std::string> files;
  for (const auto& l : labels) {
    files.push_back(l + "/seastate.h5");
    files.push_back(l + "/seastate.csv");
  }
  files.push_back("seastate_compare.csv");
  ResultSet set(dir, "compare", files);
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    write_seastate_h5(set.temp(files[2 * i]), scenes[i], results[i]);
    write_seastate_csv(set.temp(files[2 * i + 1]), dir + "/" + files[2 * i + 1], results[i]);
  }
  std::vector<SeaStateCompareRow> rows;
  for (std::size_t i = 0; i < scenes.size(); ++i) rows.push_back({static_cast<int>(i), &results[i], &results[0]});
  CsvTable cmp = csv_of(seastate_compare_table(), rows);
  std::string names = "scenes:";
  for (std::size_t i = 0; i < labels.size(); ++i) names += " " + std::to_string(i) + " " + labels[i];
  cmp.comments.push_back(names);
  cmp.write_to(set.temp("seastate_compare.csv"), dir + "/seastate_compare.csv");
  set.note("state complete");
  set.publish();

  std::printf("| scene | roll std [deg] | 95 %% interval [deg] | RMS reduction |\n|---|---|---|---|\n");
  for (std::size_t i = 0; i < scenes.size(); ++i)
    std::printf("| %s | %.4g | %.4g-%.4g | %s |\n", labels[i].c_str(), pooled_roll_std(results[i]) * 180 / M_PI,
                results[i].roll_std.ci_low * 180 / M_PI, results[i].roll_std.ci_high * 180 / M_PI,
                i == 0 ? "-" : num(1.0 - pooled_roll_std(results[i]) / pooled_roll_std(results[0])).c_str());
  return kOk;
}

}  // namespace slosh::app
