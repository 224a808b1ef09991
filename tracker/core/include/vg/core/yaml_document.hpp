#pragma once
// One YAML document per file, for every reader of the tracker's YAML files (config, device and
// camera files). yaml-cpp's Load reads the first document and silently ignores any after a
// "---": here a second document is an error at its line, thrown as a YAML::ParserException like
// a syntax error. (yaml-cpp's LoadAll is not used: on some malformed inputs it keeps returning
// empty documents until memory runs out; the check below reads at most two.)
// Header-only; the includer links yaml-cpp.
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <string>

namespace vg {

namespace detail {

// Remembers where the document it is handed starts; ignores its contents.
class DocumentStart final : public YAML::EventHandler {
 public:
  YAML::Mark start;
  void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { first(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { first(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    first(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    first(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    first(mark);
  }
  void OnMapEnd() override {}

 private:
  bool seen_{false};
  void first(const YAML::Mark& mark) {
    if (!seen_) start = mark;
    seen_ = true;
  }
};

}  // namespace detail

// Throws YAML::ParserException at the start of a second document in `in`.
inline void require_one_yaml_document(std::istream& in) {
  YAML::Parser parser(in);
  detail::DocumentStart first, second;
  if (!parser.HandleNextDocument(first)) return;
  if (parser.HandleNextDocument(second))
    throw YAML::ParserException(second.start,
                                "a second YAML document (after ---): a file holds one");
}

// The one document of `text`.
inline YAML::Node load_one_yaml_document(const std::string& text) {
  std::istringstream in(text);
  require_one_yaml_document(in);
  return YAML::Load(text);
}

// The one document of the file (YAML::BadFile when it cannot be opened).
inline YAML::Node load_one_yaml_file(const std::string& path) {
  YAML::Node node = YAML::LoadFile(path);
  std::ifstream in(path);
  require_one_yaml_document(in);
  return node;
}

}  // namespace vg
