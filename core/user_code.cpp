#include "usvtrack/core/user_code.hpp"

#include <cxxabi.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <memory>
#include <typeinfo>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

namespace {

// A plain pointer: nothing to destroy when a thread ends, or when exit() runs the thread's
// destructors before its exit handlers.
thread_local const UserCall* innermost_call = nullptr;

// The name of the type of the exception being handled ("int", "std::string"), demangled.
std::string current_exception_type() {
  const std::type_info* type = abi::__cxa_current_exception_type();
  if (!type) return "unknown";
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> readable(abi::__cxa_demangle(type->name(), nullptr, nullptr, &status),
                                                  std::free);
  return status == 0 && readable ? readable.get() : type->name();
}

std::string where(const UserCodeOrigin& origin, const char* call, double t) {
  std::string text = origin.describe() + " failed in " + call;
  if (std::isfinite(t)) text += " at t = " + format_real(t);
  return text;
}

}  // namespace

std::string UserCodeOrigin::describe() const { return kind + " '" + printable(name) + "' (" + source + ")"; }

const UserCall* current_user_call() noexcept { return innermost_call; }

std::string describe_current_exception() {
  try {
    throw;
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "it threw an exception of type '" + current_exception_type() + "' (not a std::exception)";
  }
}

namespace detail {

UserCallScope::UserCallScope(const UserCodeOrigin& origin, const char* call, double t) noexcept
    : call_{&origin, call, t, innermost_call} {
  innermost_call = &call_;
}

UserCallScope::~UserCallScope() { innermost_call = call_.outer; }

void rethrow_as_user_fault(const UserCodeOrigin& origin, const char* call, double t, UserCallKind kind) {
  try {
    throw;
  } catch (const abi::__forced_unwind&) {
    throw;  // a cancelled thread unwinds: not a fault, and it must go on
  } catch (const UserCodeError&) {
    throw;  // an inner part's fault, named already
  } catch (const ConfigError& e) {
    if (kind == UserCallKind::creating) throw ConfigError(origin.describe() + ": " + e.what());
    throw UserCodeError(where(origin, call, t) + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    if (kind == UserCallKind::creating) throw ConfigError(origin.describe() + ": " + e.what());
    throw UserCodeError(where(origin, call, t) + ": " + e.what());
  } catch (...) {
    throw UserCodeError(where(origin, call, t) + ": " + describe_current_exception());
  }
}

}  // namespace detail

void throw_user_fault(const UserCodeOrigin& origin, const char* call, double t, const std::string& what) {
  throw UserCodeError(where(origin, call, t) + ": " + what);
}

}  // namespace usv
