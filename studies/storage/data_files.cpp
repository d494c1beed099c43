#include "usvtrack/studies/storage/data_files.hpp"

#include <unistd.h>

#include <array>
#include <filesystem>

namespace usv {

namespace {

namespace fs = std::filesystem;

fs::path executable_folder() {
  std::array<char, 4096> buffer{};
  const ssize_t n = ::readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (n <= 0) return fs::current_path();
  return fs::path(std::string(buffer.data(), static_cast<std::size_t>(n))).parent_path();
}

}  // namespace

std::vector<std::string> data_directories() {
  const fs::path exe = executable_folder();
  return {(exe.parent_path() / "share" / "usvtrack").lexically_normal().string(),
          (exe / "share" / "usvtrack").lexically_normal().string()};
}

std::string data_file(const std::string& relative) {
  const auto folders = data_directories();
  std::error_code ec;
  for (const auto& folder : folders)
    if (fs::exists(fs::path(folder) / relative, ec)) return (fs::path(folder) / relative).string();
  return (fs::path(folders.front()) / relative).string();
}

std::string data_directory() {
  std::error_code ec;
  for (const auto& folder : data_directories())
    if (fs::exists(fs::path(folder) / "configs" / "reproduce.ini", ec)) return folder;
  return "";
}

}  // namespace usv
