#include "usvtrack/studies/execution/mpi_dispatch.hpp"

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "usvtrack/studies/setup/plugin_loader.hpp"
#include "usvtrack/studies/execution/interrupt.hpp"
#include "usvtrack/studies/execution/mpi_communicator.hpp"
#include "usvtrack/studies/execution/mpi_session.hpp"
#include "usvtrack/studies/execution/user_exit.hpp"

namespace usv {

namespace {

// Messages, all on the study communicator:
constexpr int tag_header = 1;   // rank 0 -> rank: {kind, payload size or exit status}
constexpr int tag_hello = 2;    // rank -> 0: how many of its threads take part in this study
constexpr int tag_request = 3;  // thread -> 0: its slot, the results of its last indices; asks for more
constexpr int tag_reply = 16;   // + slot, 0 -> thread: the next indices; none: the study is over for it
constexpr std::uint64_t kind_study = 1;  // the header is followed by a broadcast of the study
constexpr std::uint64_t kind_end = 2;

using std::chrono::microseconds;

// Set by dispatch_mpi on a rank other than 0, so that serve_studies knows whether rank 0
// still waits for this rank's hello.
bool took_part = false;

// Waits for a matching message without holding a core: the ranks share the machine with the
// runs, and a blocking MPI probe would spin.
MPI_Message wait_for(int source, int tag, MPI_Status& status, microseconds idle_sleep) {
  MPI_Comm comm = study_communicator();
  for (int polls = 0;; ++polls) {
    int flag = 0;
    MPI_Message message = MPI_MESSAGE_NULL;
    MPI_Improbe(source, tag, comm, &flag, &message, &status);
    if (flag) return message;
    if (polls < 64)
      std::this_thread::yield();
    else
      std::this_thread::sleep_for(idle_sleep);
  }
}

// MPI counts are ints: a study description beyond 1 GiB goes in pieces.
void broadcast_bytes(std::string& bytes) {
  constexpr std::size_t piece = std::size_t{1} << 30;
  for (std::size_t at = 0; at < bytes.size(); at += piece)
    MPI_Bcast(bytes.data() + at, static_cast<int>(std::min(piece, bytes.size() - at)), MPI_BYTE, 0,
              study_communicator());
}

void send_header(int rank, std::uint64_t kind, std::uint64_t value) {
  const std::uint64_t header[2] = {kind, value};
  MPI_Send(header, 2, MPI_UINT64_T, rank, tag_header, study_communicator());
}

void send_hello(int threads) { MPI_Send(&threads, 1, MPI_INT, 0, tag_hello, study_communicator()); }

// How many indices a request gets. One at a time balances best; USVTRACK_MPI_CHUNK=k hands out
// k, and "guided" a share of what is left (remaining / (2 x threads)), for studies of very short
// runs where a message per run would dominate.
std::size_t chunk_size(std::size_t remaining, std::size_t threads) {
  static const std::string setting = [] {
    const char* value = std::getenv("USVTRACK_MPI_CHUNK");
    return std::string(value ? value : "1");
  }();
  if (setting == "guided") return std::max<std::size_t>(1, remaining / (2 * std::max<std::size_t>(1, threads)));
  const long fixed = std::strtol(setting.c_str(), nullptr, 10);
  return fixed > 0 ? static_cast<std::size_t>(fixed) : 1;
}

// Rank 0's side: the pending indices, taken by its own threads and by the requests of the others.
class Coordinator {
 public:
  Coordinator(const PendingRuns& pending, const RunFinished& finished)
      : pending_(pending), finished_(finished) {}

  std::vector<std::uint64_t> take(std::size_t most) {
    std::lock_guard<std::mutex> lock(take_mutex_);
    std::vector<std::uint64_t> indices;
    if (stopped_ || interrupt_requested()) return indices;  // after SIGINT/SIGTERM no new run starts
    const std::size_t end = std::min(pending_.size(), next_ + most);
    for (; next_ < end; ++next_) indices.push_back(pending_[next_]);
    return indices;
  }

  std::size_t remaining() {
    std::lock_guard<std::mutex> lock(take_mutex_);
    return pending_.size() - next_;
  }

  // One result at a time reaches `finished`, whichever thread brings it.
  void deliver(std::size_t index, StudyRunResult&& result) {
    std::lock_guard<std::mutex> lock(finished_mutex_);
    if (failure_) return;
    try {
      finished_(index, std::move(result));
    } catch (...) {
      failure_ = std::current_exception();
      std::lock_guard<std::mutex> stop(take_mutex_);
      stopped_ = true;
    }
  }

  void rethrow_failure() {
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  const PendingRuns& pending_;
  const RunFinished& finished_;
  std::mutex take_mutex_;
  std::size_t next_ = 0;
  bool stopped_ = false;
  std::mutex finished_mutex_;
  std::exception_ptr failure_;
};

void coordinate(const StudyPlan& study, const PendingRuns& pending, const RunTask& task,
                const RunFinished& finished) {
  MPI_Comm comm = study_communicator();
  const int ranks = MpiSession::size();
  std::string payload = encode_study(study, loaded_plugins());
  for (int r = 1; r < ranks; ++r) send_header(r, kind_study, payload.size());
  broadcast_bytes(payload);

  Coordinator coordinator(pending, finished);
  std::vector<std::size_t> ran_on(ranks, 0);  // runs per rank, for the closing line
  std::atomic<std::size_t> ran_here{0};
  const auto local = static_cast<unsigned>(std::min<std::size_t>(threads_per_rank(study.options.jobs), pending.size()));
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < local; ++t)
    threads.emplace_back([&] {
      for (;;) {
        const auto next = coordinator.take(1);
        if (next.empty()) return;
        coordinator.deliver(next[0], task(next[0]));
        ran_here.fetch_add(1, std::memory_order_relaxed);
      }
    });

  // A rank is done when it said how many threads it has and each of them was told to stop.
  std::vector<int> threads_of(ranks, -1), stopped(ranks, 0);
  std::size_t remote_threads = 0;
  int ranks_done = 0;
  const auto check_done = [&](int r) {
    if (threads_of[r] >= 0 && stopped[r] == threads_of[r]) ++ranks_done;
  };
  std::string bytes;
  // The coordinator's own cost, for the closing line: answering requests, recording results.
  using clock = std::chrono::steady_clock;
  clock::duration answering{}, recording{};
  std::size_t requests = 0, received = 0;
  while (ranks_done < ranks - 1) {
    MPI_Status status;
    MPI_Message message = wait_for(MPI_ANY_SOURCE, MPI_ANY_TAG, status, microseconds(50));
    const auto start = clock::now();
    const int r = status.MPI_SOURCE;
    if (status.MPI_TAG == tag_hello) {
      MPI_Mrecv(&threads_of[r], 1, MPI_INT, &message, MPI_STATUS_IGNORE);
      remote_threads += static_cast<std::size_t>(threads_of[r]);
      check_done(r);
      continue;
    }
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    bytes.resize(static_cast<std::size_t>(count));
    MPI_Mrecv(bytes.data(), count, MPI_BYTE, &message, MPI_STATUS_IGNORE);
    std::size_t at = 0;
    const auto slot = read_u64(bytes, at);
    const auto results = read_u64(bytes, at);
    // Answer first: the thread runs its next indices while this one records the last ones.
    const auto next = coordinator.take(chunk_size(coordinator.remaining(), remote_threads + local));
    MPI_Send(next.data(), static_cast<int>(next.size()), MPI_UINT64_T, r, tag_reply + static_cast<int>(slot), comm);
    if (next.empty()) {
      ++stopped[r];
      check_done(r);
    }
    const auto answered = clock::now();
    answering += answered - start;
    ++requests;
    ran_on[r] += results;
    received += results;
    for (std::uint64_t k = 0; k < results; ++k) {
      const auto index = static_cast<std::size_t>(read_u64(bytes, at));
      coordinator.deliver(index, read_run_result(bytes, at));
    }
    recording += clock::now() - answered;
  }
  for (auto& t : threads) t.join();
  ran_on[0] = ran_here.load();
  if (!study.options.progress.quiet) {
    std::cerr << study.options.label << ": " << pending.size() << " runs on " << ranks << " MPI ranks; runs per rank:";
    for (const auto n : ran_on) std::cerr << " " << n;
    const auto us_each = [](clock::duration d, std::size_t n) {
      return n ? std::chrono::duration<double, std::micro>(d).count() / static_cast<double>(n) : 0.0;
    };
    std::cerr << "; coordinator: " << requests << " requests answered in " << us_each(answering, requests)
              << " us each, " << received << " results recorded in " << us_each(recording, received) << " us each\n";
  }
  coordinator.rethrow_failure();
}

void work(const StudyPlan& study, const RunTask& task) {
  took_part = true;
  MPI_Comm comm = study_communicator();
  const unsigned threads = MpiSession::threads_may_communicate() ? threads_per_rank(study.options.jobs) : 1;
  send_hello(static_cast<int>(threads));
  const auto serve = [&](unsigned slot) {
    std::string message;
    append_u64(message, slot);
    append_u64(message, 0);
    std::vector<std::uint64_t> indices;
    for (;;) {
      MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, 0, tag_request, comm);
      MPI_Status status;
      MPI_Message reply = wait_for(0, tag_reply + static_cast<int>(slot), status, microseconds(20));
      int count = 0;
      MPI_Get_count(&status, MPI_UINT64_T, &count);
      indices.resize(static_cast<std::size_t>(count));
      MPI_Mrecv(indices.data(), count, MPI_UINT64_T, &reply, MPI_STATUS_IGNORE);
      if (indices.empty()) return;
      message.clear();
      append_u64(message, slot);
      append_u64(message, indices.size());
      for (const auto index : indices) {
        append_u64(message, index);
        append_run_result(message, task(static_cast<std::size_t>(index)));
      }
    }
  };
  if (threads == 1) {
    serve(0);
    return;
  }
  std::vector<std::thread> pool;
  for (unsigned slot = 0; slot < threads; ++slot) pool.emplace_back(serve, slot);
  for (auto& t : pool) t.join();
}

}  // namespace

void dispatch_mpi(const StudyPlan& study, const PendingRuns& pending, const RunTask& task,
                  const RunFinished& finished) {
  if (!MpiSession::is_root()) {
    work(study, task);
    return;
  }
  if (pending.size() == 0) return;  // nothing to announce: the other ranks wait for the next study
  coordinate(study, pending, task, finished);
}

void dispatch_study(const StudyPlan& study, const PendingRuns& pending, const RunTask& task,
                    const RunFinished& finished) {
  if (MpiSession::size() > 1)
    dispatch_mpi(study, pending, task, finished);
  else
    dispatch_threaded(pending, study.options.jobs, task, finished);
}

int serve_studies() {
  // As on rank 0: a signal lets the runs in flight finish, and rank 0 ends the study.
  install_interrupt_handlers();
  for (;;) {
    MPI_Status status;
    MPI_Message message = wait_for(0, tag_header, status, microseconds(2000));
    std::uint64_t header[2] = {0, 0};
    MPI_Mrecv(header, 2, MPI_UINT64_T, &message, MPI_STATUS_IGNORE);
    if (header[0] == kind_end) return static_cast<int>(header[1]);
    std::string payload(static_cast<std::size_t>(header[1]), '\0');
    broadcast_bytes(payload);
    took_part = false;
    try {
      const StudyDefinition study = decode_study(payload);
      load_plugins(study.plugins);  // before the values: a plugin's controllers have keys of their own
      if (!study.plugins.empty()) watch_user_code_exits();
      // The config as rank 0 read it: this rank opens no config file.
      execute_study(study.plan(), {});
    } catch (const std::exception& e) {
      std::cerr << "usvtrack: rank " << MpiSession::rank() << ": " << e.what() << "\n";
      // Once its threads took indices, rank 0 counts on their results: the job cannot go on.
      if (took_part) MPI_Abort(MPI_COMM_WORLD, 1);
      std::cerr << "usvtrack: rank " << MpiSession::rank() << " takes no part in this study\n";
    }
    if (!took_part) send_hello(0);
  }
}

void end_studies(int status) {
  for (int r = 1; r < MpiSession::size(); ++r) send_header(r, kind_end, static_cast<std::uint64_t>(status));
}

}  // namespace usv
