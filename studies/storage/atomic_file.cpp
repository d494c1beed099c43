#include "usvtrack/studies/storage/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <streambuf>
#include <system_error>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/storage/file_checksum.hpp"
#include "usvtrack/studies/storage/output_record.hpp"
#include "usvtrack/studies/storage/write_scope.hpp"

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

bool files_closed_for_ending() noexcept { return output_writes_closed(); }

void remove_open_temporary_files() noexcept {
  close_output_writes();  // before the files go: nothing is committed from now on
  for (auto& slot : temporary_files)
    if (slot.state.load() == 2) ::unlink(slot.path);
}

class AtomicFile::Buffer final : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd) { setp(space_.data(), space_.data() + space_.size()); }
  ~Buffer() override { close(); }

  bool failed() const { return failed_; }
  int error() const { return error_; }
  std::uintmax_t bytes() const { return bytes_; }
  std::string digest() { return digest_.hex(); }
  // Writes what is buffered and closes the descriptor; false when any write or the close failed.
  bool finish() {
    flush();
    close();
    return !failed_;
  }

 protected:
  int_type overflow(int_type c) override {
    if (!flush()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return flush() ? 0 : -1; }

 private:
  bool flush() {
    if (failed_) return false;
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    std::size_t done = 0;
    while (done < n) {
      const ssize_t w = ::write(fd_, pbase() + done, n - done);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        failed_ = true;
        error_ = w < 0 ? errno : ENOSPC;
        return false;
      }
      done += static_cast<std::size_t>(w);
    }
    digest_.add(pbase(), n);
    bytes_ += n;
    setp(space_.data(), space_.data() + space_.size());
    return true;
  }
  void close() {
    if (fd_ < 0) return;
    if (::close(fd_) != 0 && !failed_) {
      failed_ = true;
      error_ = errno;
    }
    fd_ = -1;
  }

  int fd_;
  std::array<char, 1 << 16> space_;
  Sha256 digest_;
  std::uintmax_t bytes_ = 0;
  bool failed_ = false;
  int error_ = 0;
};

namespace {

std::string write_failure(const std::string& tmp, int error) {
  return "writing '" + printable(tmp, 400) + "' failed: " + std::strerror(error);
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp"), out_(nullptr) {
  const OutputWriteScope writing(path_);
  record_pending_file(path_);  // before the temporary exists: a process killed now leaves only the tool's files
  const int fd = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError("cannot write '" + printable(tmp_, 400) + "': " + std::strerror(errno));
  buffer_ = std::make_unique<Buffer>(fd);
  out_.rdbuf(buffer_.get());
  slot_ = list_temporary(tmp_);
}

AtomicFile::~AtomicFile() {
  unlist_temporary(slot_);
  if (committed_) return;
  out_.rdbuf(nullptr);
  buffer_.reset();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicFile::write(std::string_view text) {
  out_.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out_ || buffer_->failed()) throw IoError(write_failure(tmp_, buffer_->error()));
}

void AtomicFile::commit() {
  out_.flush();
  if (!buffer_->finish()) throw IoError(write_failure(tmp_, buffer_->error()));
  const OutputWriteScope writing(path_);
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw IoError("cannot rename '" + printable(tmp_, 400) + "' to '" + printable(path_, 400) + "': " + ec.message());
  unlist_temporary(slot_);
  slot_ = -1;
  committed_ = true;
  record_whole_file(path_, buffer_->bytes(), buffer_->digest());
}

}  // namespace usv
