#pragma once
// A folder of usvtrack output opened for reading: read only when it is finished and no process is
// writing it. A study writes its tables only once its last run is done (docs/RELIABILITY.md,
// "Interrupted studies"), so a study whose tables are missing is unfinished, and its folder locked
// (DIR/.usvtrack, studies/storage/output_dir.hpp) is still being written. Every reader of finished
// output (verify --sweep and the cross-run claims, the Python module's studies and figures) opens
// folders through here, so that none judges 2 runs of 6 or reads a table half replaced.
#include <string>
#include <vector>

#include "usvtrack/studies/storage/study_folder.hpp"

namespace usv {

enum class FinishedKind {
  run,           // summary.json: one run (usvtrack run, or a study's run folder)
  study,         // a journal, and the study's tables: compare, sweep, montecarlo
  reproduction,  // study folders below it and REPORT.md: usvtrack reproduce
  other,         // the output of another command (verify's claims.json, work-precision's table)
  folder         // none of these: a folder holding such folders (runs made one by one)
};

// One run of a finished folder. A study's runs come from its study.json, in run order; a run that
// failed before writing anything has no summary.json, and study.json's status and reason say why.
struct FinishedRun {
  std::string folder;  // relative to the folder opened ("runs/03", "pt-ntsmc"; "." for a run folder)
  bool has_summary = true;
  std::string status;  // study.json's status ("completed", "failed"); empty outside a study
  std::string reason;  // study.json's reason, when the run failed
  std::string controller;
};

struct FinishedFolder {
  std::string path;
  FinishedKind kind = FinishedKind::folder;
  std::string study_kind;         // a study's: its journal's kind (sweep, montecarlo, compare, compare-seas)
  std::vector<FinishedRun> runs;  // with_runs: every run it holds, a study's and a reproduction's included
};

// Opens dir for reading, or throws ConfigError saying why it cannot be read yet: another process
// holds its lock or that of a folder in it (the message names the pid); a study in it did not
// finish (how many runs its journal records, which tables are missing, and that the command that
// started it with --resume finishes it); a reproduction without its REPORT.md; a run folder that a
// command marked as its output and that holds no summary.json (a run stopped or killed). words
// names the folder and --resume as the caller spells them ("--sweep", or Python's "folder" and
// "resume=True"). The folder's own lock, held by this process, is no obstacle. A query at the
// moment it is made: a caller that must keep writers out while it reads holds the lock itself
// (prepare_output_dir).
FinishedFolder open_finished_folder(const std::string& dir, const StudyFolderWords& words, bool with_runs = true);

const char* finished_kind_name(FinishedKind kind);  // "run", "study", ...

}  // namespace usv
