#pragma once
// The --source syntax (docs/design.md 6):
//   v4l2:/dev/videoN        -> scheme "v4l2",      target "/dev/videoN"
//   synthetic:NAME[?k=v&..] -> scheme "synthetic", target "NAME", params {k: v}
//   dir/%05d.png            -> scheme "images",    target the printf pattern (has a % field)
//   path/to/video           -> scheme "file",      target the path
// Explicit "file:PATH" and "images:PATTERN" are accepted too. Anything else of the form
// "word:rest" whose word is not a known scheme and which is not an existing file throws
// SourceError("unknown source scheme ..."), so a typo never silently becomes a file name.
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace vg::io {

struct SourceSpec {
  std::string uri;     // as given
  std::string scheme;  // "v4l2", "synthetic", "images", "file", or another registered one
  std::string target;  // the part after "scheme:" (without ?params)
  std::map<std::string, std::string> params;  // from "?k=v&k2=v2" (synthetic and others)
};

// known_schemes: schemes that may appear as "scheme:..." (the registry's); "file" and
// "images" are always known.
SourceSpec parse_source_uri(std::string_view uri,
                            const std::vector<std::string>& known_schemes = {"v4l2", "synthetic"});

}  // namespace vg::io
