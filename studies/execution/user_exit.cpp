#include "usvtrack/studies/execution/user_exit.hpp"

#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <charconv>
#include <cmath>
#include <cstring>
#include <mutex>

#include "usvtrack/core/user_code.hpp"
#include "usvtrack/studies/storage/atomic_file.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/storage/output_record.hpp"
#include "usvtrack/studies/storage/write_scope.hpp"

namespace usv {

namespace {

// Lock-free atomics, fixed tables and write(2), unlink(2), rmdir(2) are all the handlers touch:
// they run inside exit() while other threads go on, or inside a signal handler.
std::atomic<bool> ending{false};
std::atomic<bool> watching{false};
static_assert(std::atomic<bool>::is_always_lock_free);

thread_local const RunInProgress* innermost_run = nullptr;
std::atomic<const StudyInProgress*> innermost_study{nullptr};

// The folders of the runs in flight, on every thread, in fixed slots (free 0, being filled 1,
// listed 2), as atomic_file.cpp lists its temporary files: a run that is listed has not been
// journaled, so what it wrote goes when user code ends the process.
constexpr std::size_t run_slots = 64;
constexpr std::size_t run_path_bytes = 4096;
struct RunSlot {
  std::atomic<int> state{0};
  char folder[run_path_bytes] = {};
};
std::array<RunSlot, run_slots> runs_in_flight;

int list_run(const std::string& folder) {
  if (folder.empty() || folder.size() >= run_path_bytes) return -1;
  for (std::size_t i = 0; i < run_slots; ++i) {
    int free_slot = 0;
    if (!runs_in_flight[i].state.compare_exchange_strong(free_slot, 1)) continue;
    std::memcpy(runs_in_flight[i].folder, folder.c_str(), folder.size() + 1);
    runs_in_flight[i].state.store(2);
    return static_cast<int>(i);
  }
  return -1;  // more runs in flight than slots: --resume removes the rest
}

// A message built without allocating.
class Text {
 public:
  Text& operator<<(const char* s) {
    while (s && *s && size_ + 1 < sizeof text_) text_[size_++] = *s++;
    return *this;
  }
  Text& operator<<(const std::string& s) { return *this << s.c_str(); }
  Text& operator<<(long v) {
    char digits[24];
    const auto r = std::to_chars(digits, digits + sizeof digits - 1, v);
    *r.ptr = '\0';
    return *this << digits;
  }
  Text& number_at(double t) {
    char digits[32];
    const auto r = std::to_chars(digits, digits + sizeof digits - 1, t);
    *r.ptr = '\0';
    return *this << " at t = " << digits;
  }
  const char* c_str() {
    text_[size_] = '\0';
    return text_;
  }
  void say() {
    std::size_t done = 0;
    while (done < size_) {
      const ssize_t n = ::write(STDERR_FILENO, text_ + done, size_ - done);
      if (n <= 0) return;
      done += static_cast<std::size_t>(n);
    }
  }

 private:
  char text_[4096];
  std::size_t size_ = 0;
};

// Removes what the runs in flight wrote (their folders are left only when something else is in
// them: the lock of `run --out DIR`).
void remove_runs_in_flight() {
  static constexpr const char* files[] = {"timeseries.csv", "errors.csv", "summary.json", output_record_name,
                                          ".usvtrack-files.tmp"};
  for (auto& slot : runs_in_flight) {
    if (slot.state.load() != 2) continue;
    for (const char* file : files) {
      Text path;
      path << slot.folder << "/" << file;
      ::unlink(path.c_str());
    }
    ::rmdir(slot.folder);
  }
}

// Removes the temporary files open and what the runs in flight wrote. The other threads run on
// until the process ends, so this comes last, right before it ends.
void remove_what_is_unfinished() {
  remove_open_temporary_files();
  remove_runs_in_flight();
}

// Stops the journal and says what happened. `how`: "called exit(0)", "raised SIGSEGV (invalid
// memory access)"; `ends`: how the process ends.
void report(const UserCall& call, const char* how, const char* ends) {
  ending.store(true);
  close_output_writes();  // no file is committed and no journal record written from now on
  Text m;
  const UserCodeOrigin& o = *call.origin;
  m << "\nusvtrack: " << o.kind << " '" << o.name << "' (" << o.source << ") " << how << " in " << call.call;
  if (std::isfinite(call.t)) m.number_at(call.t);
  const RunInProgress* run = innermost_run;
  if (run && !run->label.empty()) {
    m << " during run '" << run->label << "'";
    if (!run->folder.empty()) m << " (folder '" << run->folder << "')";
  } else if (run && !run->folder.empty()) {
    m << " during the run into '" << run->folder << "'";
  }
  m << "; " << ends << ": nothing of that run is kept (its temporary files and what it wrote are removed)";
  if (const StudyInProgress* study = innermost_study.load())
    m << ". The study's finished runs are journaled in '" << study->journal
      << "': the same command with --resume (resume=True from Python) runs the others";
  m << ".\n";
  m.say();
}

// exit() and quick_exit() run their handlers in the thread's ordinary context, so the output
// folders are also left as a stopped command leaves them (studies/storage/output_dir.hpp): a study,
// resumable from its journal, keeps the folder (what --force moved aside goes, as at its end); a
// single run puts back what --force moved aside and removes the folder it made.
[[noreturn]] void end_from_exit_handler(const UserCall& call, const char* how, const char* ends) {
  report(call, how, ends);
  remove_what_is_unfinished();  // first: a folder it leaves empty is then removed below
  const bool study = innermost_study.load() != nullptr;
  // The writes under way on other threads finish first; then a replacement not committed (a run's,
  // or a study's before its first journaled run) comes back, and a folder made for nothing goes.
  drain_output_writes(std::chrono::seconds(5));
  try {
    roll_back_output_dirs();
  } catch (...) {  // what could not be tidied stays for --force or --resume
  }
  // What another thread of a study wrote meanwhile; a single run's folder may hold again what
  // --force had moved aside, which stays.
  if (study) remove_what_is_unfinished();
  else remove_open_temporary_files();
  ::_exit(exit_user_code_ended);
}

extern "C" void on_exit_call(int status, void*) {
  const UserCall* call = current_user_call();
  if (!call) return;  // the program's own exit
  close_output_writes();  // before `ending`: a run that sees it ending sees the writes closed (~RunInProgress)
  if (ending.exchange(true)) return;  // one already reported
  Text how;
  how << "called exit(" << static_cast<long>(status) << ")";
  Text ends;
  ends << "the process ends with status " << static_cast<long>(exit_user_code_ended) << ", not "
       << static_cast<long>(status);
  end_from_exit_handler(*call, how.c_str(), ends.c_str());
}

extern "C" void on_quick_exit_call() {
  const UserCall* call = current_user_call();
  if (!call) return;
  close_output_writes();
  if (ending.exchange(true)) return;
  Text ends;
  ends << "the process ends with status " << static_cast<long>(exit_user_code_ended);
  end_from_exit_handler(*call, "called quick_exit()", ends.c_str());
}

// The fatal signals user code may raise, and what they mean.
struct FatalSignal {
  int number;
  const char* name;
};
constexpr std::array<FatalSignal, 5> fatal_signals{{{SIGABRT, "SIGABRT (abort)"},
                                                    {SIGSEGV, "SIGSEGV (invalid memory access)"},
                                                    {SIGBUS, "SIGBUS (bus error)"},
                                                    {SIGFPE, "SIGFPE (arithmetic exception)"},
                                                    {SIGILL, "SIGILL (illegal instruction)"}}};
std::array<struct sigaction, fatal_signals.size()> previous_actions{};

std::size_t fatal_index(int signal) {
  for (std::size_t i = 0; i < fatal_signals.size(); ++i)
    if (fatal_signals[i].number == signal) return i;
  return 0;
}

extern "C" void on_fatal_signal(int signal, siginfo_t* info, void* context) {
  const std::size_t i = fatal_index(signal);
  const UserCall* call = current_user_call();
  if (call) close_output_writes();
  if (call && !ending.exchange(true)) {
    Text how, ends;
    how << "raised " << fatal_signals[i].name;
    ends << "the process ends by " << fatal_signals[i].name;
    report(*call, how.c_str(), ends.c_str());
    remove_what_is_unfinished();
  } else {
    // Not user code: whoever handled the signal before (a sanitizer, a runtime) handles it now.
    const struct sigaction& before = previous_actions[i];
    if (before.sa_flags & SA_SIGINFO) {
      if (before.sa_sigaction) {
        before.sa_sigaction(signal, info, context);
        return;
      }
    } else if (before.sa_handler != SIG_DFL && before.sa_handler != SIG_IGN) {
      before.sa_handler(signal);
      return;
    }
  }
  // The default action, once this handler returns (the signal is blocked until then; a fault
  // raised by an instruction is raised again by it).
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  sigaction(signal, &default_action, nullptr);
  ::raise(signal);
}

void install() {
  watching.store(true);
  ::on_exit(on_exit_call, nullptr);
  ::at_quick_exit(on_quick_exit_call);
  for (std::size_t i = 0; i < fatal_signals.size(); ++i) {
    struct sigaction action {};
    action.sa_sigaction = on_fatal_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_SIGINFO;
    sigaction(fatal_signals[i].number, &action, &previous_actions[i]);
  }
}

}  // namespace

void watch_user_code_exits() {
  static std::once_flag once;
  std::call_once(once, install);
}

bool user_code_is_ending_process() { return ending.load(); }

RunInProgress::RunInProgress(std::string folder_, std::string label_)
    : folder(std::move(folder_)),
      label(label_.empty() && innermost_run ? innermost_run->label : std::move(label_)),
      outer(innermost_run),
      slot_(list_run(folder)) {
  innermost_run = this;
  // Exit handlers run last-registered first. The output folder's own handler (it removes what
  // --force moved aside) is registered when the folder is made, after the plugins were loaded:
  // registered once more now, at the first run, this one runs before it.
  if (watching.load()) {
    static std::once_flag again;
    std::call_once(again, [] { ::on_exit(on_exit_call, nullptr); });
  }
}

RunInProgress::~RunInProgress() {
  innermost_run = outer;
  if (slot_ < 0) return;
  // A run that ends once the writes are closed is never journaled, yet may have committed some of its
  // files before they closed (timeseries.csv, not summary.json): it stays listed, so that the last pass
  // of a thread that user code's exit ends removes them; its folder goes now if it is empty.
  if (output_writes_closed() || ending.load()) {
    if (ending.load()) ::rmdir(folder.c_str());
    return;
  }
  runs_in_flight[static_cast<std::size_t>(slot_)].state.store(0);
}

StudyInProgress::StudyInProgress(std::string journal_) : journal(std::move(journal_)), outer(innermost_study.load()) {
  innermost_study.store(this);
}

StudyInProgress::~StudyInProgress() { innermost_study.store(outer); }

}  // namespace usv
