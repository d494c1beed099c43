#pragma once
// The output folder of a command: made ready, locked against a second writer (and so is every
// folder inside it), and with --force its previous contents replaced: exactly what usvtrack wrote
// there (its records say what, studies/storage/output_record.hpp), never a file of anyone else's.
// A replacement is a transaction: the previous output goes aside while the command writes, is
// removed once the new output stands (commit) and comes back when the command does not finish
// (roll back), even when the process died: the next command that prepares the folder puts it back.
#include <string>
#include <vector>

#include "usvtrack/studies/storage/output_record.hpp"

namespace usv {

// fresh: a new or empty folder; replace (--force): what usvtrack wrote there before is moved aside
// into DIR/.replaced-PID while this command writes; resume (--resume): the folder is kept as it is.
enum class OutputMode { fresh, replace, resume };

// Creates (or checks) the output folder and locks it for the life of the process: DIR/.usvtrack
// is flock'ed and holds the writer's pid, so a second usvtrack writing the same folder, or a folder
// inside it, is refused naming it. A folder that is not empty is refused unless replaced or resumed;
// --force refuses a folder that holds anything usvtrack did not write (or changed since), naming
// those files, and a folder with a sub-folder another usvtrack is writing. A replacement that a
// dead process left unfinished (DIR/.replaced-PID) is undone first: its previous output comes back.
// Throws ConfigError naming the path and the reason.
void prepare_output_dir(const std::string& path, OutputMode mode);
inline void prepare_output_dir(const std::string& path, bool force) {
  prepare_output_dir(path, force ? OutputMode::replace : OutputMode::fresh);
}

// The outputs of the command stand (it finished, or its runs failed with their summaries written):
// what --force moved aside is removed.
void commit_output_dirs();
// The same for the prepared folder that holds path (a study commits its replacement when its first
// run is journaled: from then on the folder holds a study to resume, not a half-made output).
void commit_output_dir_holding(const std::string& path);

// The command did not finish (bad input found late, a signal, an I/O error, user code that ended the
// process): in each folder whose replacement was not committed, what this command wrote is removed
// and the previous output put back; folders it prepared that hold nothing but its lock and records
// are removed (those it created, whole). Returns the folders whose previous output was put back.
std::vector<std::string> roll_back_output_dirs();
// The name the callers of the first versions used for the same thing.
inline void discard_created_output_dirs() { roll_back_output_dirs(); }

// Every folder whose previous output this process has put back so far.
std::vector<std::string> output_dirs_put_back();

// Whether this process is replacing the folder at path and has not committed it.
bool replacing_output_dir(const std::string& path);

// For a process that outlives its commands (the Python module calls it at the end of each call,
// after committing or rolling back): rolls back what was neither, unlocks the folders this process
// holds and forgets them, so that a later call may write the same folder again.
void release_output_dirs();

// An MPI rank other than 0 writes the run folders of a study whose folder rank 0 prepared: their
// files are recorded as those of a prepared folder (no lock is taken).
void adopt_output_dir(const std::string& path);

// Makes root/relative (relative: "runs/017") inside the folder root as it was prepared: a root that
// was deleted or moved since is not made again (IoError naming it), and the new folder gets its
// record at once, so that it is the tool's even before it holds a file.
void make_output_subfolder(const std::string& root, const std::string& relative);

// Empty while the prepared (or adopted) folder that holds path is still where it was prepared;
// else why not ("'DIR' was deleted or moved while the command ran").
std::string output_dir_gone(const std::string& path);

}  // namespace usv
