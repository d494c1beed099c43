#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/journal.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
namespace fs = std::filesystem;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_bits(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || same_bits(*a, *b));
}

bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a[0], b[0]) && same_bits(a[1], b[1]) && same_bits(a[2], b[2]);
}

// Every field of a StudyRunResult, doubles compared bit for bit.
bool identical(const StudyRunResult& a, const StudyRunResult& b) {
  const auto &m = a.metrics, &n = b.metrics;
  bool same = a.status == b.status && a.reason == b.reason && a.controller == b.controller &&
              same_bits(a.t_final, b.t_final) && a.steps == b.steps && a.rhs_evals == b.rhs_evals &&
              same_bits(a.wall_s, b.wall_s);
  same = same && same_bits(m.iae, n.iae) && same_bits(m.itae, n.itae) && same_bits(m.control_energy, n.control_energy);
  for (int i = 0; i < 3; ++i) same = same && same_bits(m.convergence_time[i], n.convergence_time[i]);
  same = same && same_bits(m.convergence_time_overall, n.convergence_time_overall) &&
         m.tolerance_crossings == n.tolerance_crossings && same_bits(m.duration, n.duration) &&
         same_bits(m.tolerance, n.tolerance) && same_bits(m.predefined_time, n.predefined_time);
  return same && same_bits(m.peak_tau, n.peak_tau) && same_bits(m.tau_total_variation, n.tau_total_variation) &&
         same_bits(m.chattering_index, n.chattering_index) && m.samples == n.samples;
}

// A completed run whose numbers are hard to print exactly: no short decimal form, extremes,
// a subnormal, a negative zero.
StudyRunResult awkward_run() {
  StudyRunResult r;
  r.status = RunStatus::completed;
  r.controller = "pt-ntsmc";
  auto& m = r.metrics;
  m.iae = Vec3(0.1 + 0.2, 1.0 / 3.0, std::nextafter(1.0, 2.0));
  m.itae = Vec3(1e-300, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max());
  m.control_energy = Vec3(-0.0, 123456789.123456789, 2.0 / 7.0);
  m.convergence_time = {std::optional<double>(7.0 / 3.0), std::nullopt, std::optional<double>(std::numbers::pi)};
  m.convergence_time_overall = std::nullopt;
  m.tolerance_crossings = {3, 0, 11};
  m.duration = 2.0;
  m.tolerance = Vec3(0.02, 0.1 + 0.2, 5e-3);
  m.predefined_time = 1.1;
  m.peak_tau = Vec3(std::sqrt(2.0), -std::exp(1.0), 1e22);
  m.tau_total_variation = Vec3(0.7, 0.0, 5e-324);
  m.chattering_index = Vec3(std::numbers::e, 1.0 / 9.0, 17.0);
  m.samples = 2001;
  r.t_final = 2.0000000000000004;
  r.steps = 1234;
  r.rhs_evals = 98765;
  r.wall_s = 0.012345678901234567;
  return r;
}

// A failed run whose reason holds every character the format escapes.
StudyRunResult failed_run() {
  StudyRunResult r;
  r.status = RunStatus::failed;
  r.reason = "CV_ERR_FAILURE at t = 0.5:\ttab, \"quote\", back\\slash\nsecond line\r";
  r.controller = "adaptive-pt-ntsmc";
  r.metrics.predefined_time = std::nullopt;
  r.wall_s = 0.5;
  return r;
}

const JournalHeader header{"sweep", 3, "0123456789abcdef"};

}  // namespace

TEST_CASE("a run read back from the journal equals the run written, every double to the last bit") {
  const std::string text = journal_header_line(header) + journal_run_line(0, "0", awkward_run()) +
                           journal_run_line(2, "label with\ttab", failed_run());
  const JournalContents j = parse_journal(text, "journal");
  REQUIRE(j.has_header);
  CHECK(j.header.kind == "sweep");
  CHECK(j.header.runs == 3);
  CHECK(j.header.fingerprint == header.fingerprint);
  CHECK_FALSE(j.torn_tail);
  CHECK(j.valid_bytes == text.size());
  REQUIRE(j.finished.size() == 2);
  CHECK(identical(j.finished.at(0), awkward_run()));
  CHECK(identical(j.finished.at(2), failed_run()));
  CHECK(j.labels.at(2) == "label with\ttab");
  // Written again, a read-back record is the same line: nothing is lost or rounded.
  CHECK(journal_run_line(0, "0", j.finished.at(0)) == journal_run_line(0, "0", awkward_run()));
  // One record per line: escaped line breaks never split a record.
  CHECK(std::count(text.begin(), text.end(), '\n') == 3);
}

TEST_CASE("a journal cut anywhere inside its last record keeps exactly the records before it") {
  const std::string intact = journal_header_line(header) + journal_run_line(1, "1", awkward_run());
  const std::string last = journal_run_line(0, "0", failed_run());
  // Every length a kill can leave, from the first byte of the record to all but its newline.
  for (std::size_t cut = 1; cut < last.size(); ++cut) {
    const JournalContents j = parse_journal(intact + last.substr(0, cut), "journal");
    INFO("cut after " << cut << " bytes");
    REQUIRE(j.finished.size() == 1);
    CHECK(j.finished.count(1) == 1);
    CHECK(j.torn_tail);
    CHECK(j.valid_bytes == intact.size());
  }
  // A whole last line whose bytes were not all written (zeros from a power cut) is dropped too.
  std::string zeroed = last;
  std::fill(zeroed.begin() + 10, zeroed.end() - 1, '\0');
  const JournalContents j = parse_journal(intact + zeroed, "journal");
  CHECK(j.finished.size() == 1);
  CHECK(j.torn_tail);
  // A journal cut inside its header has no run and no header: the study starts afresh.
  const std::string h = journal_header_line(header);
  const JournalContents empty = parse_journal(h.substr(0, h.size() / 2), "journal");
  CHECK_FALSE(empty.has_header);
  CHECK(empty.finished.empty());
  CHECK(empty.valid_bytes == 0);
}

TEST_CASE("a damaged record before the last one is an error naming its line, never dropped") {
  std::string first = journal_run_line(0, "0", awkward_run());
  first[first.find("pt-ntsmc")] = 'q';  // one altered byte: its hash no longer matches
  const std::string text = journal_header_line(header) + first + journal_run_line(1, "1", failed_run());
  CHECK_THROWS_WITH(parse_journal(text, "DIR/journal"), Catch::Contains("DIR/journal line 2") &&
                                                             Catch::Contains("damaged"));
  // A record of a run the study does not have is refused as well.
  const std::string beyond = journal_header_line(header) + journal_run_line(7, "7", failed_run());
  CHECK_THROWS_WITH(parse_journal(beyond, "DIR/journal"), Catch::Contains("run 7 of a study of 3 runs"));
  const std::string twice =
      journal_header_line(header) + journal_run_line(1, "1", failed_run()) + journal_run_line(1, "1", failed_run());
  CHECK_THROWS_WITH(parse_journal(twice, "DIR/journal"), Catch::Contains("recorded twice"));
}

TEST_CASE("a journal resumed after a torn record continues on a clean line") {
  const auto dir = usv::testing::scratch_path("journal-writer");
  fs::create_directories(dir);
  const std::string path = journal_path(dir.string());
  {
    JournalWriter w = JournalWriter::create(path, header);
    w.append_run(0, "0", awkward_run());
  }
  {
    std::ofstream torn(path, std::ios::app | std::ios::binary);
    torn << journal_run_line(1, "1", failed_run()).substr(0, 25);  // what a kill mid-write leaves
  }
  const JournalContents before = read_journal(path);
  REQUIRE(before.torn_tail);
  REQUIRE(before.finished.size() == 1);
  {
    JournalWriter w = JournalWriter::resume(path, before.valid_bytes);
    w.append_run(1, "1", failed_run());
    w.append_run(2, "2", awkward_run());
  }
  const JournalContents after = read_journal(path);
  CHECK_FALSE(after.torn_tail);
  REQUIRE(after.finished.size() == 3);
  CHECK(identical(after.finished.at(1), failed_run()));
  CHECK(identical(after.finished.at(2), awkward_run()));
  CHECK(fs::file_size(path) == after.valid_bytes);
  // A new journal replaces the old one.
  { JournalWriter w = JournalWriter::create(path, {"compare", 2, "ffffffffffffffff"}); }
  const JournalContents fresh = read_journal(path);
  CHECK(fresh.header.kind == "compare");
  CHECK(fresh.finished.empty());
}

