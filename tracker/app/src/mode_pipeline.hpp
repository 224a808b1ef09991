#pragma once
// The processing of one mode, frame by frame: detect -> identify -> pose (-> filter), turned
// into the samples to publish. Image and pose code only: no DDS, no graph.
#include <memory>
#include <optional>
#include <string>

#include "overlay.hpp"
#include "tracker_options.hpp"
#include "vg/calib/camera_model.hpp"
#include "vg/core/frame.hpp"
#include "vg/filter/pose_filter.hpp"
#include "vg/publish/sample_batch.hpp"

namespace vg::app {

class ModePipeline {
 public:
  virtual ~ModePipeline() = default;
  // The samples for this frame, in publication order. Throws std::runtime_error for a frame
  // the pipeline cannot use at all (e.g. a size the camera file was not calibrated for).
  virtual publish::SampleBatch process(const Frame& frame, Overlay& overlay) = 0;
};

// Reads the camera and device files now (throws InputError naming the file); the camera model
// is fixed on the first frame, when the image size is known.
std::unique_ptr<ModePipeline> make_pipeline(const DeviceOptions& device);

// The pose filter the device asked for (--filter none|oneeuro).
std::unique_ptr<filter::PoseFilter> make_filter(const DeviceOptions& device);

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The camera of a device: the camera file, checked against the frame size, or the thesis's
// FOV model for that size.
calib::CameraModel camera_for_frame(const DeviceOptions& device,
                                    const std::optional<calib::CameraModel>& file, int width,
                                    int height);

}  // namespace vg::app
