#include "pbs/tune/evaluate.h"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "pbs/core/cpu_time.h"
#include "pbs/core/error.h"
#include "pbs/core/plugin_host.h"
#include "pbs/sim/opponents.h"

namespace pbs::tune {

int MatchResult::Points() const {
  return goals_for > goals_against ? 3 : goals_for == goals_against ? 1 : 0;
}

Json MatchJobToJson(const MatchJob& job) {
  return {{"ours_id", job.ours_id},
          {"ours", job.ours},
          {"opponent", sim::ToString(job.opponent)},
          {"theirs_id", job.theirs_id},
          {"theirs", job.theirs},
          {"seed", job.seed},
          {"duration_s", job.duration_s}};
}

MatchJob MatchJobFromJson(const Json& j) {
  MatchJob job;
  job.ours_id = j.at("ours_id").get<std::string>();
  job.ours = j.at("ours").get<std::vector<double>>();
  const auto kind = sim::OpponentKindFromName(j.at("opponent").get<std::string>());
  if (!kind) throw Error("match job: unknown opponent " + j.at("opponent").dump());
  job.opponent = *kind;
  job.theirs_id = j.at("theirs_id").get<std::string>();
  job.theirs = j.at("theirs").get<std::vector<double>>();
  job.seed = j.at("seed").get<std::uint32_t>();
  job.duration_s = j.at("duration_s").get<double>();
  return job;
}

Json MatchResultToJson(const MatchResult& r) {
  return {{"goals_for", r.goals_for},
          {"goals_against", r.goals_against},
          {"cpu_s", r.cpu_s},
          {"wall_s", r.wall_s}};
}

MatchResult MatchResultFromJson(const Json& j) {
  MatchResult r;
  r.goals_for = j.at("goals_for").get<int>();
  r.goals_against = j.at("goals_against").get<int>();
  r.cpu_s = j.at("cpu_s").get<double>();
  r.wall_s = j.at("wall_s").get<double>();
  return r;
}

Score Objective(const std::vector<MatchResult>& results) {
  Score s;
  s.matches = static_cast<int>(results.size());
  if (results.empty()) return s;
  for (const MatchResult& r : results) {
    s.goal_difference += r.GoalDifference();
    s.points += r.Points();
  }
  s.goal_difference /= s.matches;
  s.points /= s.matches;
  s.fitness = -(s.goal_difference + s.points / 1000.0);
  return s;
}

struct MatchPlayer::Impl {
  PlayerSetup setup;
  std::string dir;
  std::unique_ptr<CandidateWriter> writer;
  PluginHost host;
  std::map<std::string, StrategyConfig> configs;  // by candidate id

  const StrategyConfig& ConfigOf(const std::string& id, const std::vector<double>& values) {
    auto it = configs.find(id);
    if (it != configs.end()) return it->second;
    if (configs.size() > 64) configs.clear();  // old generations' candidates
    std::string folder = id;
    for (char& c : folder)
      if (c == '/' || c == '\\') c = '_';
    return configs.emplace(id, writer->Write(values, dir + "/" + folder)).first->second;
  }
};

MatchPlayer::MatchPlayer(const PlayerSetup& setup, const std::string& name)
    : impl_(std::make_unique<Impl>()) {
  impl_->setup = setup;
  impl_->dir = setup.work_dir + "/" + name;
  impl_->writer = std::make_unique<CandidateWriter>(*setup.spec, setup.start);
  setup.prepare_host(impl_->host, setup.start);
  impl_->host.LoadAll();
}

MatchPlayer::~MatchPlayer() = default;

MatchResult MatchPlayer::Play(const MatchJob& job) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = ThreadCpuSeconds();
  sim::MatchOptions o;
  o.seed = job.seed;
  o.duration_s = job.duration_s;
  o.opponent = job.opponent;
  o.ours = impl_->ConfigOf(job.ours_id, job.ours);
  o.theirs =
      job.opponent == sim::OpponentKind::kPbs ? impl_->ConfigOf(job.theirs_id, job.theirs) : o.ours;
  sim::Match match(o, impl_->host, impl_->host);
  match.Run();
  MatchResult r;
  r.goals_for = match.stats().teams[0].goals;
  r.goals_against = match.stats().teams[1].goals;
  r.cpu_s = ThreadCpuSeconds() - cpu0;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

LocalRunner::LocalRunner(const PlayerSetup& setup, int threads) {
  if (threads < 1) throw Error("--jobs: expected at least 1, got " + std::to_string(threads));
  // Built one after the other on this thread: plugin libraries are loaded here, not in the
  // match threads.
  for (int i = 0; i < threads; ++i)
    players_.push_back(std::make_unique<MatchPlayer>(setup, "thread-" + std::to_string(i)));
}

LocalRunner::~LocalRunner() = default;

std::vector<MatchResult> LocalRunner::Run(const std::vector<MatchJob>& jobs,
                                          const Progress& progress, const std::atomic<bool>& stop) {
  std::vector<MatchResult> results(jobs.size());
  std::mutex mutex;
  std::condition_variable cv;
  std::size_t next = 0, done = 0;
  std::exception_ptr error;
  bool failed = false;
  std::size_t exited = 0;
  const auto work = [&](MatchPlayer& player) {
    for (;;) {
      std::size_t i;
      {
        std::lock_guard lock(mutex);
        if (failed || stop || next >= jobs.size()) break;
        i = next++;
      }
      try {
        MatchResult r = player.Play(jobs[i]);
        std::lock_guard lock(mutex);
        results[i] = r;
        ++done;
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
      cv.notify_all();
    }
    {
      std::lock_guard lock(mutex);
      ++exited;
    }
    cv.notify_all();
  };
  std::vector<std::thread> threads;
  const std::size_t n = std::min(players_.size(), std::max<std::size_t>(jobs.size(), 1));
  for (std::size_t t = 0; t < n; ++t) threads.emplace_back(work, std::ref(*players_[t]));
  {
    std::unique_lock lock(mutex);
    std::size_t reported = 0;
    for (;;) {
      cv.wait_for(lock, std::chrono::milliseconds(500));
      if (done != reported && progress) {
        reported = done;
        lock.unlock();
        progress(reported);
        lock.lock();
      }
      if (exited == n) break;
    }
  }
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  if (done != jobs.size()) return {};
  return results;
}

}  // namespace pbs::tune
