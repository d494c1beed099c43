#pragma once
// The output folder of a command: made ready, locked against a second writer, and with --force its
// previous contents replaced as a whole.
#include <optional>
#include <string>

namespace usv {

// fresh: a new or empty folder; replace (--force): what a usvtrack command wrote there before is
// moved aside into DIR/.replaced-PID while this command writes, and removed when it ends; resume
// (--resume): the folder is kept as it is.
enum class OutputMode { fresh, replace, resume };

// Creates (or checks) the output folder and locks it for the life of the process: DIR/.usvtrack
// is flock'ed and holds the writer's pid, so a second usvtrack writing the same folder is refused
// naming it. A folder that is not empty is refused unless replaced or resumed; --force replaces only
// a folder a usvtrack command wrote (one with a .usvtrack, or its summary.json, study.json, journal
// or REPORT.md), never others. Throws ConfigError naming the path and the reason.
void prepare_output_dir(const std::string& path, OutputMode mode);
inline void prepare_output_dir(const std::string& path, bool force) {
  prepare_output_dir(path, force ? OutputMode::replace : OutputMode::fresh);
}

// Bad input found after the output folder was prepared: removes the folders this process created
// while they hold no file, and puts back what --force had moved aside, so that nothing is lost.
void discard_created_output_dirs();

// What the end of the process does, for a process that outlives its commands (the Python module
// calls it at the end of each call): removes what --force moved aside, unlocks the folders this
// process holds and forgets them, so that a later call may write the same folder again.
void release_output_dirs();

// The pid (as its lock file records it) of another process that holds path's lock, so that a
// reader can refuse a folder still being written; empty when no other process holds it (no lock
// file, unlocked, or held by this process). A query: it takes the lock for no longer than the test.
std::optional<std::string> output_dir_writer(const std::string& path);

// The file that marks and locks an output folder.
inline constexpr const char* output_lock_name = ".usvtrack";

}  // namespace usv
