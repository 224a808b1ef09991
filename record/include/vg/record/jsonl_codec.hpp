#pragma once
// The JSONL record of docs/design.md 6: one JSON object per line, one line per published sample.
//   stamp_ns   = the capture stamp of the frame (header.capture_ns);
//   capture_ns = optional alias of stamp_ns on input;
//   publish_ns = optional, written when non-zero.
// A lost pose omits its pose fields (null is accepted on input). Decoding reports the line,
// the field and what is wrong; encoding rejects what validate() rejects.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "vg/record/samples.hpp"

namespace vg::record {

class JsonlError : public std::runtime_error {
 public:
  // line: 1-based line number, 0 when unknown; field: the JSON key at fault, may be empty;
  // source: the file, may be empty. what() reads "<source>: line N: \"field\": reason".
  JsonlError(std::size_t line, std::string field, std::string reason, std::string source = {});
  std::size_t line() const noexcept { return line_; }
  const std::string& field() const noexcept { return field_; }
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::size_t line_;
  std::string field_;
  std::string reason_;
};

// One line of JSON, without the trailing newline. Throws JsonlError (line 0) on an invalid
// sample (NaN, inf, absurd value, lost sample carrying a pose ...).
std::string to_jsonl(const Sample& sample);

// Parses one line (a trailing '\r' or '\n' is ignored). line_number goes into the errors.
Sample from_jsonl(std::string_view line, std::size_t line_number = 0);

// The same on a parsed JSON object, for formats that embed samples (interaction scenarios).
// With UnknownKeys::Ignore, keys this codec does not know are left for the caller.
enum class UnknownKeys { Reject, Ignore };
nlohmann::json to_json_object(const Sample& sample);
Sample from_json_object(const nlohmann::json& object, std::size_t line_number = 0,
                        UnknownKeys unknown = UnknownKeys::Reject);

}  // namespace vg::record
