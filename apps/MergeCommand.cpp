// slosh merge: the shards of one sweep (slosh sweep --shard K/N, e.g. the
// tasks of a Slurm job array) joined into the files one run writes. The
// files are written by the sweep command itself, from the shards' exact
// points, so they are those of a serial run bit for bit (but for wall_s,
// each frequency's own measured wall time, and the HDF5 library's layout).

#include "apps/Commands.hpp"
#include "apps/Shard.hpp"
#include "shipdynamics/Errors.hpp"

#include <sys/stat.h>

#include <climits>
#include <cstdlib>
#include <cstring>

namespace slosh::app {

namespace {
const char* kHelp =
    "usage: slosh merge DIR1 DIR2 [...] [--out DIR]\n"
    "Joins the output folders of `slosh sweep SCENE --shard K/N` (every K from\n"
    "1 to N, each once) into DIR/sweep.csv and DIR/sweep.h5, the files one\n"
    "`slosh sweep SCENE` writes; likewise the shards of `slosh compare`,\n"
    "`slosh forced`, `slosh design` and `slosh seastate` (DIR/compare.shard,\n"
    "forced.shard, design.shard, seastate.shard) into their files (design: the\n"
    "confirmation runs here).\n"
    "Refuses (exit 3, nothing written) shards of\n"
    "different scenes, frequencies, options or slosh versions, a shard given\n"
    "twice and missing shards (named with their frequencies). The scene file\n"
    "must still resolve to the text the shards ran. DIR defaults to ./out.\n";

/// The shards' points, handed to the sweep command in place of running them.
class ReplaySource : public SweepSource {
 public:
  ReplaySource(const ShardRecord& first, std::vector<SweepPoint> points) : first_(first), points_(std::move(points)) {}
  std::vector<SweepPoint> points(const RollScene& scene, const std::vector<double>& omegas, int,
                                 const SweepProgress& progress) override {
    if (scene_yaml(scene) != first_.scene_text)
      throw SceneError(first_.scene_path + ": the scene has changed since the shards ran (" + first_.file +
                       "): its resolved text differs");
    if (omegas.size() != points_.size() ||
        std::memcmp(omegas.data(), first_.all_omegas.data(), omegas.size() * sizeof(double)) != 0)
      throw SceneError(first_.scene_path + ": the scene's frequencies differ from the shards' (" + first_.file + ")");
    for (std::size_t i = 0; i < points_.size(); ++i)
      if (progress) progress(i, points_[i]);
    return points_;
  }

 private:
  const ShardRecord& first_;
  std::vector<SweepPoint> points_;
};

/// compare, forced, design and seastate shards: the command itself writes the files, from the shards' results.
int merge_tasks(const std::vector<TaskShardRecord>& shards, const std::string& out_dir) {
  std::vector<std::string> results = join_task_shards(shards);
  const TaskShardRecord& first = shards.front();
  std::fprintf(stderr, "slosh merge: %zu shards of slosh %s, %zu tasks, slosh %s\n", shards.size(),
               first.command.c_str(), results.size(), first.version.c_str());
  if (first.version != slosh_version())
    std::fprintf(stderr, "slosh merge: note: the shards ran slosh %s, this is %s (the results are theirs)\n",
                 first.version.c_str(), slosh_version().c_str());
  std::vector<std::string> words = {first.command};
  words.insert(words.end(), first.words.begin(), first.words.end());
  words.insert(words.end(), {"--out", out_dir});
  for (std::size_t i = 1; i <= first.scene_texts.size() && i < words.size(); ++i) {  // the scene files come first
    struct stat st {};
    if (stat(words[i].c_str(), &st) != 0)
      throw SceneError(words[i] + ": the shards' scene file is not here (the shards ran in " + first.cwd +
                       "; run slosh merge from there)");
  }
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  const Args args(static_cast<int>(argv.size()) - 1, argv.data() + 1);
  set_task_replay(std::make_shared<const TaskShardRecord>(first), std::move(results));
  const int rc = first.command == "compare"    ? cmd_compare(args)
                 : first.command == "forced"   ? cmd_forced(args)
                 : first.command == "seastate" ? cmd_seastate(args)
                                               : cmd_design(args);
  set_task_replay(nullptr, {});
  return rc;
}

std::string real_path(const std::string& p) {
  char b[PATH_MAX];
  return realpath(p.c_str(), b) ? std::string(b) : p;
}
}  // namespace

int cmd_merge(const Args& a) {
  if (a.help()) return std::fputs(kHelp, stdout), kOk;
  return guarded("merge", [&]() -> int {
    a.allow_many({"out"}, 1);
    std::vector<ShardRecord> shards;
    std::vector<TaskShardRecord> task_shards;
    const std::string out = real_path(a.out_dir());
    for (const std::string& dir : a.positional()) {
      if (real_path(dir) == out) throw UsageError("--out " + a.out_dir() + " is one of the shards: choose another folder");
      TaskShardRecord t;
      if (read_task_shard_record(dir, t)) task_shards.push_back(std::move(t));
      else shards.push_back(read_shard_record(dir));
    }
    if (!task_shards.empty() && !shards.empty())
      throw SceneError(task_shards.front().file + ": a " + task_shards.front().command + " shard among sweep shards (" +
                       shards.front().file + ")");
    if (!task_shards.empty()) return merge_tasks(task_shards, a.out_dir());
    std::vector<SweepPoint> points = join_shards(shards);
    const ShardRecord& first = shards.front();
    struct stat st {};
    if (stat(first.scene_path.c_str(), &st) != 0)
      throw SceneError(first.scene_path + ": the shards' scene file is not here (the shards ran in " + first.cwd +
                       "; run slosh merge from there)");
    std::fprintf(stderr, "slosh merge: %zu shards of %s, %zu frequencies, slosh %s\n", shards.size(),
                 first.scene_path.c_str(), points.size(), first.version.c_str());
    if (first.version != slosh_version())
      std::fprintf(stderr, "slosh merge: note: the shards ran slosh %s, this is %s (the results are theirs)\n",
                   first.version.c_str(), slosh_version().c_str());

    // The sweep command writes the files, as for a single run, from the shards' points.
    std::vector<std::string> words = {first.scene_path};
    if (first.omega_text) words.insert(words.end(), {"--omega", *first.omega_text});
    if (first.periods_text) words.insert(words.end(), {"--periods", *first.periods_text});
    words.insert(words.end(), {"--out", a.out_dir()});
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    const Args sweep_args(static_cast<int>(argv.size()), argv.data());
    set_sweep_source(std::make_shared<ReplaySource>(first, std::move(points)));
    const int rc = cmd_sweep(sweep_args);
    set_sweep_source(nullptr);
    return rc;
  });
}

}  // namespace slosh::app
