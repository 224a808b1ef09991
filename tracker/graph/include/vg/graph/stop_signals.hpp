#pragma once
// Clean shutdown on SIGINT/SIGTERM. The installed handler only sets a flag and writes the
// signal number to a self-pipe (both async-signal-safe); a watcher thread reads the pipe and
// calls on_signal outside signal context. The previous handlers are restored on destruction.
// One instance at a time per process (a second one throws std::logic_error).
#include <atomic>
#include <functional>
#include <thread>

namespace vg::graph {

class StopSignals {
 public:
  explicit StopSignals(std::function<void(int signo)> on_signal);
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The last SIGINT/SIGTERM received while an instance was installed, 0 if none.
  static int last_signal() noexcept;

 private:
  void watch(std::stop_token st);
  std::function<void(int)> on_signal_;
  int pipe_[2]{-1, -1};
  std::jthread watcher_;
};

}  // namespace vg::graph
