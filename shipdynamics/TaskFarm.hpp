#pragma once
// The frequencies of a sweep as an MPI task farm (issue 15; compiled only
// when CMake finds MPI and SLOSH_MPI is on). Every rank runs the same
// command (SPMD: each loads the scene itself); in run_sweep rank 0 hands out
// frequency indices one at a time as ranks ask (dynamic scheduling: costs
// differ a lot with early stopping and resonance), runs frequencies itself
// on a second thread meanwhile, and gathers every point, exactly
// (SweepRecord.hpp), so rank 0 writes the files of a serial run. The other
// ranks write nothing (SweepSource::writes_results). If a rank dies, mpirun
// (or srun) ends the job; rank 0, told to stop (SIGTERM), reports on stderr
// the tasks it has not received and which rank held each: the farm keeps
// that report (unfinished_tasks_report) and the command's interrupt handling
// prints it (apps/Signals.hpp). MPI's own threads start with SIGINT and
// SIGTERM blocked, so no other thread can take the signal.

#include "shipdynamics/Sweep.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace slosh {

/// True when this process was started by mpirun or srun (OpenMPI, PMI or
/// PMIx environment) as one of more than one ranks; MPI is then initialised
/// (once, finalised at exit).
bool mpi_launched();

/// While a farm runs on rank 0: the tasks not yet received, one line each
/// with the rank that holds it ("slosh: the MPI job was stopped before rank 0
/// received every task; missing: ..."); empty otherwise. Thread-safe.
std::string unfinished_tasks_report();

/// The task farm as a sweep source (call after mpi_launched() said true).
std::shared_ptr<SweepSource> make_task_farm();

/// True on rank 0 (the one that writes the files).
bool mpi_rank0();

using TaskRunner = std::function<std::string(std::size_t)>;                 ///< task i's result, as exact bytes
using TaskProgress = std::function<void(std::size_t, const std::string&)>;  ///< rank 0, as task i arrives
using TaskDescription = std::function<std::string(std::size_t)>;            ///< task i in words ("omega 6.14 rad/s")

/// Any command's independent tasks 0..n-1 as the farm (what the sweep source
/// uses; compare and forced too): every rank calls it alike; rank 0 hands
/// out the indices, runs tasks itself meanwhile and returns every task's
/// bytes in order (progress called as each arrives); a worker returns an
/// empty vector. The first failing task's error is rethrown on rank 0 (in
/// task order). describe names the tasks a stopped job had not delivered.
std::vector<std::string> farm_tasks(std::size_t n, const TaskRunner& run, const TaskProgress& progress,
                                    const TaskDescription& describe);

}  // namespace slosh
