#include "vg/graph/stop_signals.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <string>

namespace vg::graph {

namespace {

std::atomic<int> g_write_fd{-1};
std::atomic<int> g_last_signal{0};
std::atomic<bool> g_installed{false};
struct sigaction g_old_int {};
struct sigaction g_old_term {};

extern "C" void vg_stop_signal_handler(int signo) {
  const int saved_errno = errno;
  g_last_signal.store(signo, std::memory_order_relaxed);
  const int fd = g_write_fd.load(std::memory_order_relaxed);
  if (fd >= 0) {
    const unsigned char byte = static_cast<unsigned char>(signo);
    [[maybe_unused]] const ssize_t n = ::write(fd, &byte, 1);
  }
  errno = saved_errno;
}

[[noreturn]] void fail(const char* what) {
  throw std::runtime_error(std::string("StopSignals: ") + what + ": " + std::strerror(errno));
}

}  // namespace

StopSignals::StopSignals(std::function<void(int)> on_signal) : on_signal_(std::move(on_signal)) {
  if (g_installed.exchange(true)) throw std::logic_error("StopSignals: already installed");
  if (::pipe2(pipe_, O_CLOEXEC | O_NONBLOCK) != 0) {
    g_installed = false;
    fail("pipe2");
  }
  g_last_signal = 0;
  g_write_fd = pipe_[1];
  struct sigaction sa {};
  sa.sa_handler = vg_stop_signal_handler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, &g_old_int);
  ::sigaction(SIGTERM, &sa, &g_old_term);
  watcher_ = std::jthread([this](std::stop_token st) { watch(std::move(st)); });
}

StopSignals::~StopSignals() {
  ::sigaction(SIGINT, &g_old_int, nullptr);
  ::sigaction(SIGTERM, &g_old_term, nullptr);
  g_write_fd = -1;
  watcher_.request_stop();
  const unsigned char wake = 0;  // 0 is no signal: it only wakes the watcher
  [[maybe_unused]] const ssize_t n = ::write(pipe_[1], &wake, 1);
  if (watcher_.joinable()) watcher_.join();
  ::close(pipe_[0]);
  ::close(pipe_[1]);
  g_installed = false;
}

int StopSignals::last_signal() noexcept { return g_last_signal.load(std::memory_order_relaxed); }

void StopSignals::watch(std::stop_token st) {
  while (!st.stop_requested()) {
    pollfd pfd{pipe_[0], POLLIN, 0};
    const int r = ::poll(&pfd, 1, -1);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return;
    unsigned char byte = 0;
    while (::read(pipe_[0], &byte, 1) == 1) {
      if (byte != 0 && on_signal_) on_signal_(static_cast<int>(byte));
    }
  }
}

}  // namespace vg::graph
