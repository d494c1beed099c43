#pragma once
// One call of the Python module that writes a folder is one command of the command line: its
// folders are made ready, locked and, with force=True, their previous contents moved aside for
// the call; at its end what the end of a command does is done (commit_output_dirs when it returns,
// roll_back_output_dirs when it raises, then release_output_dirs, studies/storage/output_dir.hpp).
#include <string>
#include <utility>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/execution/interrupt.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/storage/study_folder.hpp"

namespace usv::python {

// How a call's folder is made ready, as the Python side names it: "owned" (a folder the caller
// made for this call alone, such as a temporary one: used as it is), "fresh" (new or empty, as
// --out DIR), "replace" (force=True, as --force) or, for a study, "resume" (resume=True: the journal
// of an interrupted study is there, and only the runs it lacks are run).
enum class FolderMode { owned, fresh, replace, resume };

inline FolderMode folder_mode_named(const std::string& word, bool study) {
  if (word == "owned") return FolderMode::owned;
  if (word == "fresh") return FolderMode::fresh;
  if (word == "replace") return FolderMode::replace;
  if (study && word == "resume") return FolderMode::resume;
  throw ConfigError("folder mode '" + word + "'; allowed: owned, fresh, replace" + (study ? ", resume" : ""));
}

// The folder of a run or of a check that writes files: made ready unless owned.
inline void prepare_call_folder(const std::string& folder, FolderMode mode) {
  if (mode != FolderMode::owned) prepare_output_dir(folder, mode == FolderMode::replace);
}

// How messages name a folder and the two choices in Python (folder: the argument's name).
inline StudyFolderWords python_folder_words(const std::string& folder) {
  return StudyFolderWords{"force=True", "resume=True", folder};
}

// A call that returns commits what it wrote; one that raises puts back what force=True moved aside
// (a study that journaled a run has committed its replacement already, and stays resumable).
template <class Call>
auto in_output_session(Call&& call) {
  try {
    auto result = std::forward<Call>(call)();
    wait_here_if_ending();
    commit_output_dirs();
    release_output_dirs();
    return result;
  } catch (...) {
    wait_here_if_ending();
    release_output_dirs();  // rolls back what was not committed
    throw;
  }
}

}  // namespace usv::python
