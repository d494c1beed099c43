#include "usvtrack/studies/storage/atomic_file.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/execution/interrupt.hpp"
#include "usvtrack/studies/execution/user_exit.hpp"

namespace usv {

namespace {

// The temporary paths open now, in fixed slots a signal handler may read: a slot is free (0),
// being filled (1) or listed (2). Lock-free atomics and unlink(2) are all the handler touches.
// A study has a few tables and two files per run in flight open at once; with more than the
// slots hold, the rest are not listed (the next --resume or --force removes them).
constexpr std::size_t temporary_slots = 256;
constexpr std::size_t temporary_path_bytes = 4096;
struct TemporarySlot {
  std::atomic<int> state{0};
  char path[temporary_path_bytes] = {};
};
std::array<TemporarySlot, temporary_slots> temporary_files;
static_assert(std::atomic<int>::is_always_lock_free);

int list_temporary(const std::string& path) {
  if (path.size() >= temporary_path_bytes) return -1;
  for (std::size_t i = 0; i < temporary_slots; ++i) {
    int free_slot = 0;
    if (!temporary_files[i].state.compare_exchange_strong(free_slot, 1)) continue;
    std::memcpy(temporary_files[i].path, path.c_str(), path.size() + 1);
    temporary_files[i].state.store(2);
    return static_cast<int>(i);
  }
  return -1;
}

void unlist_temporary(int slot) {
  if (slot >= 0) temporary_files[static_cast<std::size_t>(slot)].state.store(0);
}

}  // namespace

void remove_open_temporary_files() noexcept {
  for (auto& slot : temporary_files)
    if (slot.state.load() == 2) ::unlink(slot.path);
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
  // The process is ending at once and its temporary files are being removed: no new one.
  if (ending_at_once() || user_code_is_ending_process())
    throw IoError("cannot write '" + printable(tmp_, 400) + "': the process is ending");
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw IoError("cannot write '" + printable(tmp_, 400) + "'");
  slot_ = list_temporary(tmp_);
}

AtomicFile::~AtomicFile() {
  unlist_temporary(slot_);
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicFile::write(std::string_view text) {
  out_.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out_) throw IoError("writing '" + printable(tmp_, 400) + "' failed (disk full?)");
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw IoError("writing '" + printable(tmp_, 400) + "' failed (disk full?)");
  out_.close();
  if (out_.fail()) throw IoError("writing '" + printable(tmp_, 400) + "' failed (disk full?)");
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw IoError("cannot rename '" + printable(tmp_, 400) + "' to '" + printable(path_, 400) + "': " + ec.message());
  unlist_temporary(slot_);
  slot_ = -1;
  committed_ = true;
}

}  // namespace usv
