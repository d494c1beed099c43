#include "usvtrack/studies/storage/data_files.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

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

std::vector<std::string> bundled_config_names() {
  std::vector<std::string> names;
  const std::string data = data_directory();
  if (data.empty()) return names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(data) / "configs", ec)) {
    const fs::path file = entry.path();
    if (file.extension() == ".ini" && file.stem() != "reproduce") names.push_back(file.stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

// "the bundled configs are in DIR: paper-5.1, paper-5.2 (give one by name: --config paper-5.1)"; the
// example is the bundled config of the given path's name (configs/paper-5.1.ini), if there is one.
std::string bundled_configs_text(const std::string& given) {
  const std::vector<std::string> names = bundled_config_names();
  if (names.empty())
    return "no bundled configs were found (looked in " + data_directories().front() + "/configs)";
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
  const std::string stem = fs::path(given).stem().string();
  const bool same_name = std::find(names.begin(), names.end(), stem) != names.end();
  return "the bundled configs are in " + printable(data_directory() + "/configs", 400) + ": " + list +
         " (give one by name: --config " + (same_name ? stem : names.front()) + ")";
}

}  // namespace

std::string config_path_argument(const std::string& given) {
  if (given.empty())
    throw ConfigError("config file: the path is empty; allowed: the path of an INI file or the name of a bundled "
                      "config; no config at all for every default");
  // "." and ".." (pathlib.Path("") is ".") are folders, never names.
  const bool named = given.find('/') == std::string::npos && fs::path(given).extension() != ".ini" &&
                     given != "." && given != "..";
  std::error_code ec;
  if (named) {
    const std::string data = data_directory();
    const fs::path file = fs::path(data) / "configs" / (given + ".ini");
    if (!data.empty() && given != "reproduce" && fs::is_regular_file(file, ec)) return file.string();
    throw ConfigError("config '" + printable(given) + "' is not the name of a bundled config (a name without '/' and "
                      "'.ini' names one); " + bundled_configs_text(given) + "; a file of that name is given as ./" +
                      printable(given));
  }
  if (fs::status(given, ec).type() == fs::file_type::not_found)  // other problems: the reader says which
    throw ConfigError("config file '" + printable(given, 400) + "' cannot be opened: it is missing; " +
                      bundled_configs_text(given));
  return given;
}

std::string data_directory() {
  std::error_code ec;
  for (const auto& folder : data_directories())
    if (fs::exists(fs::path(folder) / "configs" / "reproduce.ini", ec)) return folder;
  return "";
}

}  // namespace usv
