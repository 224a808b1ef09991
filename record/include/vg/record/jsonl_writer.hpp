#pragma once
// Appends samples to a JSONL file, one complete line per write(2): nothing is buffered in the
// process, so a crash leaves a valid file up to the last complete sample.
#include <cstddef>
#include <filesystem>

#include "vg/record/samples.hpp"

namespace vg::record {

class JsonlWriter {
 public:
  enum class Mode { Truncate, Append };
  // Throws std::system_error with the path when the file cannot be opened.
  explicit JsonlWriter(const std::filesystem::path& path, Mode mode = Mode::Truncate);
  ~JsonlWriter();
  JsonlWriter(JsonlWriter&& other) noexcept;
  JsonlWriter& operator=(JsonlWriter&& other) noexcept;
  JsonlWriter(const JsonlWriter&) = delete;
  JsonlWriter& operator=(const JsonlWriter&) = delete;

  // Throws JsonlError for an invalid sample (nothing is written) and std::system_error on
  // an I/O failure.
  void write(const Sample& sample);
  std::size_t lines_written() const noexcept { return lines_; }
  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  void close() noexcept;
  std::filesystem::path path_;
  int fd_{-1};
  std::size_t lines_{0};
};

}  // namespace vg::record
