#include "shipdynamics/TaskFarm.hpp"

#include "shipdynamics/Errors.hpp"
#include "shipdynamics/SweepRecord.hpp"

#include <mpi.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>

namespace slosh {

namespace {

enum Tag : int { kAsk = 1, kTask = 2, kResult = 3, kError = 4 };
constexpr std::uint64_t kStop = ~std::uint64_t{0};
enum ErrorKind : std::uint64_t { kInternal = 0, kScene = 1, kSimulation = 2, kMemory = 3 };

int g_rank = 0, g_size = 1;

// Every rank makes the same run_sweep calls in the same order (SPMD); each
// call's messages carry its number in their tag, so that a rank already in
// the next call (compare: one sweep per scene) is never answered by this one.
int g_epoch = 0;
int tag(Tag t) { return static_cast<int>(t) + 8 * (g_epoch % 4000); }

bool env_set(const char* name) {
  const char* v = std::getenv(name);
  return v && *v;
}

void finalize_at_exit() {
  int done = 0;
  MPI_Finalized(&done);
  if (!done) MPI_Finalize();
}

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

void send(int to, int tag, const std::string& bytes) {
  check(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD), "send");
}

/// Receives the message st announced.
std::string receive(const MPI_Status& st) {
  int n = 0;
  MPI_Get_count(&st, MPI_BYTE, &n);
  std::string buf(static_cast<std::size_t>(n), '\0');
  check(MPI_Recv(buf.data(), n, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "receive");
  return buf;
}

std::string index_bytes(std::uint64_t i) {
  ByteWriter w;
  w.u64(i);
  return w.bytes();
}

/// What run_sweep's serial loop would rethrow, carried as kind and text.
std::string error_bytes(std::uint64_t i, std::exception_ptr e) {
  ByteWriter w;
  w.u64(i);
  try {
    std::rethrow_exception(e);
  } catch (const SceneError& x) {
    w.u64(kScene), w.text(x.what());
  } catch (const SimulationError& x) {
    w.u64(kSimulation), w.text(x.what());
  } catch (const std::bad_alloc&) {
    w.u64(kMemory), w.text("out of memory");
  } catch (const std::exception& x) {
    w.u64(kInternal), w.text(x.what());
  } catch (...) {
    w.u64(kInternal), w.text("unknown exception");
  }
  return w.bytes();
}

std::exception_ptr error_of(std::uint64_t kind, const std::string& text, int rank) {
  const std::string t = text + " (on MPI rank " + std::to_string(rank) + ")";
  switch (kind) {
    case kScene: return std::make_exception_ptr(SceneError(t));
    case kSimulation: return std::make_exception_ptr(SimulationError(t));
    case kMemory: return std::make_exception_ptr(std::bad_alloc());
    default: return std::make_exception_ptr(std::runtime_error(t));
  }
}

// What rank 0 reports if it is told to stop (mpirun or srun ending the job
// after a rank died) before every task came back; read by the command's
// interrupt handling (unfinished_tasks_report), which prints it.
std::mutex g_report_mutex;
std::string g_report;

/// A worker: asks for a task, runs it, sends its bytes back, until told to stop.
void serve(std::size_t n, const TaskRunner& run) {
  send(0, tag(kAsk), index_bytes(n));
  for (;;) {
    MPI_Status st;
    check(MPI_Probe(0, tag(kTask), MPI_COMM_WORLD, &st), "probe");
    const std::string msg = receive(st);
    ByteReader r(msg, "MPI task");
    const std::uint64_t i = r.u64();
    if (i == kStop) break;
    if (i >= n) throw std::logic_error("MPI task farm: task index out of range");
    try {
      ByteWriter w;
      w.u64(i);
      const std::string result = run(i);
      send(0, tag(kResult), w.bytes() + result);
    } catch (...) {
      send(0, tag(kError), error_bytes(i, std::current_exception()));
    }
  }
}

std::vector<std::string> farm(std::size_t n, const TaskRunner& run, const TaskProgress& progress,
                              const TaskDescription& describe) {
  std::vector<std::string> out(n);
  std::vector<std::exception_ptr> errors(n);
  std::vector<int> holder(n, -1);  // the rank running it; -1: not handed out; -2: received
  std::atomic<std::size_t> next{0};
  std::mutex m;  // holder (the local thread sets its own), local_done
  std::deque<std::pair<std::size_t, std::exception_ptr>> local_done;
  std::size_t received = 0;
  int workers_left = g_size - 1;

  auto update_report = [&] {  // under m
    std::string s = "slosh: the MPI job was stopped before rank 0 received every task; missing:";
    for (std::size_t i = 0; i < n; ++i)
      if (holder[i] != -2) {
        char b[64];
        if (holder[i] >= 0)
          std::snprintf(b, sizeof b, " (index %zu, on rank %d)", i, holder[i]);
        else
          std::snprintf(b, sizeof b, " (index %zu, not started)", i);
        s += "\n  " + describe(i) + b;
      }
    s += "\n";
    std::lock_guard<std::mutex> lock(g_report_mutex);
    g_report = std::move(s);
  };
  {
    std::lock_guard<std::mutex> lock(m);
    update_report();
  }
  std::fprintf(stderr, "slosh: MPI task farm, %d ranks (rank 0 runs tasks too), %zu tasks\n", g_size, n);
  // Rank 0 runs tasks on a thread of its own while its main thread serves the others.
  std::thread local([&] {
    for (std::size_t i = next++; i < n; i = next++) {
      {
        std::lock_guard<std::mutex> lock(m);
        holder[i] = 0;
        update_report();
      }
      std::exception_ptr err;
      try {
        out[i] = run(i);
      } catch (...) {
        err = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(m);
      local_done.emplace_back(i, err);
    }
  });
  auto finish = [&](std::size_t i) {  // under m
    holder[i] = -2;
    ++received;
    update_report();
    if (!errors[i] && progress) progress(i, out[i]);
  };
  auto hand_out = [&](int rank) {
    const std::size_t i = next++;
    if (i >= n) {
      send(rank, tag(kTask), index_bytes(kStop));
      --workers_left;
      return;
    }
    {
      std::lock_guard<std::mutex> lock(m);
      holder[i] = rank;
      update_report();
    }
    send(rank, tag(kTask), index_bytes(i));
  };
  while (received < n || workers_left > 0) {
    {
      std::lock_guard<std::mutex> lock(m);
      for (; !local_done.empty(); local_done.pop_front()) {
        errors[local_done.front().first] = local_done.front().second;
        finish(local_done.front().first);
      }
    }
    int flag = 0;
    MPI_Status st;
    for (Tag t : {kResult, kError, kAsk})
      if (!flag) check(MPI_Iprobe(MPI_ANY_SOURCE, tag(t), MPI_COMM_WORLD, &flag, &st), "probe");
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      continue;
    }
    const std::string msg = receive(st);
    ByteReader r(msg, "MPI message from rank " + std::to_string(st.MPI_SOURCE));
    if (st.MPI_TAG == tag(kAsk)) {
      if (r.u64() != n) throw std::runtime_error("rank " + std::to_string(st.MPI_SOURCE) + " has another task list");
    } else {
      const std::uint64_t i = r.u64();
      if (i >= n || holder[i] != st.MPI_SOURCE)
        throw std::runtime_error("rank " + std::to_string(st.MPI_SOURCE) + " sent a task it was not given");
      if (st.MPI_TAG == tag(kResult)) {
        out[i] = msg.substr(8);
      } else {
        const std::uint64_t kind = r.u64();
        errors[i] = error_of(kind, r.text(), st.MPI_SOURCE);
      }
      std::lock_guard<std::mutex> lock(m);
      finish(i);
    }
    hand_out(st.MPI_SOURCE);
  }
  local.join();
  {
    std::lock_guard<std::mutex> lock(m);
    for (; !local_done.empty(); local_done.pop_front()) {
      errors[local_done.front().first] = local_done.front().second;
      finish(local_done.front().first);
    }
  }
  {
    std::lock_guard<std::mutex> lock(g_report_mutex);
    g_report.clear();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);  // the first failing task, in task order (as run_sweep)
  return out;
}

/// A sweep's frequencies as tasks: each point by its exact bytes (SweepRecord.hpp).
class TaskFarm : public SweepSource {
 public:
  bool writes_results() const override { return g_rank == 0; }

  std::vector<SweepPoint> points(const RollScene& scene, const std::vector<double>& omegas, int,
                                 const SweepProgress& progress) override {
    std::vector<SweepPoint> out(omegas.size());
    const std::vector<std::string> bytes = farm_tasks(
        omegas.size(), [&](std::size_t i) { return point_bytes(sweep_point(scene, omegas[i])); },
        [&](std::size_t i, const std::string& b) {
          out[i] = point_from_bytes(b, "MPI result");
          if (progress) progress(i, out[i]);
        },
        [&](std::size_t i) {
          char b[64];
          std::snprintf(b, sizeof b, "omega %.12g rad/s", omegas[i]);
          return std::string(b);
        });
    return out;
  }
};

}  // namespace

bool mpi_launched() {
  static const bool launched = [] {
    if (!(env_set("OMPI_COMM_WORLD_SIZE") || env_set("PMIX_RANK") || env_set("PMI_RANK") || env_set("PMI_SIZE")))
      return false;
    // MPI's own threads (progress, PMIx) start here: they inherit SIGINT and
    // SIGTERM blocked, so a signal always reaches the command's interrupt
    // handling (apps/Signals.hpp), never a thread that would end the process
    // by the default action before the farm's report is printed.
    sigset_t interrupts, before;
    sigemptyset(&interrupts);
    sigaddset(&interrupts, SIGINT);
    sigaddset(&interrupts, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &interrupts, &before);
    int provided = 0;
    const int rc = MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    pthread_sigmask(SIG_SETMASK, &before, nullptr);
    check(rc, "initialisation");
    std::atexit(finalize_at_exit);
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
    return g_size > 1;
  }();
  return launched;
}

std::string unfinished_tasks_report() {
  std::lock_guard<std::mutex> lock(g_report_mutex);
  return g_report;
}

std::shared_ptr<SweepSource> make_task_farm() { return std::make_shared<TaskFarm>(); }

bool mpi_rank0() { return g_rank == 0; }

std::vector<std::string> farm_tasks(std::size_t n, const TaskRunner& run, const TaskProgress& progress,
                                    const TaskDescription& describe) {
  ++g_epoch;
  if (g_rank != 0) {
    serve(n, run);
    return {};
  }
  try {
    return farm(n, run, progress, describe);
  } catch (const std::exception& e) {
    // Workers wait for tasks: end the job rather than leave them hanging.
    std::fprintf(stderr, "slosh: MPI task farm: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
    throw;
  }
}

}  // namespace slosh
