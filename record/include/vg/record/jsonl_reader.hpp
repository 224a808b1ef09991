#pragma once
// Reads a JSONL record line by line (blank lines are skipped).
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include "vg/record/samples.hpp"

namespace vg::record {

class JsonlReader {
 public:
  // Throws std::system_error with the path when the file cannot be opened.
  explicit JsonlReader(const std::filesystem::path& path);

  // The next sample, nullopt at the end. Throws JsonlError naming the line on bad input.
  std::optional<Sample> next();
  // Line number of the last line read (1-based).
  std::size_t line_number() const noexcept { return line_; }

  // The whole file; throws JsonlError on the first bad line.
  static std::vector<Sample> read_all(const std::filesystem::path& path);

 private:
  std::filesystem::path path_;
  std::ifstream in_;
  std::size_t line_{0};
};

}  // namespace vg::record
