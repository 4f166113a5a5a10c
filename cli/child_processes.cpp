#include "cli/child_processes.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace sinew::cli {

namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  size_t index;
  pid_t pid;
  int pipe;  // read end; -1 once the child closed its end
  Clock::time_point started, deadline;
  ChildOutcome outcome;
};

// Starts one command with its standard output and error on a new pipe; false if it cannot.
bool start(const std::vector<std::string>& command, Running& r) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    r.outcome.startError = std::strerror(errno);
    return false;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<char*> argv;
  for (const auto& word : command) argv.push_back(const_cast<char*>(word.c_str()));
  argv.push_back(nullptr);
  int status = posix_spawnp(&r.pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (status != 0) {
    close(fds[0]);
    r.outcome.startError = command[0] + ": " + std::strerror(status);
    return false;
  }
  r.pipe = fds[0];
  return true;
}

// Reads what is there, keeping at most `kept` bytes (ChildLimits); closes the pipe at end of file.
void drain(Running& r, size_t kept) {
  char buffer[65536];
  ssize_t n = read(r.pipe, buffer, sizeof buffer);
  if (n > 0) {
    std::string& output = r.outcome.output;
    output.append(buffer, static_cast<size_t>(n));
    if (output.size() > kept) output.erase(kept - kept / 4, output.size() - kept);
  } else if (n == 0 || errno != EINTR) {
    close(r.pipe);
    r.pipe = -1;
  }
}

// Waits for the child once its output has ended (or it was killed) and fills in its status.
void reap(Running& r) {
  int status = 0;
  rusage usage{};
  while (wait4(r.pid, &status, 0, &usage) < 0 && errno == EINTR) {}
  r.outcome.exitStatus = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.outcome.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  r.outcome.peakMemoryKB = usage.ru_maxrss;
  r.outcome.seconds = std::chrono::duration<double>(Clock::now() - r.started).count();
}

}  // namespace

void runInParallel(const std::vector<std::vector<std::string>>& commands, int jobs, const ChildLimits& limits,
                   const std::function<void(size_t, ChildOutcome&&)>& done) {
  std::vector<Running> running;
  size_t next = 0;
  auto limit = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.timeoutSeconds));
  while (next < commands.size() || !running.empty()) {
    while (next < commands.size() && static_cast<int>(running.size()) < std::max(jobs, 1)) {
      Running r{next, -1, -1, Clock::now(), Clock::now() + limit, {}};
      if (start(commands[next], r)) running.push_back(std::move(r));
      else done(next, std::move(r.outcome));
      ++next;
    }
    if (running.empty()) continue;
    std::vector<pollfd> fds;
    for (const auto& r : running) fds.push_back({r.pipe, POLLIN, 0});
    poll(fds.data(), fds.size(), 100);
    for (size_t i = running.size(); i-- > 0;) {
      Running& r = running[i];
      if (fds[i].revents) drain(r, limits.keptOutputBytes);
      if (r.pipe >= 0 && Clock::now() > r.deadline) {
        kill(r.pid, SIGKILL);
        r.outcome.timedOut = true;
        close(r.pipe);
        r.pipe = -1;
      }
      if (r.pipe >= 0) continue;
      reap(r);
      done(r.index, std::move(r.outcome));
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
}

}  // namespace sinew::cli
