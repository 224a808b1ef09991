#pragma once
// A child process started with posix_spawn (safe in a multi-threaded test, unlike fork) that
// is killed and reaped when the object goes away. Its stdout can be read line by line.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace vg::dds::test {

class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int rc = ::posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    if (rc != 0) {
      ::close(fds[0]);
      throw std::runtime_error("cannot start " + argv[0] + ": " + std::to_string(rc));
    }
    out_ = ::fdopen(fds[0], "r");
  }
  ~ChildProcess() {
    kill(SIGKILL);
    wait();
    if (out_) std::fclose(out_);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void kill(int sig) {
    if (pid_ > 0 && !reaped_) ::kill(pid_, sig);
  }
  // Exit status (or 128 + signal).
  int wait() {
    if (pid_ <= 0 || reaped_) return status_;
    int st = 0;
    while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
    reaped_ = true;
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return status_;
  }
  // Next line of the child's stdout without its newline; nullopt at EOF.
  std::optional<std::string> read_line() {
    if (!out_) return std::nullopt;
    std::string line;
    char buf[256];
    while (std::fgets(buf, sizeof buf, out_)) {  // a long line comes in several pieces
      line += buf;
      if (line.back() == '\n') {
        line.pop_back();
        return line;
      }
    }
    if (line.empty()) return std::nullopt;
    return line;  // the last line, without a newline
  }

 private:
  pid_t pid_{-1};
  bool reaped_{false};
  int status_{-1};
  std::FILE* out_{nullptr};
};

}  // namespace vg::dds::test
