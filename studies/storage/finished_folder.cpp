#include "usvtrack/studies/storage/finished_folder.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/storage/journal.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"

namespace usv {

namespace {

namespace fs = std::filesystem;

// The tables each kind of study writes once its last run is done (studies/drivers/): all of them
// are there only when it finished. A kind not listed here must at least have its study.json.
struct StudyTables {
  const char* kind;
  std::vector<const char*> files;
};

const std::vector<StudyTables>& study_tables() {
  static const std::vector<StudyTables> tables{
      {"sweep", {"runs.csv", "timings.csv", "study.json"}},
      {"montecarlo", {"runs.csv", "timings.csv", "study.json", "statistics.csv", "statistics.md"}},
      {"ensemble", {"runs.csv", "timings.csv", "study.json", "statistics.csv", "statistics.md"}},
      {"compare", {"metrics.csv", "timings.csv", "table.md", "study.json"}},
      {"compare-seas", {"runs.csv"}},  // reproduce's comparison over seas (studies/drivers/reproduce.cpp)
  };
  return tables;
}

std::vector<const char*> tables_of(const std::string& kind) {
  for (const auto& t : study_tables())
    if (kind == t.kind) return t.files;
  return {"study.json"};
}

bool present(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

// Reads one folder and those below it, refusing the first that is not finished.
class Opener {
 public:
  Opener(const std::string& top, const StudyFolderWords& words, bool with_runs)
      : top_(top), words_(words), with_runs_(with_runs) {}

  FinishedFolder open() {
    std::error_code ec;
    if (!fs::is_directory(top_, ec)) refuse(top_, "is not a folder");
    // A folder inside one being written (a study of a reproduction that runs) is being written too.
    fs::path absolute = fs::absolute(top_, ec).lexically_normal();
    if (absolute.filename().empty()) absolute = absolute.parent_path();  // "DIR/"
    for (fs::path up = absolute.parent_path(); !up.empty(); up = up.parent_path()) {
      if (const std::string pid = folder_lock_holder(up); !pid.empty())
        refuse(top_, "is inside '" + printable(up.string(), 400) + "', which is being written by another usvtrack (pid " +
                         pid + "); allowed: read it once that process has ended");
      if (up == up.parent_path()) break;
    }
    FinishedFolder f;
    f.path = top_.string();
    f.kind = classify(top_, fs::path("."), f.study_kind, f.runs);
    return f;
  }

 private:
  [[noreturn]] void refuse(const fs::path& dir, const std::string& what) const {
    std::string where = words_.folder + " '" + printable(top_.string(), 400) + "'";
    if (dir != top_) where += ": its folder '" + printable(dir.string(), 400) + "'";
    throw ConfigError(where + " " + what);
  }

  // What dir is (relative: its path from the top, for the runs' folders), and its runs.
  FinishedKind classify(const fs::path& dir, const fs::path& relative, std::string& study_kind,
                        std::vector<FinishedRun>& runs) {
    if (const std::string pid = folder_lock_holder(dir); !pid.empty())
      refuse(dir, "is being written by another usvtrack (pid " + pid + "); allowed: read it once that process has ended");
    if (present(journal_path(dir.string()))) {
      study_kind = finished_study(dir);
      if (with_runs_) study_runs(dir, relative, runs);
      return FinishedKind::study;
    }
    if (present(dir / "summary.json")) {
      runs.push_back(FinishedRun{relative.string(), true, "", "", ""});
      return FinishedKind::run;
    }
    if (!present(dir / output_lock_name)) {
      walk(dir, relative, runs);
      return FinishedKind::folder;
    }
    // Marked as a command's output folder.
    if (holds_study_journal(dir.string(), true)) {
      if (!present(dir / "REPORT.md"))
        refuse(dir, "holds a reproduction that did not finish (no REPORT.md is written); allowed: finish it with "
                    "the command that started it and " + words_.resume + " (usvtrack reproduce --out DIR " +
                    words_.resume + "), then read it");
      walk(dir, relative, runs);
      return FinishedKind::reproduction;
    }
    // A command's other output (verify's claims, work-precision's table), or a folder of runs that
    // a reader wrote into (verify --sweep's claims, figures): what is below it is read on.
    const bool other = present(dir / "claims.json") || present(dir / "work_precision.csv");
    if (walk(dir, relative, runs) || other) return other ? FinishedKind::other : FinishedKind::folder;
    refuse(dir, "holds no summary.json or other finished output: the command that wrote it did not finish (it was "
                "stopped or killed); allowed: run that command again, or remove the folder");
  }

  // The study in dir is finished (its tables are there); returns its kind.
  std::string finished_study(const fs::path& dir) const {
    const std::string journal = journal_path(dir.string());
    std::string first_line;
    {
      std::ifstream in(journal, std::ios::binary);
      std::getline(in, first_line);
    }
    JournalHeader header;
    try {
      const JournalContents head = parse_journal(first_line + "\n", journal);
      if (head.has_header) header = head.header;
    } catch (const ConfigError&) {
      // A damaged header: the study is told apart by its tables alone.
    }
    std::vector<std::string> missing;
    for (const char* file : tables_of(header.kind))
      if (!present(dir / file)) missing.push_back(file);
    if (missing.empty() && !header.kind.empty()) return header.kind;
    std::string recorded;
    try {
      const JournalContents contents = read_journal(journal);
      recorded = "its journal records " + std::to_string(contents.finished.size()) + " of " +
                 std::to_string(contents.header.runs) + " runs";
    } catch (const ConfigError&) {
      recorded = "its journal cannot be read";
    }
    std::string tables;
    for (std::size_t i = 0; i < missing.size(); ++i) tables += (i ? ", " : "") + missing[i];
    const std::string kind = header.kind.empty() ? std::string("study") : header.kind;
    refuse(dir, "holds a " + kind + " that did not finish: " + recorded +
                    (tables.empty() ? std::string() : ", and " + tables + (missing.size() > 1 ? " are" : " is") + " not written") +
                    "; allowed: finish it with the command that started it and " + words_.resume + " (usvtrack " +
                    (header.kind.empty() || header.kind == "compare-seas" ? std::string("COMMAND") : header.kind) +
                    " ... --out DIR " + words_.resume + "), then read it");
  }

  // A study's runs from its study.json, in run order; a kind without study.json, from its folders.
  void study_runs(const fs::path& dir, const fs::path& relative, std::vector<FinishedRun>& runs) {
    const fs::path manifest = dir / "study.json";
    if (!present(manifest)) {
      walk(dir, relative, runs);
      return;
    }
    const JsonValue doc = read_json_file(manifest.string());
    const JsonValue* list = doc.find("runs");
    if (!list || !list->is_array())
      throw ConfigError("'" + printable(manifest.string(), 400) + "' has no \"runs\" array; allowed: a study.json "
                        "as usvtrack writes it");
    for (const auto& entry : list->items()) {
      const JsonValue* folder = entry.find("dir");
      if (!folder || folder->kind() != JsonValue::Kind::string || folder->string().empty())
        throw ConfigError("'" + printable(manifest.string(), 400) + "': a run without its \"dir\"; allowed: a "
                          "study.json as usvtrack writes it");
      const auto text = [&](const char* key) {
        const JsonValue* v = entry.find(key);
        return v && v->kind() == JsonValue::Kind::string ? v->string() : std::string();
      };
      FinishedRun run;
      run.folder = (relative / folder->string()).lexically_normal().string();
      run.has_summary = present(dir / folder->string() / "summary.json");
      run.status = text("status");
      run.reason = text("reason");
      run.controller = text("controller");
      runs.push_back(run);
    }
  }

  // Every folder below dir, in name order; hidden ones (what a --force set aside, .replaced-PID)
  // hold no output of this folder. Returns whether there was any.
  bool walk(const fs::path& dir, const fs::path& relative, std::vector<FinishedRun>& runs) {
    std::vector<fs::path> children;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      if (!name.empty() && name[0] != '.' && e.is_directory(ec) && !e.is_symlink(ec)) children.push_back(e.path());
    }
    std::sort(children.begin(), children.end());
    for (const auto& child : children) {
      std::string ignored;
      classify(child, (relative / child.filename()).lexically_normal(), ignored, runs);
    }
    return !children.empty();
  }

  fs::path top_;
  StudyFolderWords words_;
  bool with_runs_;
};

}  // namespace

FinishedFolder open_finished_folder(const std::string& dir, const StudyFolderWords& words, bool with_runs) {
  return Opener(dir, words, with_runs).open();
}

const char* finished_kind_name(FinishedKind kind) {
  switch (kind) {
    case FinishedKind::run: return "run";
    case FinishedKind::study: return "study";
    case FinishedKind::reproduction: return "reproduction";
    case FinishedKind::other: return "other";
    case FinishedKind::folder: return "folder";
  }
  return "folder";
}

}  // namespace usv
