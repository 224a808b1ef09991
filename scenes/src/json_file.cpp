#include "vg/scene/json_file.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include "vg/scene/limits.hpp"

namespace vg::scene {

JsonFileError::JsonFileError(const std::string& file, int line, int column,
                             const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                         message),
      file_(file),
      line_(line),
      column_(column) {}

std::pair<int, int> line_column(const std::string& text, std::size_t offset) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

namespace {

// A minimal scanner over text already known to be valid JSON, used only to find where a
// value starts.
class PointerScanner {
 public:
  explicit PointerScanner(const std::string& text) : text_(text) {}

  std::size_t find(const std::vector<std::string>& tokens) {
    skip_space();
    std::size_t best = pos_;
    for (const auto& token : tokens) {
      skip_space();
      if (pos_ >= text_.size()) break;
      const char c = text_[pos_];
      bool found = false;
      if (c == '{') {
        found = enter_object(token);
      } else if (c == '[') {
        found = enter_array(token);
      }
      if (!found) return best;
      skip_space();
      best = pos_;
    }
    return best;
  }

 private:
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  std::string read_string() {  // at '"'
    std::string out;
    ++pos_;
    while (pos_ < text_.size() && text_[pos_] != '"') {
      if (text_[pos_] == '\\') ++pos_;
      if (pos_ < text_.size()) out += text_[pos_];
      ++pos_;
    }
    ++pos_;
    return out;
  }
  void skip_value() {
    skip_space();
    if (pos_ >= text_.size()) return;
    const char c = text_[pos_];
    if (c == '"') {
      read_string();
    } else if (c == '{' || c == '[') {
      int depth = 0;
      while (pos_ < text_.size()) {
        const char d = text_[pos_];
        if (d == '"') {
          read_string();
          continue;
        }
        if (d == '{' || d == '[') ++depth;
        if (d == '}' || d == ']') {
          --depth;
          if (depth == 0) {
            ++pos_;
            return;
          }
        }
        ++pos_;
      }
    } else {
      while (pos_ < text_.size() && text_[pos_] != ',' && text_[pos_] != '}' &&
             text_[pos_] != ']' && !std::isspace(static_cast<unsigned char>(text_[pos_])))
        ++pos_;
    }
  }
  bool enter_object(const std::string& key) {
    ++pos_;  // '{'
    for (;;) {
      skip_space();
      if (pos_ >= text_.size() || text_[pos_] == '}') return false;
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      const std::string name = read_string();
      skip_space();
      ++pos_;  // ':'
      skip_space();
      if (name == key) return true;
      skip_value();
    }
  }
  bool enter_array(const std::string& index_text) {
    std::size_t index = 0;
    try {
      index = std::stoul(index_text);
    } catch (const std::exception&) {
      return false;
    }
    ++pos_;  // '['
    for (std::size_t i = 0;; ++i) {
      skip_space();
      if (pos_ >= text_.size() || text_[pos_] == ']') return false;
      if (i == index) return true;
      skip_value();
      skip_space();
      if (pos_ < text_.size() && text_[pos_] == ',') ++pos_;
    }
  }

  const std::string& text_;
  std::size_t pos_{0};
};

std::vector<std::string> tokens_of(nlohmann::json::json_pointer pointer) {
  std::vector<std::string> reversed;
  while (!pointer.empty()) {
    reversed.push_back(pointer.back());
    pointer.pop_back();
  }
  return {reversed.rbegin(), reversed.rend()};
}

const char* type_name(const nlohmann::json& j) { return j.type_name(); }

}  // namespace

std::size_t locate_pointer(const std::string& text, const nlohmann::json::json_pointer& pointer) {
  return PointerScanner(text).find(tokens_of(pointer));
}

JsonFile JsonFile::load(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    const bool exists = std::filesystem::exists(path, ec);
    throw JsonFileError(path.string(), 0, 0, exists ? "not a regular file" : "cannot open file");
  }
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) throw JsonFileError(path.string(), 0, 0, "cannot read the file's size");
  if (bytes > limits::kJsonFileBytes) {
    throw JsonFileError(path.string(), 0, 0,
                        "file is " + std::to_string(bytes) + " bytes, more than the " +
                            std::to_string(limits::kJsonFileBytes >> 20) +
                            " MiB a JSON input may have");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw JsonFileError(path.string(), 0, 0, "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  JsonFile file = parse(text.str(), path.string());
  file.directory_ = path.parent_path();
  return file;
}

JsonFile JsonFile::parse(const std::string& text, const std::string& name) {
  JsonFile file;
  file.name_ = name;
  file.text_ = text;
  try {
    file.root_ = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    const auto [line, column] = line_column(text, offset);
    std::string what = e.what();
    // Drop nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: ".
    if (const auto colon = what.find(": "); colon != std::string::npos) {
      what = what.substr(colon + 2);
    }
    throw JsonFileError(name, line, column, "malformed JSON: " + what);
  } catch (const nlohmann::json::exception& e) {
    // A number beyond double range ("number overflow parsing '1e400'") carries no offset:
    // locate the quoted token in the text.
    std::string what = e.what();
    if (const auto close = what.find("] "); close != std::string::npos)
      what = what.substr(close + 2);
    std::size_t offset = 0;
    if (const auto open = what.find('\''); open != std::string::npos) {
      const auto end = what.find('\'', open + 1);
      const auto at = text.find(what.substr(open + 1, end - open - 1));
      if (end != std::string::npos && at != std::string::npos) offset = at;
    }
    const auto [line, column] = line_column(text, offset);
    throw JsonFileError(name, line, column, "malformed JSON: " + what);
  }
  return file;
}

std::pair<int, int> JsonFile::position(const nlohmann::json::json_pointer& pointer) const {
  return line_column(text_, locate_pointer(text_, pointer));
}

void JsonFile::fail(const nlohmann::json::json_pointer& pointer, const std::string& message) const {
  const auto [line, column] = line_column(text_, locate_pointer(text_, pointer));
  const std::string where = pointer.empty() ? std::string("(top level)") : pointer.to_string();
  throw JsonFileError(name_, line, column, where + ": " + message);
}

JsonValue::JsonValue(const JsonFile& file, nlohmann::json::json_pointer pointer)
    : file_(&file), pointer_(std::move(pointer)), value_(&file.root().at(pointer_)) {}

JsonValue::JsonValue(const JsonFile& file) : JsonValue(file, nlohmann::json::json_pointer()) {}

void JsonValue::fail(const std::string& message) const { file_->fail(pointer_, message); }

bool JsonValue::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonValue JsonValue::operator[](const std::string& key) const {
  require_object();
  if (!value_->contains(key)) fail("missing key \"" + key + "\"");
  return JsonValue(*file_, pointer_ / key);
}

JsonValue JsonValue::at(std::size_t index) const {
  require_array();
  if (index >= value_->size()) fail("index " + std::to_string(index) + " out of range");
  return JsonValue(*file_, pointer_ / index);
}

std::size_t JsonValue::size() const {
  require_array();
  return value_->size();
}

double JsonValue::number() const {
  if (!value_->is_number()) fail(std::string("expected a number, got ") + type_name(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

double JsonValue::positive() const {
  const double v = number();
  if (!(v > 0)) fail("expected a number > 0, got " + std::to_string(v));
  return v;
}

std::string JsonValue::string() const {
  if (!value_->is_string()) fail(std::string("expected a string, got ") + type_name(*value_));
  return value_->get<std::string>();
}

bool JsonValue::boolean() const {
  if (!value_->is_boolean()) fail(std::string("expected true or false, got ") + type_name(*value_));
  return value_->get<bool>();
}

double JsonValue::number_or(const std::string& key, double fallback) const {
  return has(key) ? (*this)[key].number() : fallback;
}
double JsonValue::positive_or(const std::string& key, double fallback) const {
  return has(key) ? (*this)[key].positive() : fallback;
}
std::string JsonValue::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? (*this)[key].string() : fallback;
}
bool JsonValue::boolean_or(const std::string& key, bool fallback) const {
  return has(key) ? (*this)[key].boolean() : fallback;
}

void JsonValue::require_object() const {
  if (!value_->is_object()) fail(std::string("expected an object, got ") + type_name(*value_));
}

void JsonValue::require_array(std::size_t exact_size) const {
  if (!value_->is_array()) fail(std::string("expected an array, got ") + type_name(*value_));
  if (exact_size != 0 && value_->size() != exact_size) {
    fail("expected an array of " + std::to_string(exact_size) + " values, got " +
         std::to_string(value_->size()));
  }
}

void JsonValue::allow_only(std::initializer_list<const char*> known) const {
  require_object();
  for (const auto& item : value_->items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || item.key() == k;
    if (!ok) JsonValue(*file_, pointer_ / item.key()).fail("unknown key \"" + item.key() + "\"");
  }
}

}  // namespace vg::scene
