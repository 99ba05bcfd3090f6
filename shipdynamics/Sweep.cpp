#include "shipdynamics/Sweep.hpp"

#include <atomic>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

namespace slosh {

namespace {
std::shared_ptr<SweepSource>& installed_source() {
  static std::shared_ptr<SweepSource> s;
  return s;
}
}  // namespace

void set_sweep_source(std::shared_ptr<SweepSource> source) { installed_source() = std::move(source); }

bool sweep_writes_results() { return !installed_source() || installed_source()->writes_results(); }

SweepPoint sweep_point(const RollScene& scene, double omega) {
  SweepPoint p;
  const auto t0 = std::chrono::steady_clock::now();
  p.result = run_wave(scene, omega, {}, WaveRunExtent::SteadyOnly);
  p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

std::vector<SweepPoint> run_sweep(const RollScene& scene, const std::vector<double>& omegas, int jobs,
                                  const SweepProgress& progress) {
  if (const auto& s = installed_source()) return s->points(scene, omegas, jobs, progress);
  return run_sweep_here(scene, omegas, jobs, progress);
}

ParallelSplit choose_split(std::size_t tasks, int jobs, int threads, int cores, bool can_set_threads) {
  ParallelSplit s;
  cores = std::max(1, cores);
  s.jobs = static_cast<int>(std::max<std::size_t>(1, std::min<std::size_t>(std::max(1, jobs), std::max<std::size_t>(1, tasks))));
  s.threads = std::max(1, threads);
  if (static_cast<long>(s.jobs) * s.threads > cores) {
    if (can_set_threads) {
      s.jobs = std::min(s.jobs, cores);
      s.threads = std::max(1, std::min(s.threads, cores / s.jobs));
    } else {
      s.jobs = std::max(1, cores / s.threads);
    }
  }
  s.changed = s.threads != std::max(1, threads) || s.jobs < std::min<long>(std::max(1, jobs), static_cast<long>(tasks));
  return s;
}

std::vector<SweepPoint> run_sweep_here(const RollScene& given, const std::vector<double>& omegas, int jobs,
                                       const SweepProgress& progress) {
  // Frequencies at once x each tank's threads within the cores (issue 15 part 3).
  const auto* threaded = dynamic_cast<const ThreadedTankParams*>(given.tank.params.get());
  const int asked_threads = threaded ? threaded->threads() : 1;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Tanks without threads keep --jobs as given (oversubscribing on purpose is the user's call).
  const ParallelSplit split = threaded ? choose_split(omegas.size(), jobs, asked_threads, cores, true)
                                       : ParallelSplit{std::max(1, jobs), 1, false};
  RollScene adjusted;
  if (threaded && split.threads != asked_threads) {
    adjusted = given;
    adjusted.tank.params = threaded->with_threads(split.threads);
  }
  const RollScene& scene = threaded && split.threads != asked_threads ? adjusted : given;
  if (!omegas.empty() && (asked_threads > 1 || split.changed))
    std::fprintf(stderr,
                 "slosh: %zu frequencies on %d cores: %d at once x %d tank threads each (asked: %d at once x %d)\n",
                 omegas.size(), cores, split.jobs, split.threads, std::min<int>(std::max(1, jobs), omegas.size()),
                 asked_threads);
  jobs = split.jobs;
  std::vector<SweepPoint> out(omegas.size());
  std::vector<std::exception_ptr> errors(omegas.size());
  std::atomic<std::size_t> next{0};
  std::mutex report;
  auto worker = [&] {
    for (std::size_t i = next++; i < omegas.size(); i = next++) {
      try {
        if (scene.tank_output.empty()) {
          out[i] = sweep_point(scene, omegas[i]);
        } else {  // each frequency's tank files in a folder of its own
          RollScene own = scene;
          char sub[32];
          std::snprintf(sub, sizeof sub, "/omega_%02zu", i);
          own.tank_output += sub;
          out[i] = sweep_point(own, omegas[i]);
        }
        std::lock_guard<std::mutex> lock(report);
        if (progress) progress(i, out[i]);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(omegas.size())));
  if (n == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int k = 0; k < n; ++k) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);  // the first failing frequency, in frequency order
  return out;
}

}  // namespace slosh
