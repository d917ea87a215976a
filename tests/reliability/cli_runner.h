#pragma once
// Runs the built `sphereguard` binary (SPHEREGUARD_CLI, set by tests/reliability/CMakeLists)
// without a shell, so that arguments need no quoting and the exit code is the program's own.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "sphereguard/common/atomic_file.h"

extern char** environ;

namespace sg::test {

inline std::filesystem::path cliBinary() { return SPHEREGUARD_CLI; }

// Starts `sphereguard args...` with its stdout and stderr going to the given files (or,
// when `stdout_fd` >= 0, stdout to that descriptor), in `working_dir` (empty: this process's
// working folder). Returns the child's pid.
inline pid_t spawnCli(const std::vector<std::string>& args, const std::filesystem::path& stdout_file,
                      const std::filesystem::path& stderr_file, int stdout_fd = -1,
                      const std::filesystem::path& working_dir = {}) {
  std::vector<std::string> argv_storage{cliBinary().string()};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (stdout_fd >= 0)
    posix_spawn_file_actions_adddup2(&actions, stdout_fd, STDOUT_FILENO);
  else
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (!working_dir.empty()) posix_spawn_file_actions_addchdir_np(&actions, working_dir.c_str());  // after the opens
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + argv_storage[0]);
  return pid;
}

struct CliResult {
  int exit_code = -1;   // -1: killed by a signal (a crash)
  int signal = 0;
  std::string stdout_text, stderr_text;
};

// Runs to the end; `log_stem` + ".stdout" / ".stderr" keep what it printed.
inline CliResult runCli(const std::vector<std::string>& args, const std::filesystem::path& log_stem,
                        const std::filesystem::path& working_dir = {}) {
  const std::filesystem::path out = log_stem.string() + ".stdout", err = log_stem.string() + ".stderr";
  const pid_t pid = spawnCli(args, out, err, -1, working_dir);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  CliResult result;
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  result.stdout_text = readFile(out);
  result.stderr_text = readFile(err);
  return result;
}

}  // namespace sg::test
