#include "vg/protocol/mouse6d_frames.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <ostream>

#include <opencv2/core.hpp>

#include "vg/device/mouse6d_processor.hpp"
#include "vg/pose6/rotation.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::protocol {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::array<double, 6> pose_fields(const pose6::Pose6& p) {
  return {p.position_m.x(), p.position_m.y(), p.position_m.z(),
          p.euler_deg.x(),  p.euler_deg.y(),  p.euler_deg.z()};
}

// Brightest pixel within the LED's spot (its face plus the blur), for "why is it lost".
double peak_near(const cv::Mat& image, const synth::LedTruth& led) {
  const int r = static_cast<int>(std::ceil(led.diameter_px / 2 + 2));
  const cv::Rect window =
      cv::Rect(static_cast<int>(std::lround(led.uv.x)) - r,
               static_cast<int>(std::lround(led.uv.y)) - r, 2 * r + 1, 2 * r + 1) &
      cv::Rect(0, 0, image.cols, image.rows);
  if (window.empty()) return 0;
  double hi = 0;
  cv::minMaxLoc(image(window), nullptr, &hi);
  return hi;
}

}  // namespace

void run_mouse6d_frames(const Mouse6dSetup& setup, synth::Motion motion,
                        const filter::OneEuroPoseParams& filter_params,
                        const std::function<void(const Frame6&)>& on_frame,
                        const device::Mouse6dProcessing& processing) {
  const synth::SyntheticCamera camera(mouse6d_scene(setup, std::move(motion)));
  // The tracker's processor with its defaults (what vg-tracker --mode mouse6d runs), given the
  // true intrinsics and distortion; its filter off, so the filter under test (the same
  // OneEuroPoseFilter, fed the same stamps, reset when lost) can take any parameters.
  device::Mouse6dProcessing config = processing;
  config.filter = filter::PoseFilterKind::None;
  device::Mouse6dProcessor processor(
      device::CameraSource::from_model(camera.scene().camera, "synthetic"), config);
  filter::OneEuroPoseFilter pose_filter(filter_params);
  for (std::int64_t k = 0; k < camera.scene().frame_count(); ++k) {
    const synth::SyntheticFrame f = camera.render(k);
    const device::Mouse6dResult o =
        processor.process(Frame{f.image, k, f.truth.stamp_ns, "synthetic"});
    Frame6 out;
    out.truth = &f.truth;
    out.min_led_flux_dn = out.min_led_peak_dn = std::numeric_limits<double>::infinity();
    for (const synth::LedTruth& l : f.truth.leds)
      if (l.visible) {
        ++out.visible_leds;
        out.min_led_flux_dn = std::min(out.min_led_flux_dn, l.flux_dn);
        out.min_led_peak_dn = std::min(out.min_led_peak_dn, peak_near(f.image, l));
      }
    if (out.visible_leds == 0) out.min_led_flux_dn = out.min_led_peak_dn = 0;
    if (o.tracking() && o.raw_pose) {
      out.raw = o.raw_pose;
      const filter::PoseSample s = pose_filter.apply(
          {f.truth.stamp_ns, o.raw_pose->position_m, Eigen::Quaterniond(o.raw_pose->rotation)});
      auto filtered = pose6::make_pose(s.orientation.toRotationMatrix(), s.position_m);
      if (filtered) out.filtered = filtered.value();
    } else {
      pose_filter.reset();
      out.failure = o.failure;
    }
    on_frame(out);
  }
}

double angle_error_deg(const pose6::Pose6& estimate, const synth::Pose& truth) {
  return pose6::rotation_angle_between(truth.R, estimate.rotation) / kDeg;
}

synth::Pose pose_deg(double rx, double ry, double rz, const Eigen::Vector3d& t) {
  return synth::Pose::from_euler_deg(rx, ry, rz, t);
}

Record6 make_record(const std::string& measure, const std::string& case_name, const Frame6& f) {
  Record6 r;
  r.measure = measure;
  r.case_name = case_name;
  r.frame = f.truth->frame;
  if (f.truth->pose) {
    const auto e = f.truth->pose->euler_deg();
    r.truth = {f.truth->pose->t.x(), f.truth->pose->t.y(), f.truth->pose->t.z(), e[0], e[1], e[2]};
  }
  r.tracking = f.raw.has_value();
  if (f.raw) r.raw = pose_fields(*f.raw);
  if (f.filtered) r.filtered = pose_fields(*f.filtered);
  r.failure = f.failure;
  return r;
}

void write_records_csv(const std::vector<Record6>& records, std::ostream& out) {
  out << "measure,case,frame,true_x_m,true_y_m,true_z_m,true_rx_deg,true_ry_deg,true_rz_deg,"
         "state,x_m,y_m,z_m,rx_deg,ry_deg,rz_deg,filt_x_m,filt_y_m,filt_z_m,filt_rx_deg,"
         "filt_ry_deg,filt_rz_deg,failure\n";
  out << std::setprecision(9);
  for (const Record6& r : records) {
    out << r.measure << "," << r.case_name << "," << r.frame;
    for (double v : r.truth) out << "," << v;
    out << "," << (r.tracking ? "tracking" : "lost");
    for (const auto* a : {&r.raw, &r.filtered})
      for (double v : *a) {
        out << ",";
        if (r.tracking) out << v;
      }
    std::string why = r.failure;
    std::replace(why.begin(), why.end(), ',', ';');
    out << "," << why << "\n";
  }
}

}  // namespace vg::protocol
