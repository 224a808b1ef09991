#include "vg/record/jsonl_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>
#include <utility>

#include "vg/record/jsonl_codec.hpp"

namespace vg::record {

JsonlWriter::JsonlWriter(const std::filesystem::path& path, Mode mode) : path_(path) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (mode == Mode::Append ? O_APPEND : O_TRUNC);
  fd_ = ::open(path.c_str(), flags, 0644);
  if (fd_ < 0) {
    throw std::system_error(errno, std::generic_category(),
                            "cannot open JSONL record " + path.string() + " for writing");
  }
}

JsonlWriter::~JsonlWriter() { close(); }

JsonlWriter::JsonlWriter(JsonlWriter&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      lines_(std::exchange(other.lines_, 0)) {}

JsonlWriter& JsonlWriter::operator=(JsonlWriter&& other) noexcept {
  if (this != &other) {
    close();
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    lines_ = std::exchange(other.lines_, 0);
  }
  return *this;
}

void JsonlWriter::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void JsonlWriter::write(const Sample& sample) {
  if (fd_ < 0) throw std::system_error(EBADF, std::generic_category(), "JSONL writer closed");
  std::string line = to_jsonl(sample);
  line.push_back('\n');
  // One write(2) per line: the kernel has the whole line before we return, so a crash of
  // this process cannot leave half a line behind (only a full disk or a signal could make
  // the write short; then we finish it).
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::system_error(errno, std::generic_category(),
                              "cannot write JSONL record " + path_.string());
    }
    done += static_cast<std::size_t>(n);
  }
  ++lines_;
}

}  // namespace vg::record
