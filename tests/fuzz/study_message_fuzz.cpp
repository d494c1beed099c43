// Fuzzes the decoders of the messages the processes of an MPI study send each other (a study's
// plan with its config's text, the results of its runs). The only allowed outcomes are a decoded value or a
// std::runtime_error; anything else (another exception, a crash, a sanitizer report, an
// allocation the message cannot hold) is a finding. A decoded study is encoded again and must give
// the same bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "usvtrack/studies/execution/messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (data[0] & 1) {
      const usv::StudyDefinition study = usv::decode_study(bytes);
      if (usv::encode_study(study) != bytes) std::abort();
    } else {
      std::size_t offset = 0;
      while (offset < bytes.size()) {
        const std::size_t before = offset;
        (void)usv::read_run_result(bytes, offset);
        if (offset <= before || offset > bytes.size()) std::abort();
      }
    }
  } catch (const std::runtime_error&) {
    // a malformed message, reported as such: the allowed outcome
  }
  return 0;
}
