#include "vg/io/source_uri.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "vg/io/source_error.hpp"

namespace vg::io {

namespace {

// A URI scheme: a letter then letters, digits, '+', '-', '.'; two characters at least.
bool looks_like_scheme(std::string_view s) {
  if (s.size() < 2 || !std::isalpha(static_cast<unsigned char>(s.front()))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
  });
}

// A printf integer field: '%' [0] digits* 'd', not "%%".
bool has_integer_field(std::string_view s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') continue;
    if (i + 1 < s.size() && s[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
    if (j < s.size() && s[j] == 'd') return true;
  }
  return false;
}

void split_params(std::string_view rest, SourceSpec& spec) {
  const std::size_t q = rest.find('?');
  spec.target = std::string(rest.substr(0, q));
  if (q == std::string_view::npos) return;
  std::string_view query = rest.substr(q + 1);
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    if (!pair.empty()) {
      const std::size_t eq = pair.find('=');
      if (eq == 0 || eq == std::string_view::npos)
        throw SourceError("source '" + spec.uri + "': parameter '" + std::string(pair) +
                          "' is not key=value");
      spec.params[std::string(pair.substr(0, eq))] = std::string(pair.substr(eq + 1));
    }
    if (amp == std::string_view::npos) break;
    query.remove_prefix(amp + 1);
  }
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

SourceSpec parse_source_uri(std::string_view uri, const std::vector<std::string>& known_schemes) {
  SourceSpec spec;
  spec.uri = std::string(uri);
  if (uri.empty())
    throw SourceError(
        "empty source (expected v4l2:/dev/videoN, a video file, "
        "'dir/%05d.png' or synthetic:NAME)");
  const std::size_t colon = uri.find(':');
  if (colon != std::string_view::npos && looks_like_scheme(uri.substr(0, colon))) {
    const std::string scheme(uri.substr(0, colon));
    const std::string_view rest = uri.substr(colon + 1);
    if (scheme == "file" || scheme == "images") {
      spec.scheme = scheme;
      spec.target = std::string(rest);
    } else if (std::find(known_schemes.begin(), known_schemes.end(), scheme) !=
               known_schemes.end()) {
      spec.scheme = scheme;
      split_params(rest, spec);
    } else {
      std::error_code ec;
      if (!std::filesystem::exists(std::filesystem::path(spec.uri), ec)) {
        std::vector<std::string> all = known_schemes;
        all.insert(all.end(), {"file", "images"});
        throw SourceError("unknown source scheme '" + scheme + "' in '" + spec.uri +
                          "' (known: " + join(all) + ")");
      }
      spec.scheme = "file";  // an existing file whose name happens to contain ':'
      spec.target = spec.uri;
    }
    if (spec.target.empty())
      throw SourceError("source '" + spec.uri + "': nothing after '" + scheme + ":'");
    return spec;
  }
  spec.scheme = has_integer_field(uri) ? "images" : "file";
  spec.target = spec.uri;
  return spec;
}

}  // namespace vg::io
