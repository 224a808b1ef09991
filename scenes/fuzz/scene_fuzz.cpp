// libFuzzer target for the JSON scene format: any bytes are a scene file's text, which must
// load or be refused with a JsonFileError located inside the text, never crash, hang or
// throw anything else. The interaction block's parser runs on the same text.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "vg/scene/limits.hpp"
#include "vg/scene/scene_loader.hpp"

namespace {

void check_location(const vg::scene::JsonFileError& e, const std::string& text) {
  const auto lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  if (e.line() < 1 || e.line() > lines || e.column() < 1) std::abort();
  if (std::string(e.what()).rfind("fuzz.json:", 0) != 0) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vg::scene::JsonFile file = vg::scene::JsonFile::parse(text, "fuzz.json");
    try {
      const vg::scene::Scene scene = vg::scene::parse_scene(file);
      if (scene.objects.size() > vg::scene::limits::kObjects) std::abort();
    } catch (const vg::scene::JsonFileError& e) {
      check_location(e, text);
    }
    if (file.root().is_object()) {
      try {
        vg::scene::parse_interaction(vg::scene::JsonValue(file));
      } catch (const vg::scene::JsonFileError& e) {
        check_location(e, text);
      }
    }
  } catch (const vg::scene::JsonFileError& e) {
    check_location(e, text);
  }
  return 0;
}
