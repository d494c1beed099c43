#include "usvtrack/studies/storage/data_files.hpp"

#include <dlfcn.h>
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

// The folder of this library (libusvtrack_studies), for a program that is not usvtrack's executable
// but loads the library: the Python module, an embedding program.
fs::path library_folder() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&data_directories), &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  const fs::path library = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : library.parent_path();
}

}  // namespace

std::vector<std::string> data_directories() {
  const fs::path exe = executable_folder();
  std::vector<std::string> folders{(exe.parent_path() / "share" / "usvtrack").lexically_normal().string(),
                                   (exe / "share" / "usvtrack").lexically_normal().string()};
  const fs::path library = library_folder();
  if (!library.empty()) {
    // Installed: the library folder to the data folder, as the install layout puts them; in the
    // build tree the library is in studies/ and the data in share/usvtrack beside it.
    folders.push_back((library / USVTRACK_LIBRARY_TO_DATA).lexically_normal().string());
    folders.push_back((library.parent_path() / "share" / "usvtrack").lexically_normal().string());
  }
  return folders;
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
