#pragma once
// DIR/.usvtrack-files: what usvtrack wrote in one folder, file by file, so that --force replaces
// exactly that (and refuses a folder holding anything else, naming it) and --resume can tell that
// a finished run's folder still holds what was written. Every folder with files of the tool has its
// own record, written by the one process that writes that folder (a run's folder by the rank that
// ran it); a folder of folders (runs/) needs none. Only folders inside an output root (a folder a
// command prepared, or a study folder an MPI rank was handed) are recorded: a file written
// elsewhere (`waves --export FILE`) leaves no record beside it.
//
// The record is JSON, rewritten whole (through a temporary file and a rename) as entries change:
//   {"usvtrack_files": 1, "entries": [{"name": "summary.json", "kind": "whole", "bytes": 812,
//    "mtime_ns": "1734567890123456789", "sha256": "..."}, {"name": "journal", "kind": "appended"}, ...]}
// Kinds: whole (written in one piece and renamed into place; bytes, modification time and SHA-256
// say what it was), appended (a file that grows and checks itself: the journal) and pending (being
// written: NAME and NAME.tmp belong to the tool; a NAME with '*' or '?' is a pattern, the files a
// child process is writing).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace usv {

inline constexpr const char* output_record_name = ".usvtrack-files";
// The file that marks and locks an output folder (studies/storage/output_dir.hpp).
inline constexpr const char* output_lock_name = ".usvtrack";

// An output root: files written under it are recorded. Registered by prepare_output_dir (and by an
// MPI rank for the study folder it writes runs into); forgotten when its command ends.
void add_output_root(const std::filesystem::path& root);
void remove_output_root(const std::filesystem::path& root);
void clear_output_roots();

// Entries of the record of file's folder, when that folder is inside an output root (else nothing
// happens). Throw IoError when the record cannot be written.
void record_pending_file(const std::filesystem::path& file);
void record_whole_file(const std::filesystem::path& file, std::uintmax_t bytes, const std::string& sha256);
void record_appended_file(const std::filesystem::path& file);
// A record with no entry yet in folder (inside an output root), unless it has one: a folder the tool
// made is the tool's before it holds a file.
void start_record(const std::filesystem::path& folder);
// Files a child process (a plotting script) writes into folder, named by a pattern (fnmatch:
// "*", "claims_*.png"): while it runs, every name the pattern matches is the tool's; when it is
// done, each such file becomes a whole entry (with its digest) and the pattern goes, so that a file
// added there later by someone else is told apart. A script killed on the way leaves the pattern,
// and its partial files stay the tool's.
void record_child_outputs(const std::filesystem::path& folder, const std::string& pattern);
void record_child_outputs_done(const std::filesystem::path& folder, const std::string& pattern);

// What a folder holds that is not usvtrack's (for --force), by relative path with the reason:
// "notes.txt (not written by usvtrack)", "REPORT.md (changed since usvtrack wrote it)". The lock
// file, the records, a pending file's temporary and a folder with a record, or whose contents are
// all the tool's, belong to the tool; an empty folder without a record does not.
// Sub-folders locked by another process are named with its pid in `locked`.
struct FolderAccount {
  std::vector<std::string> foreign;
  std::vector<std::string> locked;
  std::vector<std::string> tool_entries;  // the top-level entries that are the tool's, bookkeeping aside
};
FolderAccount account_folder(const std::filesystem::path& folder);

// Whether folder's record exists and every whole file it lists is there with its size and SHA-256,
// and each of `required` is listed and there: the problems found, each naming the file ("summary.json
// is missing", "timeseries.csv differs from what was written (sha256)"); empty when intact.
std::vector<std::string> check_recorded_folder(const std::filesystem::path& folder,
                                               const std::vector<std::string>& required);

// The pid written in folder/.usvtrack when another process holds its lock ("unknown" when it wrote
// none); empty when the folder has no lock file, or nobody else holds it. A folder that is an output
// root of this process is never "held by another".
std::string folder_lock_holder(const std::filesystem::path& folder);

// Whether name is one of the files the tool keeps beside its outputs (the lock, the record, its
// temporary, and DIR/.replaced-PID, where --force keeps a previous output while it replaces it).
bool is_bookkeeping_name(const std::string& name);

}  // namespace usv
