#include "usvtrack/studies/storage/study_folder.hpp"

#include <filesystem>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/storage/journal.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"

namespace usv {

namespace fs = std::filesystem;

bool holds_study_journal(const std::string& dir, bool nested) {
  std::error_code ec;
  if (fs::exists(journal_path(dir), ec)) return true;
  if (!nested || !fs::is_directory(dir, ec)) return false;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_directory(ec) && fs::exists(journal_path(entry.path().string()), ec)) return true;
  return false;
}

void prepare_study_folder(const std::string& dir, StudyFolderMode mode, bool nested, const StudyFolderWords& words) {
  if (mode != StudyFolderMode::resume) {
    std::error_code ec;
    if (mode == StudyFolderMode::fresh && holds_study_journal(dir, nested) && !fs::is_empty(dir, ec))
      throw ConfigError(words.folder + " '" + printable(dir, 400) + "' holds a study (its journal is there): continue it with " +
                        words.resume + ", or start afresh with " + words.force);
    prepare_output_dir(dir, mode == StudyFolderMode::replace);
    return;
  }
  if (!holds_study_journal(dir, nested))
    throw ConfigError(words.resume + ": '" + printable(dir, 400) + "' holds no study journal (" +
                      printable(nested ? dir + "/*/journal" : journal_path(dir), 400) +
                      "), so there is nothing to resume; run without " + words.resume + " to start the study");
  prepare_output_dir(dir, OutputMode::resume);  // checks that it is still a writable folder, and locks it
}

}  // namespace usv
