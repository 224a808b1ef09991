// libFuzzer target for the JSONL record (docs/design.md 6): any bytes are a record file, read
// with JsonlReader (which decodes each line with from_jsonl and so checks it with validate()).
// The contract: every line decodes or the reader throws a JsonlError naming a line of the file;
// every decoded sample encodes again with to_jsonl, and that line decodes to a sample that
// encodes to the same line (nothing accepted is lost or changed on the way back). A crash, a
// sanitizer report, any other exception, a 10 s hang or 1 GB of memory is a finding.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "vg/fuzzing/scratch_file.hpp"
#include "vg/record/jsonl_codec.hpp"
#include "vg/record/jsonl_reader.hpp"

namespace {

void check_round_trip(const vg::record::Sample& sample) {
  const std::string line = vg::record::to_jsonl(sample);  // a JsonlError here is a finding
  const std::string again = vg::record::to_jsonl(vg::record::from_jsonl(line));
  if (again != line) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const vg::fuzzing::ScratchFile scratch("fuzz.jsonl", data, size);
  const auto& path = scratch.path();
  const auto lines = static_cast<std::size_t>(std::count(data, data + size, '\n')) + 1;
  vg::record::JsonlReader reader(path);
  try {
    while (const auto sample = reader.next()) check_round_trip(*sample);
  } catch (const vg::record::JsonlError& e) {
    if (e.line() < 1 || e.line() > lines) std::abort();
    if (std::string(e.what()).rfind(path.string() + ":", 0) != 0) std::abort();
  }
  return 0;
}
