// studies/storage/output_record: each folder's record of what usvtrack wrote there, the account of a
// folder that tells the tool's files from everyone else's, and the check a resumed study relies on.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "usvtrack/studies/storage/atomic_file.hpp"
#include "usvtrack/studies/storage/file_checksum.hpp"
#include "usvtrack/studies/storage/output_record.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

void write_through_tool(const fs::path& file, const std::string& text) {
  AtomicFile f(file.string());
  f.write(text);
  f.commit();
}

bool names(const FolderAccount& a, const std::string& what) {
  for (const auto& f : a.foreign)
    if (f.find(what) != std::string::npos) return true;
  return false;
}

// An output root for the life of a test case.
struct Root {
  explicit Root(fs::path p) : path(std::move(p)) {
    fs::create_directories(path);
    add_output_root(path);
  }
  ~Root() { remove_output_root(path); }
  fs::path path;
};

}  // namespace

TEST_CASE("a file written through the tool is recorded with the size and SHA-256 of the bytes that went through it") {
  const Root root(scratch_path("record-whole"));
  std::string text;
  for (int i = 0; i < 20000; ++i) text += std::to_string(i) + ",";  // larger than the write buffer
  write_through_tool(root.path / "table.csv", text);
  const std::string record = read_text(root.path / output_record_name);
  CHECK(record.find("\"table.csv\"") != std::string::npos);
  CHECK(record.find(sha256_hex(text)) != std::string::npos);
  CHECK(record.find("\"bytes\": " + std::to_string(text.size())) != std::string::npos);
  CHECK(check_recorded_folder(root.path, {"table.csv"}).empty());
  const FolderAccount account = account_folder(root.path);
  CHECK(account.foreign.empty());
  CHECK(account.tool_entries == std::vector<std::string>{"table.csv"});
}

TEST_CASE("a file written outside every output root leaves no record beside it") {
  const fs::path dir = scratch_path("record-outside");
  fs::create_directories(dir);
  write_through_tool(dir / "sea.csv", "t,eta\n");
  CHECK_FALSE(fs::exists(dir / output_record_name));
}

TEST_CASE("the account of a folder names every file usvtrack did not write, and every one it wrote that was changed") {
  const Root root(scratch_path("record-account"));
  write_through_tool(root.path / "summary.json", "{}\n");
  write_through_tool(root.path / "REPORT.md", "# report\n");
  fs::create_directories(root.path / "runs" / "0");
  start_record(root.path / "runs" / "0");
  write_through_tool(root.path / "runs" / "0" / "summary.json", "{\"run\": 0}\n");
  CHECK(account_folder(root.path).foreign.empty());

  // Someone else's files, beside and inside the tool's, and a file of the tool's edited since.
  { std::ofstream(root.path / "notes.txt") << "mine"; }
  fs::create_directories(root.path / "analysis");
  { std::ofstream(root.path / "analysis" / "fit.py") << "import numpy"; }
  { std::ofstream(root.path / "runs" / "0" / "remark.txt") << "odd run"; }
  { std::ofstream(root.path / "REPORT.md", std::ios::app) << "my conclusions\n"; }
  fs::create_directories(root.path / "empty-of-mine");
  const FolderAccount account = account_folder(root.path);
  CHECK(names(account, "notes.txt (not written by usvtrack)"));
  CHECK(names(account, "analysis/fit.py (not written by usvtrack)"));
  CHECK(names(account, "runs/0/remark.txt (not written by usvtrack)"));
  CHECK(names(account, "REPORT.md (changed since usvtrack wrote it)"));
  CHECK(names(account, "empty-of-mine/ (an empty folder usvtrack did not make)"));
  CHECK(account.foreign.size() == 5);
  CHECK_FALSE(names(account, "summary.json"));
}

TEST_CASE("files with the tool's names that the tool did not write are someone else's") {
  const fs::path dir = scratch_path("record-lookalikes");
  fs::create_directories(dir);
  for (const char* name : {"journal", "summary.json", "study.json", "REPORT.md", ".usvtrack"})
    std::ofstream(dir / name) << "written by hand";
  const FolderAccount account = account_folder(dir);
  for (const char* name : {"journal", "summary.json", "study.json", "REPORT.md"}) CHECK(names(account, name));
  CHECK(account.foreign.size() == 4);  // the lock file holds no one's data
}

TEST_CASE("a file being written and a temporary left by a killed writer belong to the tool") {
  const Root root(scratch_path("record-pending"));
  {
    AtomicFile f((root.path / "timeseries.csv").string());
    f.write("t,x\n");
    CHECK(fs::exists(root.path / "timeseries.csv.tmp"));
    CHECK(account_folder(root.path).foreign.empty());  // as a writer killed now would leave it
  }
  { std::ofstream(root.path / "other.tmp") << "not the tool's"; }
  CHECK(account_folder(root.path).foreign == std::vector<std::string>{"other.tmp (not written by usvtrack)"});
}

TEST_CASE("what a child process writes under a pattern is the tool's, and file by file once it is done") {
  const Root root(scratch_path("record-child"));
  fs::create_directories(root.path / "figures");
  start_record(root.path / "figures");
  record_child_outputs(root.path / "figures", "*");
  { std::ofstream(root.path / "figures" / "trajectory.png") << "png"; }
  CHECK(account_folder(root.path).foreign.empty());  // a script killed now leaves only the tool's files
  record_child_outputs_done(root.path / "figures", "*");
  CHECK(check_recorded_folder(root.path / "figures", {"trajectory.png"}).empty());
  { std::ofstream(root.path / "figures" / "my-edit.png") << "mine"; }
  CHECK(account_folder(root.path).foreign == std::vector<std::string>{"figures/my-edit.png (not written by usvtrack)"});
}

TEST_CASE("the check of a recorded folder names a missing, a changed and a never-finished file") {
  const Root root(scratch_path("record-check"));
  write_through_tool(root.path / "summary.json", "{\"iae\": 1}\n");
  write_through_tool(root.path / "timeseries.csv", "t,x\n0,1\n");
  CHECK(check_recorded_folder(root.path, {"summary.json"}).empty());
  { std::ofstream(root.path / "summary.json") << "{\"iae\": 2}\n"; }  // same size, other bytes
  fs::remove(root.path / "timeseries.csv");
  const auto problems = check_recorded_folder(root.path, {"summary.json", "errors.csv"});
  REQUIRE(problems.size() == 3);
  CHECK(problems[0] == "errors.csv was never written whole");
  CHECK(problems[1] == "summary.json differs from what was written (sha256)");
  CHECK(problems[2] == "timeseries.csv is missing");
  fs::remove(root.path / output_record_name);
  CHECK(check_recorded_folder(root.path, {}) == std::vector<std::string>{"its record .usvtrack-files is missing"});
  CHECK(check_recorded_folder(root.path / "nowhere", {}) == std::vector<std::string>{"the folder is missing"});
}
