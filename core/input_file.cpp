#include "usvtrack/core/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

namespace {

std::string named(const InputFileKind& kind, const std::string& path) {
  return kind.what + " '" + printable(path, 400) + "'";
}

const char* file_type(mode_t mode) {
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

ConfigError too_large(const InputFileKind& kind, const std::string& path) {
  const std::string cap = byte_size_text(kind.max_bytes);
  return ConfigError(named(kind, path) + " is larger than " + cap + ", the most usvtrack reads from a " + kind.what +
                     "; allowed: " + kind.allowed + " of at most " + cap);
}

// The file descriptor, closed however the reader ends.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

// Opens the file for reading and checks what it is. A pipe is opened as pipes are, waiting for its
// writer (without one its reads would end at once, as an empty file); anything else with
// O_NONBLOCK, so that the open of a device cannot hang before the check refuses it.
int open_checked(const std::string& path, const InputFileKind& kind, struct stat& st) {
  if (path.empty()) throw ConfigError(kind.what + ": the path is empty; allowed: " + kind.allowed);
  struct stat before {};
  const bool pipe = ::stat(path.c_str(), &before) == 0 && S_ISFIFO(before.st_mode);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (pipe ? 0 : O_NONBLOCK));
  if (fd < 0) {
    const int error = errno;
    if (error == ENOENT || error == ENOTDIR)
      throw ConfigError(named(kind, path) + " cannot be opened: it is missing" +
                        (kind.when_missing.empty() ? std::string() : "; " + kind.when_missing));
    if (error == EACCES) throw ConfigError(named(kind, path) + " cannot be opened: it is unreadable (permission denied)");
    throw ConfigError(named(kind, path) + " cannot be opened: " + std::strerror(error));
  }
  try {
    if (::fstat(fd, &st) != 0) throw IoError(named(kind, path) + ": fstat failed: " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw ConfigError(named(kind, path) + " is a directory; allowed: " + kind.allowed);
    if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode))
      throw ConfigError(named(kind, path) + " is " + file_type(st.st_mode) + ", whose reading may never end; allowed: " +
                        kind.allowed + ", as a regular file or a pipe");
    if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > kind.max_bytes) throw too_large(kind, path);
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0)
      throw IoError(named(kind, path) + ": fcntl failed: " + std::strerror(errno));
  } catch (...) {
    ::close(fd);
    throw;
  }
  return fd;
}

}  // namespace

void check_input_file(const std::string& path, const InputFileKind& kind) {
  struct stat st {};
  Descriptor fd(open_checked(path, kind, st));
}

std::string read_input_file(const std::string& path, const InputFileKind& kind) {
  struct stat st {};
  Descriptor fd(open_checked(path, kind, st));
  std::string bytes;
  if (S_ISREG(st.st_mode)) bytes.reserve(static_cast<std::size_t>(st.st_size));
  std::array<char, 1 << 16> buffer;
  while (true) {
    const ssize_t n = ::read(fd.get(), buffer.data(), buffer.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw IoError(named(kind, path) + ": reading failed: " + std::strerror(errno));
    }
    if (n == 0) break;
    // A file that grows while it is read, or a pipe, is held to the cap as it comes.
    if (bytes.size() + static_cast<std::size_t>(n) > kind.max_bytes) throw too_large(kind, path);
    bytes.append(buffer.data(), static_cast<std::size_t>(n));
  }
  return bytes;
}

std::string byte_size_text(std::size_t bytes) {
  const double b = static_cast<double>(bytes);
  char text[32];
  if (b >= 1e9) std::snprintf(text, sizeof text, "%.3g GB", b / 1e9);
  else if (b >= 1e6) std::snprintf(text, sizeof text, "%.3g MB", b / 1e6);
  else if (b >= 1e3) std::snprintf(text, sizeof text, "%.3g kB", b / 1e3);
  else std::snprintf(text, sizeof text, "%zu bytes", bytes);
  return text;
}

}  // namespace usv
