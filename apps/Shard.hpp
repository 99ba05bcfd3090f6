#pragma once
// A sweep over several processes (issue 15): `slosh sweep --shard K/N` runs
// the K-th of N round-robin slices of the frequencies and, beside the usual
// files (its rows only), writes DIR/sweep.shard: the exact points, the
// slosh version, the scene's resolved text and the command line, for
// `slosh merge` to join into the files one run writes. Under mpirun (a
// build with MPI) the frequencies run as a task farm instead (TaskFarm.hpp).

#include "apps/Commands.hpp"
#include "shipdynamics/Sweep.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace slosh::app {

/// "K/N" (whole decimal numbers, 1 <= K <= N); throws UsageError naming --shard.
struct ShardSpec {
  int k = 1, n = 1;
  static ShardSpec parse(const std::string& text);
};

/// Frequency indices of shard K/N of count: i with i % N == K - 1.
std::vector<std::size_t> shard_indices(const ShardSpec& s, std::size_t count);

/// slosh's version and the commit it was built from ("0.1.0 <sha>[-dirty]").
std::string slosh_version();

/// How `slosh sweep` spreads its frequencies, chosen from its command line
/// and environment: all here (the default), one shard (--shard K/N), or the
/// MPI task farm (launched by mpirun or srun on more than one rank). Holds
/// the task farm's SweepSource installed for its lifetime.
class SweepSplit {
 public:
  /// a: the sweep's command line; omegas: all its frequencies.
  SweepSplit(const Args& a, const std::vector<double>& omegas);
  ~SweepSplit();
  SweepSplit(const SweepSplit&) = delete;
  SweepSplit& operator=(const SweepSplit&) = delete;
  /// The frequencies this process runs (a shard's slice; else all).
  const std::vector<double>& run_omegas() const { return run_; }
  /// Writes DIR/sweep.shard for a shard (nothing otherwise); points: of run_omegas().
  void write_record(const std::string& dir, const RollScene& sc, const std::vector<SweepPoint>& points) const;

 private:
  std::optional<ShardSpec> shard_;
  std::vector<double> all_, run_;
  std::vector<std::size_t> indices_;
  std::string scene_path_;
  std::optional<std::string> omega_text_, periods_text_;
  bool farm_ = false;
};

/// How `slosh compare`, `slosh forced`, `slosh design` and `slosh seastate`
/// spread their independent tasks (compare: scene x frequency, task
/// s * frequencies + i, or of seastate scenes scene x seed, s * seeds + i;
/// forced: the frequencies; design: the candidates; seastate: the seeds): all here (the default: the command runs them its own way),
/// one shard (--shard K/N: tasks i with i % N == K - 1; the shard writes
/// only DIR/COMMAND.shard, its tasks' exact results, for `slosh merge`), the
/// MPI task farm (under mpirun or srun; rank 0 writes the files), or the
/// replay of `slosh merge` (every task's result from the shards' records).
/// Every task's result travels as exact bytes (SweepRecord.hpp), so the
/// files written from them are those of a serial run.
class TaskSplit {
 public:
  enum class Mode { Here, Shard, Farm, Replay };
  /// a: the command line; command: "compare", "forced", "design" or "seastate"; tasks: how many;
  /// options: the command's options that change its results (recorded and checked by merge).
  TaskSplit(const Args& a, const std::string& command, std::size_t tasks, const std::vector<std::string>& options);
  Mode mode() const { return mode_; }
  /// False for a shard (it writes its record only) and on an MPI worker.
  bool writes_results() const;
  /// Tasks' results (not for Mode::Here): a shard's own (the others empty),
  /// every task's on MPI rank 0 (empty on a worker) or from a merge.
  std::vector<std::string> run(const std::function<std::string(std::size_t)>& task,
                               const std::function<void(std::size_t, const std::string&)>& progress,
                               const std::function<std::string(std::size_t)>& describe);
  /// A shard's tasks (i % N == K - 1), for a command that runs them its own
  /// way (seastate: on its threads) and hands them to write_record; empty otherwise.
  std::vector<std::size_t> shard_tasks() const;
  /// Replay: throws SceneError where the scenes (scene_yaml) are not those the shards ran.
  void check_scenes(const std::vector<std::string>& scene_texts) const;
  /// A shard's DIR/COMMAND.shard; scene_texts: the resolved scenes (scene_yaml).
  void write_record(const std::string& dir, const std::vector<std::string>& scene_texts,
                    const std::vector<std::string>& results) const;

 private:
  Mode mode_ = Mode::Here;
  std::string command_;
  std::size_t tasks_ = 0;
  std::optional<ShardSpec> shard_;
  std::vector<std::string> words_;  ///< positional arguments and result-changing options, as given
};

/// A compare, forced, design or seastate shard's record (DIR/COMMAND.shard), as read back.
struct TaskShardRecord {
  std::string file, command, version, cwd;
  std::vector<std::string> words, scene_texts;
  ShardSpec spec;
  std::size_t tasks = 0;
  std::vector<std::size_t> indices;
  std::vector<std::string> results;  ///< of indices, in that order
};

/// Reads DIR/compare.shard, forced.shard, design.shard or seastate.shard, whichever is there (throws
/// SceneError for a bad one); false when DIR holds neither (a sweep's shard, or no shard).
bool read_task_shard_record(const std::string& dir, TaskShardRecord& out);

/// Every task's result, in order, from a complete set of shards of one run;
/// throws SceneError naming what differs, the shards given twice and missing.
std::vector<std::string> join_task_shards(const std::vector<TaskShardRecord>& shards);

/// Installed by `slosh merge` for the command it replays: TaskSplit then
/// hands out these results (Mode::Replay) and checks the scenes against them.
void set_task_replay(std::shared_ptr<const TaskShardRecord> first, std::vector<std::string> results);

/// One shard's record (DIR/sweep.shard), as read back.
struct ShardRecord {
  std::string file;  ///< where it was read
  std::string version, scene_path, cwd, scene_text;
  std::optional<std::string> omega_text, periods_text;
  ShardSpec spec;
  std::vector<double> all_omegas;
  std::vector<std::size_t> indices;
  std::vector<SweepPoint> points;  ///< of indices, in that order
};

/// Reads DIR/sweep.shard; throws SceneError naming the file.
ShardRecord read_shard_record(const std::string& dir);

/// The points of every frequency, in order, from a complete set of shards of
/// one sweep; throws SceneError naming what differs, the shards given twice
/// and the shards missing (with their frequencies).
std::vector<SweepPoint> join_shards(const std::vector<ShardRecord>& shards);

}  // namespace slosh::app
