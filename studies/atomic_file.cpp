#include "studies/atomic_file.hpp"

#include <filesystem>
#include <system_error>

#include "core/errors.hpp"

namespace usv {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw ConfigError("cannot write '" + tmp_ + "'");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicFile::write(std::string_view text) {
  out_.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out_) throw ConfigError("writing '" + tmp_ + "' failed (disk full?)");
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw ConfigError("writing '" + tmp_ + "' failed (disk full?)");
  out_.close();
  if (out_.fail()) throw ConfigError("writing '" + tmp_ + "' failed (disk full?)");
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw ConfigError("cannot rename '" + tmp_ + "' to '" + path_ + "': " + ec.message());
  committed_ = true;
}

}  // namespace usv
