// studies/execution/interrupt: the handlers installed for one call put back the ones found, and
// the signal of that call is forgotten once it ends.
#include <catch2/catch.hpp>

#include <csignal>

#include "usvtrack/studies/execution/interrupt.hpp"

using namespace usv;

namespace {

volatile std::sig_atomic_t previous_handler_calls = 0;
extern "C" void previous_handler(int) { previous_handler_calls = previous_handler_calls + 1; }

}  // namespace

TEST_CASE("scoped interrupt handlers take the first signal, then put the previous handlers back and forget it") {
  struct sigaction mine {}, saved_int {}, saved_term {};
  mine.sa_handler = previous_handler;
  sigemptyset(&mine.sa_mask);
  REQUIRE(sigaction(SIGINT, &mine, &saved_int) == 0);
  REQUIRE(sigaction(SIGTERM, &mine, &saved_term) == 0);
  previous_handler_calls = 0;
  {
    ScopedInterruptHandlers handlers(InterruptScope::study);
    CHECK_FALSE(interrupt_requested());
    REQUIRE(std::raise(SIGTERM) == 0);  // delivered to this thread before raise returns
    CHECK(interrupt_requested());
    CHECK(interrupt_signal() == SIGTERM);
    CHECK(previous_handler_calls == 0);
  }
  CHECK_FALSE(interrupt_requested());
  CHECK(interrupt_signal() == 0);
  REQUIRE(std::raise(SIGINT) == 0);
  CHECK(previous_handler_calls == 1);  // the handler found before is the one in place again
  CHECK_FALSE(interrupt_requested());
  sigaction(SIGINT, &saved_int, nullptr);
  sigaction(SIGTERM, &saved_term, nullptr);
}
