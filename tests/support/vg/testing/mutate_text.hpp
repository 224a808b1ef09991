#pragma once
// Random edits of a text for robustness tests of file readers: each of 1-4 edits replaces,
// inserts or erases one character at a random place, from the given alphabet.
#include <random>
#include <string>

namespace vg::testing {

inline std::string mutate_text(std::string text, const std::string& alphabet, std::mt19937& rng) {
  for (int edit = 0, edits = 1 + static_cast<int>(rng() % 4); edit < edits; ++edit) {
    if (text.empty()) {
      text.push_back(alphabet[rng() % alphabet.size()]);
      continue;
    }
    const std::size_t at = rng() % text.size();
    const char c = alphabet[rng() % alphabet.size()];
    switch (rng() % 3) {
      case 0:
        text[at] = c;
        break;
      case 1:
        text.insert(at, 1, c);
        break;
      default:
        text.erase(at, 1);
        break;
    }
  }
  return text;
}

}  // namespace vg::testing
