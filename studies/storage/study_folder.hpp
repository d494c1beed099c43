#pragma once
// The folder of a study made ready: new, replaced as a whole, or resumed from its journal. The
// command line (--force, --resume) and the Python module (force=True, resume=True) share it, and
// its messages name the caller's own words for the two choices.
#include <string>

namespace usv {

enum class StudyFolderMode { fresh, replace, resume };

// How the caller spells the two choices in its messages: "--force"/"--resume" on the command
// line, "force=True"/"resume=True" in Python.
struct StudyFolderWords {
  std::string force = "--force";
  std::string resume = "--resume";
  std::string folder = "--out";
};

// Whether dir holds a study's journal (dir/journal; with nested, also in a sub-folder, as
// reproduce writes one study per sub-folder).
bool holds_study_journal(const std::string& dir, bool nested);

// Makes dir ready for a study: fresh and replace as prepare_output_dir does (a folder that holds a
// study's journal is refused as such, unless replaced); resume requires the journal and keeps the
// folder. Throws ConfigError naming the folder and what is allowed.
void prepare_study_folder(const std::string& dir, StudyFolderMode mode, bool nested,
                          const StudyFolderWords& words = {});

}  // namespace usv
