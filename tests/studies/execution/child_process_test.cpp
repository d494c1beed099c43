// studies/execution/child_process: a child is started from an argument vector (no shell), waited
// for with its exit status or signal, reported when it cannot start, and ended with what it forked
// by end_child_processes; SIGINT reaches the waiting process.
#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "usvtrack/studies/execution/child_process.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

// Whether pid is gone (or a zombie nobody reaps: dead all the same), waiting up to 5 s.
bool gone(pid_t pid) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < give_up) {
    if (::kill(pid, 0) != 0) return true;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    std::getline(stat, line);
    const std::size_t close = line.rfind(')');
    if (close != std::string::npos && close + 2 < line.size() && line[close + 2] == 'Z') return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

pid_t pid_in(const fs::path& file) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < give_up) {
    const std::string text = read_text(file);
    if (!text.empty() && text.back() == '\n') return static_cast<pid_t>(std::stol(text));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return -1;
}

std::atomic<int> interrupts{0};
extern "C" void count_interrupt(int) { interrupts.fetch_add(1); }

}  // namespace

TEST_CASE("a child's exit status, signal and output are reported, and its arguments reach it as they are") {
  const fs::path log = scratch_path("child-output.log");
  // No shell between: the quotes, the space and the dollar sign arrive as written.
  const ChildResult echoed = run_child_process("printf", {"%s|", "-dash", "a b", "$HOME"}, log.string());
  CHECK(echoed.ok());
  CHECK(read_text(log) == "-dash|a b|$HOME|");
  const ChildResult failed = run_child_process("/bin/sh", {"-c", "echo oops >&2; exit 3"}, log.string());
  CHECK(failed.ended == ChildResult::Ended::exited);
  CHECK(failed.status == 3);
  CHECK(failed.describe() == "exited with status 3");
  CHECK(read_text(log) == "oops\n");  // stderr too, and the file truncated
  const ChildResult killed = run_child_process("/bin/sh", {"-c", "kill -TERM $$"}, "");
  CHECK(killed.ended == ChildResult::Ended::signalled);
  CHECK(killed.signal == SIGTERM);
  CHECK_THAT(killed.describe(), Catch::Contains("ended by signal 15"));
}

TEST_CASE("a program that cannot start is a result that says why, not an exception") {
  const ChildResult missing = run_child_process("/no/such/program", {}, "");
  CHECK(missing.ended == ChildResult::Ended::not_started);
  CHECK_THAT(missing.describe(), Catch::Contains("could not start") && Catch::Contains("/no/such/program"));
  const ChildResult not_in_path = run_child_process("no-such-program-of-usvtrack", {}, "");
  CHECK(not_in_path.ended == ChildResult::Ended::not_started);
  CHECK_THAT(not_in_path.error, Catch::Contains("in PATH"));
  const ChildResult no_log = run_child_process("/bin/true", {}, "/no/such/folder/log");
  CHECK(no_log.ended == ChildResult::Ended::not_started);
  CHECK_THAT(no_log.error, Catch::Contains("/no/such/folder/log"));
  CHECK(path_argument("-dash") == "./-dash");
  CHECK(path_argument("/abs/-x") == "/abs/-x");
  CHECK(path_argument("rel/x") == "rel/x");
}

TEST_CASE("end_child_processes kills a running child and what it forked, and its waiter returns at once") {
  const fs::path pids = scratch_path("child-pids");
  // A script that forks a worker, as plot.py --jobs does, and both wait far longer than the test.
  const std::string script = "sleep 60 & echo $! > '" + pids.string() + ".worker'; echo $$ > '" + pids.string() +
                             ".script'; wait";
  ChildResult ended;
  std::thread waiter([&] { ended = run_child_process("/bin/sh", {"-c", script}, ""); });
  const pid_t shell = pid_in(pids.string() + ".script"), worker = pid_in(pids.string() + ".worker");
  REQUIRE(shell > 0);
  REQUIRE(worker > 0);
  const auto start = std::chrono::steady_clock::now();
  end_child_processes();
  waiter.join();
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(5));
  CHECK(ended.ended == ChildResult::Ended::signalled);
  CHECK(gone(shell));
  CHECK(gone(worker));
}

TEST_CASE("SIGINT reaches the process while it waits for a child (std::system ignored it)") {
  struct sigaction mine {}, saved {};
  mine.sa_handler = count_interrupt;
  sigemptyset(&mine.sa_mask);
  mine.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &mine, &saved);
  interrupts = 0;
  std::thread signaller([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ::kill(::getpid(), SIGINT);
  });
  const ChildResult slept = run_child_process("sleep", {"0.5"}, "");
  signaller.join();
  ::sigaction(SIGINT, &saved, nullptr);
  CHECK(interrupts.load() == 1);
  // The child has a process group of its own: a Ctrl-C meant for usvtrack does not kill it first.
  CHECK(slept.ok());
}
