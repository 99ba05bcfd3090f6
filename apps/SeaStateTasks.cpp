// The realisations of one or more sea states as independent tasks (issue
// 15): all here on the seeds' threads, one shard's slice (on its threads
// too), the MPI task farm, or the replay of `slosh merge`. Every seed's
// result travels as exact bytes (SweepRecord.hpp), and the statistics over
// the seeds are taken once all are in, so the files are those of a serial run.

#include "apps/SeaStateOutput.hpp"
#include "apps/Shard.hpp"
#include "shipdynamics/SweepRecord.hpp"

#include <cstdio>

namespace slosh::app {

std::optional<std::vector<SeaStateResult>> run_seastate_tasks(TaskSplit& split, const std::vector<SeaStatePlan>& plans,
                                                              const std::vector<std::string>& labels,
                                                              const std::vector<std::string>& scene_texts,
                                                              const std::string& dir) {
  const std::size_t n = static_cast<std::size_t>(plans.front().settings.seeds);
  std::vector<std::vector<SeaStateSeed>> seeds(plans.size(), std::vector<SeaStateSeed>(n));
  std::vector<int> done(plans.size(), 0);
  auto report = [&](std::size_t p, std::size_t total) {  // total: the seeds of scene p this process runs
    std::fprintf(stderr, "seastate %s: %d/%zu seeds done\n", labels[p].c_str(), ++done[p], total);
  };
  switch (split.mode()) {
    case TaskSplit::Mode::Here:
      for (std::size_t p = 0; p < plans.size(); ++p) {
        std::vector<int> all(n);
        for (std::size_t i = 0; i < n; ++i) all[i] = static_cast<int>(i);
        seeds[p] = run_seastate_seeds(plans[p], all, [&](int, int) { report(p, n); });
      }
      break;
    case TaskSplit::Mode::Shard: {  // the slice's seeds of each scene at once, on the seeds' threads
      std::vector<std::string> results(plans.size() * n);
      const std::vector<std::size_t> mine = split.shard_tasks();
      for (std::size_t p = 0; p < plans.size(); ++p) {
        std::vector<int> which;
        for (std::size_t j : mine)
          if (j / n == p) which.push_back(static_cast<int>(j % n));
        const std::vector<SeaStateSeed> got =
            run_seastate_seeds(plans[p], which, [&](int, int) { report(p, which.size()); });
        for (std::size_t k = 0; k < which.size(); ++k) results[p * n + which[k]] = seed_bytes(got[k]);
      }
      split.write_record(dir, scene_texts, results);
      return std::nullopt;
    }
    default:  // the MPI farm (one seed at a time per rank) or a merge's replay
      split.run([&](std::size_t j) { return seed_bytes(run_seastate_seed(plans[j / n], static_cast<int>(j % n))); },
                [&](std::size_t j, const std::string& b) {
                  seeds[j / n][j % n] = seed_from_bytes(b, "seastate task " + std::to_string(j));
                  report(j / n, n);
                },
                [&](std::size_t j) { return "scene " + labels[j / n] + " seed " + std::to_string(j % n); });
      if (!split.writes_results()) return std::nullopt;  // an MPI worker: rank 0 writes the files
  }
  std::vector<SeaStateResult> out;
  for (std::size_t p = 0; p < plans.size(); ++p) out.push_back(finish_seastate(plans[p], std::move(seeds[p])));
  return out;
}

}  // namespace slosh::app
