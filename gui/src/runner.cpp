#include "pbs/gui/runner.h"

#include <chrono>
#include <exception>

namespace pbs::gui {

Runner::Runner(std::unique_ptr<Source> source) : source_(std::move(source)) {}

Runner::~Runner() {
  Stop();
}

void Runner::Start() {
  if (thread_.joinable()) return;
  stop_ = false;
  thread_ = std::thread([this] { Loop(); });
}

void Runner::Stop() {
  if (!thread_.joinable()) return;
  stop_ = true;
  wake_.notify_all();
  thread_.join();
}

void Runner::SetPaused(bool paused) {
  paused_ = paused;
  wake_.notify_all();
}

void Runner::SetSpeed(double speed) {
  speed_ = speed < 0 ? 0 : speed;
  wake_.notify_all();
}

void Runner::Post(Action action) {
  {
    std::lock_guard lock(mu_);
    actions_.push_back({std::move(action), false});
  }
  wake_.notify_all();
}

void Runner::PostRewind(Action action) {
  {
    std::lock_guard lock(mu_);
    actions_.push_back({std::move(action), true});
  }
  wake_.notify_all();
}

void Runner::StepOnce() {
  if (!thread_.joinable()) {
    Step();
    return;
  }
  step_once_ = true;
  wake_.notify_all();
}

void Runner::SetView(const ViewRequest& view) {
  std::lock_guard lock(mu_);
  view_ = view;
}

ViewRequest Runner::view() const {
  std::lock_guard lock(mu_);
  return view_;
}

std::shared_ptr<const Frame> Runner::frame() const {
  std::lock_guard lock(mu_);
  return frame_;
}

std::vector<std::string> Runner::TakeErrors() {
  std::lock_guard lock(mu_);
  std::vector<std::string> out;
  out.swap(errors_);
  return out;
}

void Runner::RunActions() {
  std::vector<Queued> todo;
  {
    std::lock_guard lock(mu_);
    todo.swap(actions_);
  }
  for (Queued& a : todo) {
    try {
      a.action(*source_);
      if (a.rewind) finished_ = false;
    } catch (const std::exception& e) {
      std::lock_guard lock(mu_);
      errors_.emplace_back(e.what());
    }
  }
}

void Runner::Publish() {
  auto f = std::make_shared<Frame>();
  const ViewRequest v = view();
  source_->Fill(*f, v);
  if (Strategy* s = source_->strategy()) f->skills = s->skills();
  f->serial = ++serial_;
  f->finished = f->finished || finished_;
  std::lock_guard lock(mu_);
  frame_ = std::move(f);
}

bool Runner::Step() {
  RunActions();
  if (!finished_) finished_ = !source_->Step();
  Publish();
  return !finished_;
}

void Runner::Refresh() {
  RunActions();
  Publish();
}

void Runner::Loop() {
  using Clock = std::chrono::steady_clock;
  auto next = Clock::now();
  while (!stop_) {
    const bool had_actions = [&] {
      std::lock_guard lock(mu_);
      return !actions_.empty();
    }();
    if (paused_ && step_once_.exchange(false)) {
      Step();
      continue;
    }
    if (paused_ || finished_) {
      if (had_actions) Refresh();
      std::unique_lock lock(mu_);
      wake_.wait_for(lock, std::chrono::milliseconds(50), [&] {
        return stop_ || !actions_.empty() || step_once_ || (!paused_ && !finished_);
      });
      next = Clock::now();
      continue;
    }
    step_once_ = false;  // playing: a step asked for is this tick
    Step();
    const double speed = speed_;
    if (speed <= 0) continue;  // as fast as it goes
    next += std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(source_->period_s() / speed));
    const auto now = Clock::now();
    if (next < now) {
      next = now;  // late: skip, do not catch up
      continue;
    }
    std::unique_lock lock(mu_);
    wake_.wait_until(lock, next, [&] { return stop_.load(); });
  }
}

}  // namespace pbs::gui
