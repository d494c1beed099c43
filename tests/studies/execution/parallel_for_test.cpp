#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "usvtrack/studies/execution/parallel_for.hpp"

using namespace usv;

TEST_CASE("parallel_for calls every index exactly once for any number of workers") {
  for (unsigned jobs : {1u, 2u, 3u, 8u, 0u}) {
    std::vector<std::atomic<int>> calls(257);
    parallel_for(calls.size(), jobs, [&](std::size_t i) { calls[i].fetch_add(1); });
    for (const auto& c : calls) REQUIRE(c.load() == 1);
  }
  parallel_for(0, 4, [](std::size_t) { FAIL("no task may run"); });
}

TEST_CASE("parallel_for runs tasks concurrently on more than one worker") {
  // Two tasks that each wait for the other can only finish when they overlap in time.
  std::atomic<int> arrived{0};
  parallel_for(2, 2, [&](std::size_t) {
    arrived.fetch_add(1);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (arrived.load() < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
  });
  CHECK(arrived.load() == 2);
}

TEST_CASE("a task that throws stops no other task and its exception reaches the caller") {
  std::vector<std::atomic<int>> calls(50);
  try {
    parallel_for(calls.size(), 3, [&](std::size_t i) {
      calls[i].fetch_add(1);
      if (i == 7 || i == 30) throw std::runtime_error("task " + std::to_string(i));
    });
    FAIL("the exception was lost");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()) == "task 7");  // the lowest failing index
  }
  for (const auto& c : calls) CHECK(c.load() == 1);
}

TEST_CASE("resolve_jobs keeps an explicit count and turns 0 into at least one worker") {
  CHECK(resolve_jobs(3) == 3);
  CHECK(resolve_jobs(0) >= 1);
}
