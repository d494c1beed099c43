#pragma once
// The built usvtrack as a child process that a test can signal while it runs: started without a
// shell, its stdout and stderr in a log file, waited for with its exit status or signal.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "tests/studies/cli_test_support.hpp"

extern char** environ;

namespace usv::testing {

using Args = std::vector<std::string>;

// Starts usvtrack with args (no shell), stdout and stderr to log.
inline pid_t spawn_cli(const Args& args, const std::filesystem::path& log) {
  std::vector<std::string> words{USVTRACK_CLI};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);  // the child sees the signals sent to it
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, USVTRACK_CLI, &files, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attributes);
  return rc == 0 ? pid : -1;
}

struct Ended {
  bool exited = false;
  int status = -1;  // exit status, when exited
  int signal = 0;   // the signal that ended it, when not
  std::string output;
};

inline Ended wait_for(pid_t pid, const std::filesystem::path& log) {
  int raw = 0;
  Ended e;
  if (waitpid(pid, &raw, 0) != pid) return e;
  e.exited = WIFEXITED(raw);
  if (e.exited) e.status = WEXITSTATUS(raw);
  if (WIFSIGNALED(raw)) e.signal = WTERMSIG(raw);
  e.output = read_text(log);
  return e;
}

inline Ended run_to_end(const Args& args, const std::filesystem::path& log) {
  const pid_t pid = spawn_cli(args, log);
  if (pid <= 0) return Ended{};
  return wait_for(pid, log);
}

inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Waits until path exists (true), or the child ends or 60 s pass first (false).
inline bool wait_for_path(pid_t pid, const std::filesystem::path& path) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < give_up) {
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) return true;
    int raw = 0;
    if (waitpid(pid, &raw, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

}  // namespace usv::testing
