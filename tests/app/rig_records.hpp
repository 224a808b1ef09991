#pragma once
// The rig end-to-end tests' common start (tests only): vg-synth renders one device from the
// cameras of a rig into DIR/rig (DIR/rig/camK/, rig.yaml, world-truth.jsonl), then one
// vg-tracker per camera records what it saw (vg/observation6, --no-dds) into DIR/camK.jsonl.
// Needs VG_SYNTH_EXE and VG_TRACKER_EXE (the test target's definitions).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "jsonl_lines.hpp"
#include "run_command.hpp"

namespace vg::app::testing {

// `synth_options`: vg-synth's after --scene mouse6d-lissajous --rig N (e.g. "--frames 300").
// `stamped`: each camera's frames carry vg-synth's stamps (its frames.csv from truth.jsonl), so
// that the trackers stamp frame k alike, as synchronised cameras; otherwise the image
// sequence's own rate from its first frame.
inline ::testing::AssertionResult render_and_track(const std::filesystem::path& dir, int cameras,
                                                   const std::string& synth_options, bool stamped) {
  const auto made = run_command(std::string(VG_SYNTH_EXE) + " --scene mouse6d-lissajous --rig " +
                                    std::to_string(cameras) + " " + synth_options + " -q --out " +
                                    quote((dir / "rig").string()),
                                dir);
  if (made.code != 0) return ::testing::AssertionFailure() << "vg-synth: " << made.err;
  for (int k = 0; k < cameras; ++k) {
    const std::string id = "cam" + std::to_string(k);
    const auto src = dir / "rig" / id;
    if (stamped) {
      std::ofstream out(src / "frames.csv");
      out << "index,capture_ns\n";
      for (const auto& j : read_jsonl(src / "truth.jsonl"))
        out << j["frame"].get<std::int64_t>() << ',' << j["stamp_ns"].get<std::int64_t>() << '\n';
    }
    const auto r = run_command(
        std::string(VG_TRACKER_EXE) + " --mode mouse6d --source " +
            quote((src / "%05d.png").string()) + " --camera " +
            quote((src / "camera.yaml").string()) + " --publish-observations --camera-id " + id +
            " --no-dds --quiet --record " + quote((dir / (id + ".jsonl")).string()),
        dir);
    if (r.code != 0) return ::testing::AssertionFailure() << "vg-tracker " << id << ": " << r.err;
  }
  return ::testing::AssertionSuccess();
}

}  // namespace vg::app::testing
