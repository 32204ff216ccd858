// Runs a Source on a worker thread at the robots' rate, so the strategy tick never waits for a
// repaint: after each tick it fills a Frame with what the window asked for and publishes it;
// the window takes the newest frame on its own timer. Everything the window wants done to the
// source (RefBox buttons, manual commands, weight changes, PID) is queued as an action and run
// on the worker between two ticks. Tests drive it without a thread: Step() runs the actions and
// one tick and publishes the frame on the caller's thread.
// No Qt: the window (main_window.h) polls it; the runner does not know about widgets.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "pbs/gui/source.h"

namespace pbs::gui {

class Runner {
 public:
  using Action = std::function<void(Source&)>;

  explicit Runner(std::unique_ptr<Source> source);
  ~Runner();  ///< stops the worker
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  /// Starts the worker: a tick every period_s / speed (speed 0: as fast as it goes).
  void Start();
  void Stop();
  bool running() const { return thread_.joinable(); }
  /// Pause keeps the worker alive but runs no tick (actions still run, and refill the frame).
  void SetPaused(bool paused);
  bool paused() const { return paused_; }
  void SetSpeed(double speed);
  double speed() const { return speed_; }

  /// Without a worker: runs the queued actions, one tick, and publishes its frame. Returns
  /// false once the source is over.
  bool Step();
  /// Without a worker: runs the queued actions and republishes the frame (no tick).
  void Refresh();

  /// Queues `action` for the worker (thread-safe).
  void Post(Action action);
  /// Queues an action after which the source ticks again even if it was over (a replay sought
  /// back from its end).
  void PostRewind(Action action);
  /// One tick while paused (the replay's "step"): with a worker it runs at once on the worker
  /// (thread-safe); without one it is Step().
  void StepOnce();
  /// What the window shows now (thread-safe); the next frame follows it.
  void SetView(const ViewRequest& view);
  ViewRequest view() const;

  /// The newest frame (thread-safe; never null after the first tick or Refresh).
  std::shared_ptr<const Frame> frame() const;
  /// Errors actions threw (pbs::Error messages), oldest first, taken by the call.
  std::vector<std::string> TakeErrors();

  /// The source, for the worker's thread or when no worker runs.
  Source& source() { return *source_; }

 private:
  void Loop();
  void RunActions();
  void Publish();

  std::unique_ptr<Source> source_;
  std::thread thread_;
  std::atomic<bool> stop_{false}, paused_{false}, step_once_{false};
  std::atomic<double> speed_{1.0};
  mutable std::mutex mu_;
  std::condition_variable wake_;
  struct Queued {
    Action action;
    bool rewind = false;
  };
  std::vector<Queued> actions_;
  std::vector<std::string> errors_;
  ViewRequest view_;
  std::shared_ptr<const Frame> frame_;
  std::uint64_t serial_ = 0;
  bool finished_ = false;
};

}  // namespace pbs::gui
