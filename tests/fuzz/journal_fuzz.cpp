// Fuzzes the study journal's parser (DIR/journal, read by --resume after any interruption, a torn
// or altered file included). The only allowed outcomes are the journal's contents or a
// ConfigError; and what it reads back must write the same record again: a record the parser
// accepts, written with journal_run_line, parses to the same fields.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/storage/journal.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const usv::JournalContents journal = usv::parse_journal(text, "fuzz/journal");
    if (journal.valid_bytes > text.size()) std::abort();
    for (const auto& [index, result] : journal.finished) {
      const std::string line = usv::journal_run_line(index, journal.labels.at(index), result);
      const usv::JournalContents again =
          usv::parse_journal(usv::journal_header_line(journal.header) + line, "fuzz/again");
      if (again.finished.size() != 1 || usv::journal_run_line(index, again.labels.at(index), again.finished.at(index)) != line)
        std::abort();  // a record does not read back as it was written
    }
  } catch (const usv::ConfigError&) {
    // bad input, reported as such: the allowed outcome
  }
  return 0;
}
