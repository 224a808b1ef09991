#pragma once
// For fuzz targets of readers that take a path: the input bytes written to one file in a
// directory of this process's own (under TMPDIR), removed at exit.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <unistd.h>

namespace vg::fuzzing {

class ScratchDir {
 public:
  ScratchDir()
      : dir_(std::filesystem::temp_directory_path() / ("vg_fuzz." + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

// Writes the bytes to <scratch dir>/<name> (replacing it) and returns that path.
inline std::filesystem::path write_scratch_file(const std::string& name, const std::uint8_t* data,
                                                std::size_t size) {
  static const ScratchDir dir;
  const auto path = dir.path() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace vg::fuzzing
