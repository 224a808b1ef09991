#pragma once
// For fuzz targets of readers that take a path: the input bytes written to a file of this
// process's own under TMPDIR ("vg_fuzz.<pid>.<name>", so the name's extension is kept), removed
// when the ScratchFile goes (libFuzzer ends with _Exit: nothing may wait for static destructors).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <unistd.h>

namespace vg::fuzzing {

class ScratchFile {
 public:
  ScratchFile(const std::string& name, const std::uint8_t* data, std::size_t size)
      : path_(std::filesystem::temp_directory_path() /
              ("vg_fuzz." + std::to_string(::getpid()) + "." + name)) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace vg::fuzzing
