#pragma once
// The files one run of a tool reads and writes, checked before anything is written:
// - an output that is one of the run's inputs (the same file, by std::filesystem::equivalent:
//   hard links and symbolic links included) is always refused;
// - an output that exists is refused unless the run was given --overwrite;
// - two outputs of the run that are the same file are refused.
// An output folder (a recording of frames) names the files it writes with a predicate; it
// "exists" when the folder holds one of them, and with --overwrite clear_folders() removes
// them all before the run, so an old recording never mixes with the new one.
//   vg::cli::OutputPaths paths(overwrite);
//   paths.add_input("--camera", camera_file);
//   paths.add_output_file("--record", record);
//   paths.check();          // throws OutputPathError naming the option and the path
//   paths.clear_folders();  // with --overwrite
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace vg::cli {

class OutputPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Whether a file name (no folder) is one an output folder writes.
using OwnedName = std::function<bool(const std::string& file_name)>;

class OutputPaths {
 public:
  explicit OutputPaths(bool overwrite) : overwrite_(overwrite) {}

  // A file the run reads (a folder: every file in it). Paths that do not exist are skipped:
  // the tool reports those itself.
  void add_input(const std::string& option, const std::filesystem::path& path);
  void add_output_file(const std::string& option, const std::filesystem::path& path);
  void add_output_folder(const std::string& option, const std::filesystem::path& dir,
                         OwnedName owned);

  // Throws OutputPathError: "OPTION PATH: is the input OPTION2 PATH2 of this run, ..." or
  // "OPTION PATH: exists; give --overwrite to replace it".
  void check() const;
  // Removes the files every output folder owns (only with --overwrite; after check()).
  void clear_folders() const;

 private:
  struct Entry {
    std::string option;
    std::filesystem::path path;
    OwnedName owned;  // folders only
  };
  void check_file(const Entry& out) const;
  void check_folder(const Entry& out) const;
  std::optional<Entry> input_at(const std::filesystem::path& existing) const;
  std::vector<std::filesystem::path> owned_files(const Entry& folder) const;

  bool overwrite_;
  std::vector<Entry> inputs_, files_, folders_;
};

// Why a file cannot be written at `path` (its folder does not exist, is no folder, is not
// writable, or the path is a folder), or nullopt. Nothing is created.
std::optional<std::string> unwritable_reason(const std::filesystem::path& path);

// Names of the form DIGITS + suffix with at least `digits` digits (what printf's %06d
// writes), e.g. 000012.png, 1234567.png.
OwnedName numbered_files(int digits, const std::string& suffix);

}  // namespace vg::cli
