#include "vg/record/jsonl_reader.hpp"

#include <cerrno>
#include <string>
#include <system_error>

#include "vg/record/jsonl_codec.hpp"

namespace vg::record {

JsonlReader::JsonlReader(const std::filesystem::path& path) : path_(path), in_(path) {
  if (!in_) {
    throw std::system_error(errno ? errno : ENOENT, std::generic_category(),
                            "cannot open JSONL record " + path.string());
  }
}

std::optional<Sample> JsonlReader::next() {
  std::string line;
  while (std::getline(in_, line)) {
    ++line_;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      return from_jsonl(line, line_);
    } catch (const JsonlError& e) {
      const bool last_line_cut = in_.eof();  // getline hit the end without a newline
      throw JsonlError(
          line_, e.field(),
          e.reason() + (last_line_cut ? " (the last line has no newline: cut short?)" : ""),
          path_.string());
    }
  }
  if (in_.bad()) {
    throw std::system_error(errno ? errno : EIO, std::generic_category(),
                            "cannot read JSONL record " + path_.string());
  }
  return std::nullopt;
}

std::vector<Sample> JsonlReader::read_all(const std::filesystem::path& path) {
  JsonlReader reader(path);
  std::vector<Sample> out;
  while (auto s = reader.next()) out.push_back(std::move(*s));
  return out;
}

}  // namespace vg::record
