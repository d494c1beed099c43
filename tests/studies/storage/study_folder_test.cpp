// studies/storage/study_folder: a study's folder made ready fresh, replaced or resumed, with the
// caller's words for force and resume in every refusal.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/storage/journal.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/storage/study_folder.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

std::string refusal(const fs::path& dir, StudyFolderMode mode, bool nested, const StudyFolderWords& words = {}) {
  try {
    prepare_study_folder(dir.string(), mode, nested, words);
  } catch (const ConfigError& e) {
    return e.what();
  }
  release_output_dirs();
  return "";
}

}  // namespace

TEST_CASE("a folder holding a study's journal is named as such, resumed only with its journal, in the caller's words") {
  const fs::path dir = scratch_path("study-folder");
  fs::remove_all(dir);
  CHECK_FALSE(holds_study_journal(dir.string(), false));
  CHECK(refusal(dir, StudyFolderMode::resume, false).find("--resume: '" + dir.string() + "' holds no study journal") == 0);
  const StudyFolderWords python{"force=True", "resume=True", "out"};
  CHECK(refusal(dir, StudyFolderMode::resume, false, python).find("run without resume=True to start the study") !=
        std::string::npos);
  CHECK(!fs::exists(dir));  // a refused resume makes no folder

  fs::create_directories(dir);
  { std::ofstream(journal_path(dir.string())) << "usvtrack-journal\n"; }
  CHECK(holds_study_journal(dir.string(), false));
  const std::string fresh = refusal(dir, StudyFolderMode::fresh, false, python);
  CHECK(fresh.find("out '" + dir.string() + "' holds a study (its journal is there): continue it with resume=True, "
                   "or start afresh with force=True") == 0);
  CHECK(refusal(dir, StudyFolderMode::resume, false).empty());
  CHECK(fs::exists(journal_path(dir.string())));  // resumed: kept as it is
  // A journal written by hand is not the tool's: --force does not replace it.
  CHECK(refusal(dir, StudyFolderMode::replace, false).find("journal (not written by usvtrack)") != std::string::npos);
}

TEST_CASE("a journal one folder down counts for a nested study, and only for one") {
  const fs::path dir = scratch_path("study-folder-nested");
  fs::remove_all(dir);
  fs::create_directories(dir / "section-5-1");
  { std::ofstream(journal_path((dir / "section-5-1").string())) << "usvtrack-journal\n"; }
  CHECK(holds_study_journal(dir.string(), true));
  CHECK_FALSE(holds_study_journal(dir.string(), false));
  CHECK(refusal(dir, StudyFolderMode::resume, true).empty());
}
