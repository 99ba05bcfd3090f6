#pragma once
// A frequency sweep: one independent wave run per frequency, run on up to
// `jobs` threads. Each run has its own tank and integrator and writes only its
// own slot, so the results do not depend on how many run at once.

#include "shipdynamics/Scene.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace slosh {

struct SweepPoint {
  WaveRunResult result;
  double wall_s = 0.0;  ///< wall time of this frequency
};

using SweepProgress = std::function<void(std::size_t, const SweepPoint&)>;

/// One frequency of a sweep: run_wave with only what the steady state needs
/// (WaveRunExtent::SteadyOnly), and its wall time.
SweepPoint sweep_point(const RollScene& scene, double omega);

/// progress(i, point) is called (serialised) as each frequency finishes.
/// With a SweepSource installed, the source supplies the points instead.
std::vector<SweepPoint> run_sweep(const RollScene& scene, const std::vector<double>& omegas, int jobs,
                                  const SweepProgress& progress = {});

/// Tank parameters whose model runs each tank on several threads (the SPH
/// tank's tank.sph.threads), and can be told another count without changing
/// its results (issue 15 part 3). A model's parameters derive from this as
/// well as from TankParams to take part in the sweep's split of the cores.
struct ThreadedTankParams {
  virtual ~ThreadedTankParams() = default;
  virtual int threads() const = 0;
  /// The same parameters with n threads per tank.
  virtual std::shared_ptr<const TankParams> with_threads(int n) const = 0;
};

/// How a sweep shares the cores between frequencies at once (jobs) and each
/// tank's threads, so that jobs x threads does not exceed the cores.
struct ParallelSplit {
  int jobs = 1;
  int threads = 1;
  bool changed = false;  ///< jobs or threads differ from what was asked
};

/// tasks: the frequencies; jobs: asked at once (>= 1); threads: each tank's
/// (>= 1); cores: the processor's; can_set_threads: the tank's count can be
/// lowered. Tasks first: the jobs are kept (up to the tasks and the cores)
/// and each tank gets the cores left per job (at most what it asked); a tank
/// whose threads cannot be lowered gets fewer jobs instead.
ParallelSplit choose_split(std::size_t tasks, int jobs, int threads, int cores, bool can_set_threads);

/// The frequencies run here, on `jobs` threads (what run_sweep does without a
/// source), split with the tank's threads by choose_split (said on stderr
/// when the tank uses threads or the split changed what was asked).
std::vector<SweepPoint> run_sweep_here(const RollScene& scene, const std::vector<double>& omegas, int jobs,
                                       const SweepProgress& progress = {});

/// Who supplies a sweep's points when not this process alone (issue 15):
/// the MPI task farm (TaskFarm.hpp: ranks run the frequencies, rank 0 gets
/// them all) or `slosh merge` (the points of the shards' records). The
/// command that writes the files is the same either way, so the files are.
class SweepSource {
 public:
  virtual ~SweepSource() = default;
  /// Every point of omegas, in that order (or throws).
  virtual std::vector<SweepPoint> points(const RollScene& scene, const std::vector<double>& omegas, int jobs,
                                         const SweepProgress& progress) = 0;
  /// False where this process's points went to another that writes the
  /// files (an MPI worker): the command then writes nothing.
  virtual bool writes_results() const { return true; }
};

/// Installs (or, with null, removes) the source run_sweep uses.
void set_sweep_source(std::shared_ptr<SweepSource> source);
/// False on an MPI worker (see SweepSource::writes_results).
bool sweep_writes_results();

}  // namespace slosh
