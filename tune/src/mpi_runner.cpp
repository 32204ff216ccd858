#include "pbs/tune/mpi_runner.h"

#include <mpi.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <thread>

#include "pbs/core/error.h"

namespace pbs::tune {

namespace {

constexpr int kTagJob = 1, kTagStop = 2, kTagResult = 3;
using Clock = std::chrono::steady_clock;

void SendText(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string ReceiveText(int from, int tag, MPI_Status* status) {
  MPI_Status probe;
  MPI_Probe(from, tag, MPI_COMM_WORLD, &probe);
  int size = 0;
  MPI_Get_count(&probe, MPI_CHAR, &size);
  std::string text(static_cast<std::size_t>(size), '\0');
  MPI_Recv(text.data(), size, MPI_CHAR, probe.MPI_SOURCE, probe.MPI_TAG, MPI_COMM_WORLD, status);
  return text;
}

/// Rank 0's runner: one match at a time per worker rank.
class MpiRunner : public Runner {
 public:
  MpiRunner(int size, double timeout_s, std::ostream& log)
      : workers_(size - 1), timeout_s_(timeout_s), log_(log) {
    for (int r = 1; r < size; ++r) workers_[r - 1].rank = r;
  }

  int parallelism() const override { return static_cast<int>(workers_.size()); }

  std::vector<MatchResult> Run(const std::vector<MatchJob>& jobs, const Progress& progress,
                               const std::atomic<bool>& stop) override {
    ++batch_;
    std::vector<MatchResult> results(jobs.size());
    std::vector<bool> done(jobs.size(), false);
    std::deque<std::size_t> queue;
    for (std::size_t i = 0; i < jobs.size(); ++i) queue.push_back(i);
    std::size_t finished = 0;
    std::string error;
    while (finished < jobs.size()) {
      // Hand out work to idle workers (not after a stop or an error: then only collect).
      if (!stop && error.empty())
        for (Worker& w : workers_) {
          while (!queue.empty() && done[queue.front()]) queue.pop_front();
          if (w.busy || w.suspect || queue.empty()) continue;
          const std::size_t i = queue.front();
          queue.pop_front();
          const Json msg = {{"batch", batch_}, {"index", i}, {"job", MatchJobToJson(jobs[i])}};
          SendText(msg.dump(), w.rank, kTagJob);
          w.busy = true;
          w.batch = batch_;
          w.index = i;
          w.since = Clock::now();
        }
      bool any_busy = false;
      for (const Worker& w : workers_) any_busy |= w.busy;
      if (!any_busy && (stop || !error.empty())) break;
      if (!any_busy && queue.empty()) break;  // cannot happen: every job is queued or done
      if (!any_busy) {
        bool alive = false;
        for (const Worker& w : workers_) alive |= !w.suspect;
        if (!alive) throw Error("pbs tune: every worker rank stopped answering");
      }
      // Collect what arrived.
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &status);
      if (flag) {
        const std::string text = ReceiveText(status.MPI_SOURCE, kTagResult, &status);
        Worker& w = workers_[status.MPI_SOURCE - 1];
        w.busy = false;
        if (w.suspect) {
          w.suspect = false;
          log_ << "\nrank " << w.rank << " answers again\n";
        }
        const Json msg = Json::parse(text);
        if (msg.at("batch").get<long>() != batch_) continue;  // a late answer of an old batch
        const std::size_t i = msg.at("index").get<std::size_t>();
        if (msg.contains("error")) {
          if (error.empty())
            error = "rank " + std::to_string(w.rank) + ": " + msg.at("error").get<std::string>();
          continue;
        }
        if (!done[i]) {
          results[i] = MatchResultFromJson(msg.at("result"));
          done[i] = true;
          ++finished;
          if (progress) progress(finished);
        }
        continue;
      }
      // A worker that has not answered in time: its match goes to another one.
      const auto now = Clock::now();
      for (Worker& w : workers_)
        if (w.busy && !w.suspect &&
            std::chrono::duration<double>(now - w.since).count() > timeout_s_) {
          w.suspect = true;
          if (w.batch == batch_ && !done[w.index]) {
            queue.push_front(w.index);
            log_ << "\nrank " << w.rank << " did not answer in " << timeout_s_
                 << " s: its match (seed " << jobs[w.index].seed << ") is played again elsewhere\n";
          }
        }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (!error.empty()) throw Error(error);
    if (finished != jobs.size()) return {};
    return results;
  }

  /// Whether a worker has stopped answering (and not come back).
  bool lost_workers() const {
    for (const Worker& w : workers_)
      if (w.suspect) return true;
    return false;
  }

  /// Tells every worker to stop, and whether to leave without MPI_Finalize (which waits for
  /// every rank, a dead one too). A dead worker never reads it: the message is small enough to
  /// be sent without it.
  void StopWorkers(int skip_finalize) {
    for (const Worker& w : workers_) {
      MPI_Request r;
      MPI_Isend(&skip_finalize, 1, MPI_INT, w.rank, kTagStop, MPI_COMM_WORLD, &r);
      MPI_Request_free(&r);
    }
  }

 private:
  struct Worker {
    int rank = 0;
    bool busy = false, suspect = false;
    long batch = 0;
    std::size_t index = 0;
    Clock::time_point since;
  };
  std::vector<Worker> workers_;
  double timeout_s_;
  std::ostream& log_;
  long batch_ = 0;
};

/// Returns whether to leave without MPI_Finalize.
bool RunWorker(const PlayerSetup& setup, int rank) {
  const std::string name = "rank-" + std::to_string(rank);
  MatchPlayer player(setup, name);
  {
    // Its process id, for people (and the test) who want to find one worker.
    std::filesystem::create_directories(setup.work_dir + "/" + name);
    std::ofstream(setup.work_dir + "/" + name + "/pid") << getpid() << "\n";
  }
  for (;;) {
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kTagStop) {
      int skip_finalize = 0;
      MPI_Recv(&skip_finalize, 1, MPI_INT, 0, kTagStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return skip_finalize != 0;
    }
    const Json msg = Json::parse(ReceiveText(0, kTagJob, &status));
    Json answer = {{"batch", msg.at("batch")}, {"index", msg.at("index")}};
    try {
      answer["result"] = MatchResultToJson(player.Play(MatchJobFromJson(msg.at("job"))));
    } catch (const std::exception& e) {
      answer["error"] = e.what();
    }
    SendText(answer.dump(), 0, kTagResult);
  }
}

}  // namespace

bool StartedByMpiLauncher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "SLURM_NTASKS"})
    if (const char* s = std::getenv(v)) {
      if (std::string(v) == "PMIX_RANK") return true;
      if (std::atoi(s) > 1) return true;
    }
  return false;
}

int RunMpiTune(const TuningSpec& spec, const StrategyConfig& start, const TuneOptions& options,
               const PlayerSetup& setup, double worker_timeout_s, const std::atomic<bool>& stop,
               std::ostream& log) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  // A rank that dies must not take rank 0 with it (with `mpirun --enable-recovery`).
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size < 2) {
    MPI_Finalize();
    throw Error(
        "pbs tune --mpi: rank 0 searches and the others play: start at least 2 ranks "
        "(mpirun -np 3 ...), or use --jobs N on one machine");
  }
  int status = 0;
  bool skip_finalize = false;
  if (rank == 0) {
    MpiRunner runner(size, worker_timeout_s, log);
    log << "pbs tune: " << spec.params.size() << " parameters from " << spec.file << ", "
        << size - 1 << " worker ranks\n";
    try {
      const TuneResult r = RunTuner(spec, start, options, runner, stop, log);
      status = r.interrupted ? 130 : 0;
    } catch (...) {
      runner.StopWorkers(1);
      throw;  // main() prints it; the process ends without MPI_Finalize
    }
    skip_finalize = runner.lost_workers();
    runner.StopWorkers(skip_finalize ? 1 : 0);
    if (skip_finalize)
      log << "a worker rank was lost: leaving without MPI_Finalize (it would wait for it)\n";
  } else {
    skip_finalize = RunWorker(setup, rank);
  }
  if (skip_finalize) {
    log.flush();
    std::fflush(nullptr);
    std::_Exit(status);
  }
  MPI_Finalize();
  return status;
}

}  // namespace pbs::tune
