// `pbs tune` across machines with MPI (docs/tuning.md, "A lab, a cluster"): every rank runs the
// same command line; rank 0 runs the search and hands matches out, the others play them. A
// match whose worker does not answer within the worker timeout (a dead or unreachable rank) is
// handed to another worker; results depend on the match only, so the search is the same as
// with `--jobs N` on one machine. mpi.h is included only in mpi_runner.cpp.
//
// Not for the search itself (tuner.h).
#pragma once

#include <atomic>
#include <ostream>

#include "pbs/tune/evaluate.h"
#include "pbs/tune/tuner.h"

namespace pbs::tune {

/// True when an MPI launcher (mpirun/mpiexec of OpenMPI, MPICH's Hydra, Slurm's srun) started
/// this process as one of several ranks.
bool StartedByMpiLauncher();

/// Initialises MPI, runs the search on rank 0 and a worker on every other rank, finalises.
/// `worker_timeout_s`: how long rank 0 waits for one match before it plays it elsewhere.
/// Returns the exit status (0; 130 when interrupted). Throws pbs::Error with fewer than 2 ranks.
int RunMpiTune(const TuningSpec& spec, const StrategyConfig& start, const TuneOptions& options,
               const PlayerSetup& setup, double worker_timeout_s, const std::atomic<bool>& stop,
               std::ostream& log);

}  // namespace pbs::tune
