#include "case_pool.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>

extern char** environ;

namespace railvbi::app {
namespace {

double NowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Starts one job with its output in its log; -1 when it could not be started.
pid_t Start(const ProcessJob& job) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, job.log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    if (FILE* log = std::fopen(job.log_path.c_str(), "a")) {
      std::fprintf(log, "cannot start %s (error %d)\n", argv[0], error);
      std::fclose(log);
    }
    return -1;
  }
  return pid;
}

}  // namespace

void RunProcesses(const std::vector<ProcessJob>& jobs, int parallel,
                  const std::function<void(size_t, const ProcessOutcome&)>& finished) {
  std::map<pid_t, std::pair<size_t, double>> running;  // pid -> job, start time
  size_t next = 0;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      const double start = NowSeconds();
      const pid_t pid = Start(jobs[next]);
      if (pid < 0) {
        finished(next, {127, 0.0});
      } else {
        running[pid] = {next, start};
      }
      ++next;
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    const auto it = running.find(pid);
    if (pid < 0 || it == running.end()) continue;  // interrupted, or not one of ours
    ProcessOutcome outcome;
    outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    outcome.wall_s = NowSeconds() - it->second.second;
    const size_t index = it->second.first;
    running.erase(it);
    finished(index, outcome);
  }
}

}  // namespace railvbi::app
