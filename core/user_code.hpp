#pragma once
// Calls into code a user brings: the factories and objects of a plugin (--plugin) and the Python
// controllers of the usvtrack module. Every such call goes through call_user_code(), the one guard
// (the registries wrap what a user factory makes, core/user_parts.hpp), so that a fault there,
// whatever it throws, fails the run that made the call with a message naming the part, where it
// comes from and the call: "controller 'pd' (plugin '/opt/libpd.so') failed in compute() at t = 1.5:
// it threw an exception of type 'int' (not a std::exception)". While a thread is inside such a
// call, current_user_call() names it, for the report of a process that user code ends (exit(), abort;
// studies/execution/user_exit.hpp).
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "usvtrack/core/api.hpp"

USVTRACK_API_BEGIN
namespace usv {

// Who a part a user brought is, for messages.
struct UserCodeOrigin {
  std::string kind;    // "controller", "disturbance", "reference", "vessel model"
  std::string name;    // its registered name
  std::string source;  // "plugin '/opt/libpd.so'", "Python class 'laws.Pd'"

  // "controller 'pd' (plugin '/opt/libpd.so')"
  std::string describe() const;
};

// A fault of user code: the run that made the call fails with this message (never bad input: the
// input was fine, the part failed it). The command line exits with status 1, as for a failed run.
class UserCodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The call into user code a thread is in (the innermost, when a user law calls a user model).
struct UserCall {
  const UserCodeOrigin* origin = nullptr;
  const char* call = "";  // "compute()", "create()", ...
  double t = std::numeric_limits<double>::quiet_NaN();  // the time of the call, when it has one
  const UserCall* outer = nullptr;
};

// The call into user code this thread is in, or nullptr. Reads one thread-local pointer, so a
// handler of exit() or of a fatal signal may call it.
const UserCall* current_user_call() noexcept;

// What the exception being handled is, for a message: its what(), or "it threw an exception of
// type 'int' (not a std::exception)". Call it inside a catch block.
std::string describe_current_exception();

// How a guarded call's exceptions are read. While a part is created, a ConfigError or a
// std::invalid_argument says its values are fine one by one but not together: bad input, kept a
// ConfigError (naming the part). In every other call any exception is the part's fault.
enum class UserCallKind { creating, running };

namespace detail {

class UserCallScope {
 public:
  UserCallScope(const UserCodeOrigin& origin, const char* call, double t) noexcept;
  ~UserCallScope();
  UserCallScope(const UserCallScope&) = delete;
  UserCallScope& operator=(const UserCallScope&) = delete;

 private:
  UserCall call_;
};

// Inside a catch block: rethrows the exception being handled as UserCodeError (or ConfigError, see
// UserCallKind) naming origin, call and t. A UserCodeError passes unchanged (an inner part's fault is
// already named) and so does the unwinding of a cancelled thread.
[[noreturn]] void rethrow_as_user_fault(const UserCodeOrigin& origin, const char* call, double t, UserCallKind kind);

}  // namespace detail

// Calls f(), code of the part `origin`, as the call named `call` (at time t, when it has one).
template <class F>
decltype(auto) call_user_code(const UserCodeOrigin& origin, const char* call, F&& f,
                              double t = std::numeric_limits<double>::quiet_NaN(),
                              UserCallKind kind = UserCallKind::running) {
  detail::UserCallScope scope(origin, call, t);
  try {
    return std::forward<F>(f)();
  } catch (...) {
    detail::rethrow_as_user_fault(origin, call, t, kind);
  }
}

// The message of a fault found in what a part returned: "<origin> failed in <call> at t = <t>: <what>".
[[noreturn]] void throw_user_fault(const UserCodeOrigin& origin, const char* call, double t, const std::string& what);

}  // namespace usv
USVTRACK_API_END
