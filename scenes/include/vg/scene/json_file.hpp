#pragma once
// Reading JSON files (scenes, scenarios, interaction configs) with errors that say where:
// "file:line:column: what is wrong". nlohmann's parse_error gives a byte offset; we turn it
// into line and column, and we locate semantic errors (wrong type, missing key) by their
// JSON pointer in the original text.
#include <filesystem>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace vg::scene {

// An error in a JSON input file; what() is "file:line:column: message".
class JsonFileError : public std::runtime_error {
 public:
  JsonFileError(const std::string& file, int line, int column, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  std::string file_;
  int line_;
  int column_;
};

// A parsed JSON document that remembers its text, so later checks can report lines.
class JsonFile {
 public:
  // Throws JsonFileError when the file cannot be read or is not valid JSON.
  static JsonFile load(const std::filesystem::path& path);
  // The same from text in memory (name is used in messages).
  static JsonFile parse(const std::string& text, const std::string& name);

  const nlohmann::json& root() const { return root_; }
  const std::string& name() const { return name_; }
  const std::filesystem::path& directory() const { return directory_; }

  // 1-based line and column of the value at `pointer` (or its closest existing parent).
  std::pair<int, int> position(const nlohmann::json::json_pointer& pointer) const;
  // Throws JsonFileError located at the value `pointer` (or its closest existing parent).
  [[noreturn]] void fail(const nlohmann::json::json_pointer& pointer,
                         const std::string& message) const;

 private:
  std::string name_;
  std::filesystem::path directory_;
  std::string text_;
  nlohmann::json root_;
};

// 1-based line and column of byte `offset` in `text`.
std::pair<int, int> line_column(const std::string& text, std::size_t offset);

// Byte offset in `text` (valid JSON) of the value at `pointer`, or of its deepest existing
// ancestor when the pointer does not exist.
std::size_t locate_pointer(const std::string& text, const nlohmann::json::json_pointer& pointer);

}  // namespace vg::scene

namespace vg::scene {

// A typed view of one value inside a JsonFile; every accessor fails with a located error
// ("scene.json:12:17: /objects/1/radius: expected a number, got string").
class JsonValue {
 public:
  explicit JsonValue(const JsonFile& file);  // the document's root
  JsonValue(const JsonFile& file, nlohmann::json::json_pointer pointer);

  const nlohmann::json& json() const { return *value_; }
  const nlohmann::json::json_pointer& pointer() const { return pointer_; }
  const JsonFile& file() const { return *file_; }

  bool has(const std::string& key) const;
  JsonValue operator[](const std::string& key) const;  // the key must exist
  JsonValue at(std::size_t index) const;               // the value must be an array
  std::size_t size() const;                            // array length

  double number() const;    // finite number
  double positive() const;  // finite number > 0
  std::string string() const;
  bool boolean() const;
  template <std::size_t N>
  std::array<double, N> numbers() const {
    require_array(N);
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = at(i).number();
    return out;
  }

  double number_or(const std::string& key, double fallback) const;
  double positive_or(const std::string& key, double fallback) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  template <std::size_t N>
  std::array<double, N> numbers_or(const std::string& key, std::array<double, N> fallback) const {
    return has(key) ? (*this)[key].numbers<N>() : fallback;
  }

  void require_object() const;
  void require_array(std::size_t exact_size = 0) const;  // 0: any size
  // Fails on a key not in `known` (catches typos such as "positon").
  void allow_only(std::initializer_list<const char*> known) const;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  const JsonFile* file_;
  nlohmann::json::json_pointer pointer_;
  const nlohmann::json* value_;
};

}  // namespace vg::scene
