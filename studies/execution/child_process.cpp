#include "usvtrack/studies/execution/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string.h>

extern char** environ;

namespace usv {

namespace {

// The children being waited for, where end_child_processes (called from a signal handler) finds
// them: lock-free atomics are the only shared state a handler may touch. 0: a free slot.
std::array<std::atomic<pid_t>, 64> running{};
static_assert(std::atomic<pid_t>::is_always_lock_free);

int take_slot(pid_t pid) {
  for (std::size_t i = 0; i < running.size(); ++i) {
    pid_t free = 0;
    if (running[i].compare_exchange_strong(free, pid)) return static_cast<int>(i);
  }
  return -1;  // more children at once than slots: PR_SET_PDEATHSIG still ends each with usvtrack
}

bool executable_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

// The program's path: as given when it has a '/', else the first match in PATH (looked up here,
// since after fork the child may call nothing that allocates).
std::string find_program(const std::string& program) {
  if (program.find('/') != std::string::npos) return program;
  const char* path = std::getenv("PATH");
  const std::string folders = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t at = 0;
  while (at <= folders.size()) {
    const std::size_t end = std::min(folders.find(':', at), folders.size());
    const std::string folder = end > at ? folders.substr(at, end - at) : std::string(".");
    if (executable_file(folder + "/" + program)) return folder + "/" + program;
    at = end + 1;
  }
  return "";
}

std::string error_text(int code) { return std::strerror(code); }

// What the child does between fork and exec: async-signal-safe calls only (the parent's other
// threads may have held any lock at the fork). Never returns.
[[noreturn]] void become(const char* path, char* const* argv, int in, int out, int report, pid_t parent) {
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  // usvtrack's handlers must not run here (one removes the parent's temporary files).
  for (int s = 1; s < NSIG; ++s)
    if (s != SIGKILL && s != SIGSTOP) ::sigaction(s, &default_action, nullptr);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);  // usvtrack died before the line above
  ::setpgid(0, 0);  // its own group, so that what it forks is killed with it
  ::dup2(in, STDIN_FILENO);
  ::dup2(out, STDOUT_FILENO);
  ::dup2(out, STDERR_FILENO);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::execve(path, argv, environ);
  const int code = errno;
  [[maybe_unused]] const ssize_t n = ::write(report, &code, sizeof code);
  ::_exit(127);
}

}  // namespace

std::string ChildResult::describe() const {
  switch (ended) {
    case Ended::exited: return "exited with status " + std::to_string(status);
    case Ended::signalled: return "ended by signal " + std::to_string(signal) + " (" + ::strsignal(signal) + ")";
    case Ended::not_started: break;
  }
  return "could not start: " + error;
}

std::string path_argument(const std::string& path) { return !path.empty() && path[0] == '-' ? "./" + path : path; }

ChildResult run_child_process(const std::string& program, const std::vector<std::string>& args,
                              const std::string& output_path) {
  ChildResult result;
  const std::string path = find_program(program);
  if (path.empty()) {
    result.error = "no program '" + program + "' in PATH";
    return result;
  }
  const int out = output_path.empty() ? ::open("/dev/null", O_WRONLY | O_CLOEXEC)
                                      : ::open(output_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0) {
    result.error = "cannot open '" + output_path + "' for its output: " + error_text(errno);
    return result;
  }
  const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  int report[2] = {-1, -1};  // the child writes errno here when exec fails; closed by a successful exec
  if (in < 0 || ::pipe2(report, O_CLOEXEC) != 0) {
    result.error = "cannot prepare it: " + error_text(errno);
    ::close(out);
    if (in >= 0) ::close(in);
    return result;
  }
  std::vector<std::string> words{path};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  // No signal is handled in this thread between the fork and the child's handlers being reset.
  sigset_t all, saved;
  sigfillset(&all);
  ::pthread_sigmask(SIG_SETMASK, &all, &saved);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) become(path.c_str(), argv.data(), in, out, report[1], parent);
  const int fork_error = errno;
  const int slot = pid > 0 ? take_slot(pid) : -1;
  if (pid > 0) ::setpgid(pid, pid);  // as the child does, whichever runs first
  ::pthread_sigmask(SIG_SETMASK, &saved, nullptr);
  ::close(out);
  ::close(in);
  ::close(report[1]);
  if (pid < 0) {
    ::close(report[0]);
    result.error = "fork failed: " + error_text(fork_error);
    return result;
  }
  int exec_error = 0;
  ssize_t n = 0;
  while ((n = ::read(report[0], &exec_error, sizeof exec_error)) < 0 && errno == EINTR) {
  }
  ::close(report[0]);

  // Waited for without being reaped, so that its pid is not reused while the slot still names it.
  siginfo_t info {};
  int waited = 0;
  while ((waited = ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT)) != 0 && errno == EINTR) {
  }
  const int wait_error = errno;
  pid_t expected = pid;
  if (slot >= 0 && !running[static_cast<std::size_t>(slot)].compare_exchange_strong(expected, 0)) {
    // end_child_processes took it: the process is ending at once, and it reaps the child.
    result.ended = ChildResult::Ended::signalled;
    result.signal = SIGKILL;
    return result;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (waited != 0) {
    result.error = "waiting for it failed: " + error_text(wait_error);
    return result;
  }
  if (n > 0) {
    result.error = "cannot run '" + path + "': " + error_text(exec_error);
    return result;
  }
  if (WIFEXITED(status)) {
    result.ended = ChildResult::Ended::exited;
    result.status = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.ended = ChildResult::Ended::signalled;
    result.signal = WTERMSIG(status);
  }
  return result;
}

void end_child_processes() noexcept {
  for (auto& slot : running) {
    const pid_t pid = slot.exchange(0);
    if (pid <= 0) continue;
    ::kill(-pid, SIGKILL);  // its group: the script and the workers it forked
    ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

}  // namespace usv
