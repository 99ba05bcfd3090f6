#include "apps/Shard.hpp"

#include "apps/ResultFiles.hpp"
#include "shipdynamics/Errors.hpp"
#include "shipdynamics/SweepRecord.hpp"
#ifdef SLOSH_HAVE_MPI
#include "apps/Signals.hpp"
#include "shipdynamics/TaskFarm.hpp"
#endif
#include "slosh_commit.h"  // SLOSH_COMMIT, generated at every build (cmake/commit.cmake)

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace slosh::app {

namespace {
const char kMagic[] = "slosh sweep shard\n";
const char kTaskMagic[] = "slosh task shard\n";
constexpr std::uint64_t kFormat = 1;
constexpr std::uint64_t kByteOrder = 0x0102030405060708ull;

bool whole_number(const std::string& s, int& out) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  out = std::stoi(s);
  return true;
}

std::string current_dir() {
  char b[4096];
  return getcwd(b, sizeof b) ? std::string(b) : std::string();
}

void put_optional(ByteWriter& w, const std::optional<std::string>& s) {
  w.u64(s.has_value());
  w.text(s.value_or(""));
}

std::optional<std::string> get_optional(ByteReader& r) {
  const bool has = r.u64() != 0;
  std::string s = r.text();
  return has ? std::optional<std::string>(s) : std::nullopt;
}

std::string freq_list(const std::vector<double>& omegas, const std::vector<std::size_t>& idx) {
  std::string s;
  for (std::size_t i : idx) s += (s.empty() ? "" : ", ") + num(omegas[i]);
  return s.empty() ? "none" : s;
}

// Parses the shard `all` read from `file` (a sweep's or a task command's):
// its magic line (`what` names the kind in the message), format and byte
// order, then the record by parse(reader), then nothing more. Every reading
// error becomes a SceneError naming the file.
template <std::size_t N, class Parse>
void parse_shard(const std::string& file, const std::string& all, const char (&magic)[N], const char* what,
                 Parse&& parse) {
  if (all.compare(0, N - 1, magic) != 0) throw SceneError(file + ": not a slosh " + what);
  const std::string body = all.substr(N - 1);
  try {
    ByteReader r(body, file);
    if (r.u64() != kFormat) r.fail("written by another shard format");
    if (r.u64() != kByteOrder) r.fail("written on a machine of another byte order");
    parse(r);
    if (!r.done()) r.fail("trailing bytes");
  } catch (const SceneError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw SceneError(e.what());
  }
}

// Shards 1..n each exactly once: a shard given twice is named with both its
// files, the missing ones with what they hold (holds(k), for shard k/n).
template <class Record, class Holds>
void check_each_shard_once(const std::vector<Record>& shards, int n, Holds&& holds) {
  std::map<int, const Record*> by_k;
  for (const Record& b : shards) {
    const auto [it, fresh] = by_k.emplace(b.spec.k, &b);
    if (!fresh)
      throw SceneError("shard " + std::to_string(b.spec.k) + "/" + std::to_string(b.spec.n) + " given twice: " +
                       it->second->file + " and " + b.file);
  }
  std::string missing;
  for (int k = 1; k <= n; ++k)
    if (!by_k.count(k)) missing += "\n  shard " + std::to_string(k) + "/" + std::to_string(n) + ": " + holds(k);
  if (!missing.empty()) throw SceneError("missing shards, nothing written:" + missing);
}
}  // namespace

ShardSpec ShardSpec::parse(const std::string& text) {
  ShardSpec s;
  const auto slash = text.find('/');
  if (slash == std::string::npos || !whole_number(text.substr(0, slash), s.k) ||
      !whole_number(text.substr(slash + 1), s.n) || s.n < 1 || s.k < 1 || s.k > s.n)
    throw UsageError("--shard: expected K/N with whole numbers 1 <= K <= N, got '" + text + "'");
  return s;
}

std::vector<std::size_t> shard_indices(const ShardSpec& s, std::size_t count) {
  std::vector<std::size_t> v;
  for (std::size_t i = static_cast<std::size_t>(s.k - 1); i < count; i += static_cast<std::size_t>(s.n)) v.push_back(i);
  return v;
}

std::string slosh_version() { return std::string(SLOSH_VERSION) + " " + SLOSH_COMMIT; }

SweepSplit::SweepSplit(const Args& a, const std::vector<double>& omegas)
    : all_(omegas), run_(omegas), scene_path_(a.scene()), omega_text_(a.get("omega")), periods_text_(a.get("periods")) {
  if (const auto s = a.get("shard")) shard_ = ShardSpec::parse(*s);
#ifdef SLOSH_HAVE_MPI
  if (mpi_launched()) {
    if (shard_) throw UsageError("--shard and an MPI launch (mpirun, srun) do not go together: use one");
    farm_ = true;
    set_sweep_source(make_task_farm());
    set_interrupt_report(unfinished_tasks_report);
  }
#endif
  if (!shard_) return;
  indices_ = shard_indices(*shard_, all_.size());
  run_.clear();
  for (std::size_t i : indices_) run_.push_back(all_[i]);
  std::fprintf(stderr, "slosh sweep: shard %d/%d: %zu of %zu frequencies (%s)\n", shard_->k, shard_->n,
               run_.size(), all_.size(), freq_list(all_, indices_).c_str());
}

SweepSplit::~SweepSplit() {
  if (farm_) set_sweep_source(nullptr);
}

void SweepSplit::write_record(const std::string& dir, const RollScene& sc,
                              const std::vector<SweepPoint>& points) const {
  if (!shard_) {
    std::remove((dir + "/sweep.shard").c_str());  // a whole sweep's folder is no shard (a stale one would mislead merge)
    return;
  }
  if (points.size() != indices_.size()) throw std::logic_error("shard record: one point per frequency expected");
  ByteWriter w;
  w.u64(kFormat);
  w.u64(kByteOrder);
  w.text(slosh_version());
  w.text(scene_path_);
  w.text(current_dir());
  w.text(scene_yaml(sc));
  put_optional(w, omega_text_);
  put_optional(w, periods_text_);
  w.u64(static_cast<std::uint64_t>(shard_->k));
  w.u64(static_cast<std::uint64_t>(shard_->n));
  w.doubles(all_);
  w.u64(indices_.size());
  for (std::size_t j = 0; j < indices_.size(); ++j) {
    w.u64(indices_[j]);
    write_point(w, points[j]);
  }
  const std::string path = dir + "/sweep.shard";
  AtomicFile f(path);
  {
    std::ofstream out(f.temp_path(), std::ios::binary);
    out.write(kMagic, sizeof kMagic - 1);
    out.write(w.bytes().data(), static_cast<std::streamsize>(w.bytes().size()));
    if (!out) throw std::runtime_error(path + ": write failed");
  }
  f.commit();
  std::printf("wrote %s (shard %d/%d)\n", path.c_str(), shard_->k, shard_->n);
}

namespace {
struct Replay {
  std::shared_ptr<const TaskShardRecord> first;
  std::vector<std::string> results;
};
std::optional<Replay>& installed_replay() {
  static std::optional<Replay> r;
  return r;
}
}  // namespace

void set_task_replay(std::shared_ptr<const TaskShardRecord> first, std::vector<std::string> results) {
  if (first) installed_replay() = Replay{std::move(first), std::move(results)};
  else installed_replay().reset();
}

TaskSplit::TaskSplit(const Args& a, const std::string& command, std::size_t tasks,
                     const std::vector<std::string>& options)
    : command_(command), tasks_(tasks), words_(a.positional()) {
  for (const std::string& o : options)
    if (const auto v = a.get(o)) words_.insert(words_.end(), {"--" + o, *v});
  if (const auto s = a.get("shard")) shard_ = ShardSpec::parse(*s);
  if (installed_replay()) {
    if (installed_replay()->first->command != command_) throw std::logic_error("merge replay: another command");
    if (installed_replay()->results.size() != tasks_)  // e.g. the scene's seeds or frequencies edited since
      throw SceneError(installed_replay()->first->file + ": the shards ran " +
                       std::to_string(installed_replay()->results.size()) + " tasks, the scenes now give " +
                       std::to_string(tasks_) + " (changed since the shards ran?)");
    mode_ = Mode::Replay;
    return;
  }
#ifdef SLOSH_HAVE_MPI
  if (mpi_launched()) {
    if (shard_) throw UsageError("--shard and an MPI launch (mpirun, srun) do not go together: use one");
    mode_ = Mode::Farm;
    set_interrupt_report(unfinished_tasks_report);
    return;
  }
#endif
  if (shard_) {
    mode_ = Mode::Shard;
    std::fprintf(stderr, "slosh %s: shard %d/%d: %zu of %zu tasks\n", command_.c_str(), shard_->k, shard_->n,
                 shard_indices(*shard_, tasks_).size(), tasks_);
  }
}

bool TaskSplit::writes_results() const {
  switch (mode_) {
    case Mode::Shard: return false;
#ifdef SLOSH_HAVE_MPI
    case Mode::Farm: return mpi_rank0();
#endif
    default: return true;
  }
}

std::vector<std::string> TaskSplit::run(const std::function<std::string(std::size_t)>& task,
                                        const std::function<void(std::size_t, const std::string&)>& progress,
                                        const std::function<std::string(std::size_t)>& describe) {
  std::vector<std::string> out(tasks_);
  switch (mode_) {
    case Mode::Replay:
      out = installed_replay()->results;
      for (std::size_t i = 0; i < out.size(); ++i)
        if (progress) progress(i, out[i]);
      return out;
    case Mode::Shard:
      for (std::size_t i : shard_indices(*shard_, tasks_)) {
        out[i] = task(i);
        if (progress) progress(i, out[i]);
      }
      return out;
    case Mode::Farm:
#ifdef SLOSH_HAVE_MPI
      return farm_tasks(tasks_, task, progress, describe);
#endif
    case Mode::Here: break;
  }
  (void)describe;
  throw std::logic_error("TaskSplit::run: the command runs its tasks itself here");
}

std::vector<std::size_t> TaskSplit::shard_tasks() const {
  return mode_ == Mode::Shard ? shard_indices(*shard_, tasks_) : std::vector<std::size_t>{};
}

void TaskSplit::check_scenes(const std::vector<std::string>& scene_texts) const {
  if (mode_ != Mode::Replay) return;
  const TaskShardRecord& f = *installed_replay()->first;
  if (scene_texts != f.scene_texts)
    throw SceneError((f.words.empty() ? f.file : f.words.front()) + ": the scenes have changed since the shards ran (" +
                     f.file + "): their resolved text differs");
}

void TaskSplit::write_record(const std::string& dir, const std::vector<std::string>& scene_texts,
                             const std::vector<std::string>& results) const {
  if (mode_ != Mode::Shard) return;
  const std::vector<std::size_t> idx = shard_indices(*shard_, tasks_);
  ByteWriter w;
  w.u64(kFormat);
  w.u64(kByteOrder);
  w.text(command_);
  w.text(slosh_version());
  w.text(current_dir());
  w.u64(words_.size());
  for (const std::string& x : words_) w.text(x);
  w.u64(scene_texts.size());
  for (const std::string& x : scene_texts) w.text(x);
  w.u64(static_cast<std::uint64_t>(shard_->k));
  w.u64(static_cast<std::uint64_t>(shard_->n));
  w.u64(tasks_);
  w.u64(idx.size());
  for (std::size_t i : idx) {
    w.u64(i);
    w.text(results.at(i));
  }
  const std::string path = dir + "/" + command_ + ".shard";
  AtomicFile f(path);
  {
    std::ofstream out(f.temp_path(), std::ios::binary);
    out.write(kTaskMagic, sizeof kTaskMagic - 1);
    out.write(w.bytes().data(), static_cast<std::streamsize>(w.bytes().size()));
    if (!out) throw std::runtime_error(path + ": write failed");
  }
  f.commit();
  std::printf("wrote %s (shard %d/%d, %zu of %zu tasks)\n", path.c_str(), shard_->k, shard_->n, idx.size(), tasks_);
}

bool read_task_shard_record(const std::string& dir, TaskShardRecord& rec) {
  std::string all;
  for (const char* c : {"compare", "forced", "design", "seastate"}) {
    std::ifstream in(dir + "/" + c + ".shard", std::ios::binary);
    if (!in) continue;
    if (!rec.file.empty()) throw SceneError(dir + ": holds the shards of two commands");
    rec.file = dir + "/" + c + ".shard";
    std::stringstream ss;
    ss << in.rdbuf();
    all = ss.str();
  }
  if (rec.file.empty()) return false;  // a sweep's shard, or none (read_shard_record says so)
  parse_shard(rec.file, all, kTaskMagic, "shard", [&](ByteReader& r) {
    rec.command = r.text();
    rec.version = r.text();
    rec.cwd = r.text();
    const std::uint64_t nw = r.u64();
    if (nw > 1u << 16) r.fail("impossible word count");
    for (std::uint64_t i = 0; i < nw; ++i) rec.words.push_back(r.text());
    const std::uint64_t ns = r.u64();
    if (ns > 1u << 16) r.fail("impossible scene count");
    for (std::uint64_t i = 0; i < ns; ++i) rec.scene_texts.push_back(r.text());
    rec.spec.k = static_cast<int>(r.u64());
    rec.spec.n = static_cast<int>(r.u64());
    rec.tasks = r.u64();
    const std::uint64_t n = r.u64();
    if (rec.spec.n < 1 || rec.spec.k < 1 || rec.spec.k > rec.spec.n || n > rec.tasks) r.fail("impossible shard numbers");
    for (std::uint64_t j = 0; j < n; ++j) {
      rec.indices.push_back(r.u64());
      rec.results.push_back(r.text());
    }
  });
  if (rec.indices != shard_indices(rec.spec, rec.tasks))
    throw SceneError(rec.file + ": its tasks are not those of shard " + std::to_string(rec.spec.k) + "/" +
                     std::to_string(rec.spec.n));
  return true;
}

std::vector<std::string> join_task_shards(const std::vector<TaskShardRecord>& shards) {
  if (shards.empty()) throw UsageError("no shards given");
  const TaskShardRecord& a = shards.front();
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : " ") + x;
    return s;
  };
  auto differ = [&](const TaskShardRecord& b, const std::string& what, const std::string& x, const std::string& y) {
    throw SceneError(b.file + ": not a shard of the same " + a.command + " as " + a.file + ": " + what + " differs ('" +
                     x + "' against '" + y + "')");
  };
  for (const TaskShardRecord& b : shards) {
    if (b.command != a.command) differ(b, "the command", b.command, a.command);
    if (b.version != a.version) differ(b, "the slosh version", b.version, a.version);
    if (b.words != a.words) differ(b, "the command line", join(b.words), join(a.words));
    if (b.scene_texts != a.scene_texts) differ(b, "the scenes' resolved text", join(b.words), join(a.words));
    if (b.spec.n != a.spec.n) differ(b, "the number of shards", std::to_string(b.spec.n), std::to_string(a.spec.n));
    if (b.tasks != a.tasks) differ(b, "the number of tasks", std::to_string(b.tasks), std::to_string(a.tasks));
  }
  check_each_shard_once(shards, a.spec.n, [&](int k) {
    std::string idx;
    for (std::size_t i : shard_indices(ShardSpec{k, a.spec.n}, a.tasks)) idx += (idx.empty() ? "" : ", ") + std::to_string(i);
    return "tasks " + (idx.empty() ? std::string("none") : idx);
  });
  std::vector<std::string> out(a.tasks);
  for (const TaskShardRecord& b : shards)
    for (std::size_t j = 0; j < b.indices.size(); ++j) out[b.indices[j]] = b.results[j];
  return out;
}

ShardRecord read_shard_record(const std::string& dir) {
  ShardRecord rec;
  rec.file = dir + "/sweep.shard";
  std::ifstream in(rec.file, std::ios::binary);
  if (!in) throw SceneError(rec.file + ": cannot read (not the output folder of slosh sweep --shard?)");
  std::stringstream ss;
  ss << in.rdbuf();
  parse_shard(rec.file, ss.str(), kMagic, "sweep shard", [&](ByteReader& r) {
    rec.version = r.text();
    rec.scene_path = r.text();
    rec.cwd = r.text();
    rec.scene_text = r.text();
    rec.omega_text = get_optional(r);
    rec.periods_text = get_optional(r);
    rec.spec.k = static_cast<int>(r.u64());
    rec.spec.n = static_cast<int>(r.u64());
    rec.all_omegas = r.doubles();
    const std::uint64_t n = r.u64();
    if (rec.spec.n < 1 || rec.spec.k < 1 || rec.spec.k > rec.spec.n || n > rec.all_omegas.size())
      r.fail("impossible shard numbers");
    for (std::uint64_t j = 0; j < n; ++j) {
      rec.indices.push_back(r.u64());
      rec.points.push_back(read_point(r));
    }
  });
  if (rec.indices != shard_indices(rec.spec, rec.all_omegas.size()))
    throw SceneError(rec.file + ": its frequencies are not those of shard " + std::to_string(rec.spec.k) + "/" +
                     std::to_string(rec.spec.n));
  return rec;
}

std::vector<SweepPoint> join_shards(const std::vector<ShardRecord>& shards) {
  if (shards.empty()) throw UsageError("no shards given");
  const ShardRecord& a = shards.front();
  auto differ = [&](const ShardRecord& b, const std::string& what, const std::string& x, const std::string& y) {
    throw SceneError(b.file + ": not a shard of the same sweep as " + a.file + ": " + what + " differs ('" + x +
                     "' against '" + y + "')");
  };
  for (const ShardRecord& b : shards) {
    if (b.version != a.version) differ(b, "the slosh version", b.version, a.version);
    if (b.scene_text != a.scene_text) differ(b, "the scene's resolved text", b.scene_path, a.scene_path);
    if (b.scene_path != a.scene_path) differ(b, "the scene file", b.scene_path, a.scene_path);
    if (b.omega_text != a.omega_text) differ(b, "--omega", b.omega_text.value_or("(none)"), a.omega_text.value_or("(none)"));
    if (b.periods_text != a.periods_text)
      differ(b, "--periods", b.periods_text.value_or("(none)"), a.periods_text.value_or("(none)"));
    if (b.spec.n != a.spec.n) differ(b, "the number of shards", std::to_string(b.spec.n), std::to_string(a.spec.n));
    if (b.all_omegas.size() != a.all_omegas.size() ||
        std::memcmp(b.all_omegas.data(), a.all_omegas.data(), a.all_omegas.size() * sizeof(double)) != 0)
      differ(b, "the frequency list", "", "");
  }
  check_each_shard_once(shards, a.spec.n, [&](int k) {
    return "omega " + freq_list(a.all_omegas, shard_indices(ShardSpec{k, a.spec.n}, a.all_omegas.size()));
  });
  std::vector<SweepPoint> out(a.all_omegas.size());
  for (const ShardRecord& b : shards)
    for (std::size_t j = 0; j < b.indices.size(); ++j) out[b.indices[j]] = b.points[j];
  return out;
}

}  // namespace slosh::app
