#pragma once
// vg-calibrate extrinsics: a rig's camera poses from records of vg/observation6
// (docs/tracker.md, "vg-calibrate extrinsics").
namespace vg::calib::app {

// argv[0] is "vg-calibrate", argv[1] "extrinsics". Exit codes as vg-calibrate's: 0 written,
// 2 bad command line, 3 unreadable record or no observations, 4 the rig is refused (too little
// overlap) or the adjustment failed, 5 output not writable.
int extrinsics_main(int argc, char** argv);

}  // namespace vg::calib::app
