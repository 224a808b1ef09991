#include "vg/cli/output_paths.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>

namespace vg::cli {
namespace fs = std::filesystem;

namespace {

bool is_there(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

// The path as it will be opened, for comparing outputs that do not exist yet.
fs::path normal(const fs::path& p) {
  std::error_code ec;
  const fs::path n = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? p.lexically_normal() : n;
}

std::string list_of(const std::vector<fs::path>& files) {
  std::string s = files.front().filename().string();
  if (files.size() > 1) s += ", ...";
  return s;
}

}  // namespace

void OutputPaths::add_input(const std::string& option, const fs::path& path) {
  if (path.empty() || !is_there(path)) return;
  inputs_.push_back({option, path, {}});
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return;
  for (const auto& e : fs::directory_iterator(path, ec))
    if (!e.is_directory(ec)) inputs_.push_back({option, e.path(), {}});
}

void OutputPaths::add_output_file(const std::string& option, const fs::path& path) {
  files_.push_back({option, path, {}});
}

void OutputPaths::add_output_folder(const std::string& option, const fs::path& dir,
                                    OwnedName owned) {
  folders_.push_back({option, dir, std::move(owned)});
}

std::optional<OutputPaths::Entry> OutputPaths::input_at(const fs::path& existing) const {
  for (const Entry& in : inputs_)
    if (same_file(in.path, existing)) return in;
  return std::nullopt;
}

std::vector<fs::path> OutputPaths::owned_files(const Entry& folder) const {
  std::vector<fs::path> owned;
  std::error_code ec;
  if (!fs::is_directory(folder.path, ec)) return owned;
  for (const auto& e : fs::directory_iterator(folder.path, ec))
    if (folder.owned(e.path().filename().string())) owned.push_back(e.path());
  std::sort(owned.begin(), owned.end());
  return owned;
}

void OutputPaths::check_file(const Entry& out) const {
  if (!is_there(out.path)) return;
  if (const auto in = input_at(out.path))
    throw OutputPathError(out.option + " " + out.path.string() + ": is the input " + in->option +
                          " " + in->path.string() + " of this run; an output never replaces an " +
                          "input");
  if (!overwrite_)
    throw OutputPathError(out.option + " " + out.path.string() +
                          ": exists; give --overwrite to replace it");
}

void OutputPaths::check_folder(const Entry& out) const {
  std::error_code ec;
  if (is_there(out.path) && !fs::is_directory(out.path, ec))
    throw OutputPathError(out.option + " " + out.path.string() + ": exists and is not a folder");
  const std::vector<fs::path> owned = owned_files(out);
  for (const fs::path& file : owned)
    if (const auto in = input_at(file))
      throw OutputPathError(out.option + " " + out.path.string() + ": would replace " +
                            file.filename().string() + ", the input " + in->option + " " +
                            in->path.string() + " of this run; an output never replaces an input");
  if (!owned.empty() && !overwrite_)
    throw OutputPathError(out.option + " " + out.path.string() + ": holds " +
                          std::to_string(owned.size()) + " files this output writes (" +
                          list_of(owned) + "); give --overwrite to replace them");
}

void OutputPaths::check() const {
  for (const Entry& f : files_) check_file(f);
  for (const Entry& d : folders_) check_folder(d);
  for (std::size_t i = 0; i < files_.size(); ++i) {
    const fs::path p = normal(files_[i].path);
    for (std::size_t j = i + 1; j < files_.size(); ++j)
      if (p == normal(files_[j].path))
        throw OutputPathError(files_[j].option + " " + files_[j].path.string() +
                              ": is also the output " + files_[i].option);
    for (const Entry& d : folders_)
      if (p.parent_path() == normal(d.path) && d.owned(p.filename().string()))
        throw OutputPathError(files_[i].option + " " + files_[i].path.string() +
                              ": is a file the output " + d.option + " writes");
  }
}

void OutputPaths::clear_folders() const {
  if (!overwrite_) return;
  for (const Entry& d : folders_)
    for (const fs::path& file : owned_files(d)) {
      std::error_code ec;
      fs::remove(file, ec);
      if (ec)
        throw OutputPathError(d.option + " " + d.path.string() + ": cannot remove " +
                              file.string() + ": " + ec.message());
    }
}

std::optional<std::string> unwritable_reason(const fs::path& path) {
  if (path.empty() || !path.has_filename()) return "no file name";
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "is a folder";
  if (is_there(path) && ::access(path.c_str(), W_OK) != 0)
    return std::string("is not writable (") + std::strerror(errno) + ")";
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!is_there(dir)) return "the folder " + dir.string() + " does not exist";
  if (!fs::is_directory(dir, ec)) return dir.string() + " is not a folder";
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    return "the folder " + dir.string() + " is not writable (" + std::strerror(errno) + ")";
  return std::nullopt;
}

OwnedName numbered_files(int digits, const std::string& suffix) {
  return [digits, suffix](const std::string& name) {
    const auto n = static_cast<std::size_t>(digits);
    if (name.size() < n + suffix.size() ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      return false;
    return std::all_of(name.begin(), name.end() - static_cast<std::ptrdiff_t>(suffix.size()),
                       [](unsigned char c) { return std::isdigit(c) != 0; });
  };
}

}  // namespace vg::cli
