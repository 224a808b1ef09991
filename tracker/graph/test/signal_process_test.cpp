// SIGINT / SIGTERM sent by another process (kill(2), as a terminal or a service manager does)
// to a process whose graph threads are all busy: the graph stops cleanly and the process exits.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

extern char** environ;

namespace {

struct Child {
  pid_t pid{-1};
  int out{-1};
};

Child spawn_child() {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  char* argv[] = {const_cast<char*>(VG_SIGNAL_CHILD), nullptr};
  Child c;
  if (posix_spawn(&c.pid, VG_SIGNAL_CHILD, &actions, nullptr, argv, environ) != 0) c.pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  c.out = fds[0];
  return c;
}

// Reads the child's stdout until `what` appears, EOF, or the deadline.
bool read_until(int fd, std::string& text, const std::string& what, int timeout_ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (text.find(what) == std::string::npos) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        end - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    char buf[256];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) return text.find(what) != std::string::npos;
    text.append(buf, static_cast<std::size_t>(n));
  }
  return true;
}

// waitpid with a deadline; kills the child if it does not exit (a hang is a failure).
int wait_exit(pid_t pid, int timeout_ms) {
  for (int waited = 0; waited < timeout_ms; waited += 5) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return -1;
}

void expect_clean_stop_on(int signo) {
  Child c = spawn_child();
  ASSERT_GT(c.pid, 0) << "cannot start " << VG_SIGNAL_CHILD;
  std::string text;
  ASSERT_TRUE(read_until(c.out, text, "running", 20000)) << text;
  ASSERT_EQ(::kill(c.pid, signo), 0);
  const int status = wait_exit(c.pid, 20000);
  read_until(c.out, text, "items=", 2000);  // the child's last line
  ::close(c.out);
  ASSERT_NE(status, -1) << "the child did not exit after the signal: " << text;
  ASSERT_TRUE(WIFEXITED(status)) << "killed instead of exiting: " << text;
  EXPECT_EQ(WEXITSTATUS(status), 0) << text;
  EXPECT_NE(text.find("stopped signal=" + std::to_string(signo)), std::string::npos) << text;
}

TEST(SignalProcess, SigintFromAnotherProcessStopsTheGraphCleanly) { expect_clean_stop_on(SIGINT); }

TEST(SignalProcess, SigtermFromAnotherProcessStopsTheGraphCleanly) {
  expect_clean_stop_on(SIGTERM);
}

}  // namespace
