// libFuzzer target for the scenario file: any bytes are a scenario file (written to a
// temporary directory, as load_scenario reads paths), which must load within the scenario
// limits or be refused with a located JsonFileError, never crash, hang or throw anything else.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <variant>

#include <unistd.h>

#include "scenario_file.hpp"
#include "vg/scene/json_file.hpp"

namespace {

// A directory of this process's own, removed at exit.
struct Scratch {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("vg_scenario_fuzz." + std::to_string(::getpid()));
  Scratch() { std::filesystem::create_directories(dir); }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

const std::filesystem::path& scratch() {
  static const Scratch s;
  return s.dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = scratch() / "fuzz.json";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const vg::scenario::Scenario s = vg::scenario::load_scenario(path);
    std::size_t samples = 0;
    for (const auto& step : s.steps) {
      samples += std::holds_alternative<vg::scenario::SampleStep>(step) ||
                 std::holds_alternative<vg::scenario::InjectNanStep>(step);
    }
    if (samples > vg::scenario::limits::kSamples) std::abort();
  } catch (const vg::scene::JsonFileError& e) {
    if (e.line() < 1 || e.column() < 1) std::abort();
    if (std::string(e.what()).rfind(path.string() + ":", 0) != 0) std::abort();
  }
  return 0;
}
