// Algorithm-only update rate of the 6-DOF mouse (docs/pose6.md, docs/design.md 7: "frames per
// second of the processor on one core"): a moving device rendered by the synthetic camera (640x480,
// 37 deg, read noise 2 DN, k1 = -0.2, calibrated), every frame rendered before any timing,
// then CPU time per frame on one thread for
//   (a) ours, full frame: vg::device::Mouse6dProcessor (blob detection, windowed centroid,
//       identification on undistorted points, calibrated pose: IPPE + LM);
//   (b) ours with ROI tracking (the same processor, Mouse6dProcessing::roi.enabled);
//   (c) the OpenCV baseline: cv::threshold + cv::findContours + cv::moments centroids, the same
//       identification, cv::undistortPoints + cv::solvePnP(SOLVEPNP_IPPE),
// each with its accuracy against the truth (so speed is not bought with accuracy), per stage
// (each stage timed alone over the stored inputs of the previous one), the ratio to the
// baseline measured in the same run, and a verdict per goal: >= 25,000 frames/s full frame and
// >= 100,000 with ROI tracking, both faster than the baseline (thesis: 14 Hz).
//
// Usage: vg_pose6_rate_bench [--frames N] [--seconds S]   (defaults 240 frames, 0.3 s per run;
//        240 frames are 74 MB: every frame comes cold from memory, as from a live camera; a
//        clip of a few frames stays in the caches, but moves too fast for the ROI windows)
//        --only roi|full: time that one alone (for a profiler); roi-warm|full-warm: the same
//        on one frame repeated (warm caches: not the verdict's figure);
//        --paced N: wall and CPU time per frame, back to back and one frame per 16.7 ms.
#include <time.h>

#include <chrono>
#include <thread>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "mouse6d_test_scenes.hpp"
#include "vg/detect/windowed_centroid.hpp"
#include "vg/device/mouse6d_processor.hpp"
#include "vg/pose6/calibrated_pose_solver.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace {

using namespace vg;
constexpr double kDeg = std::numbers::pi / 180.0;

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Clip {
  std::vector<Frame> frames;
  std::vector<synth::FrameTruth> truth;
  camera::CameraModel camera;
  double peak_speed_m_s{0};
};

// A hand-held device around 35 cm, tilted, turning; the button pressed 20 of every 60 frames.
// The motion is periodic over the clip, so replaying it loops without a jump.
Clip render_clip(int frames) {
  synth::Scene s = device::test_scenes::thesis_camera_scene();
  s.name = "rate-bench";
  const synth::LissajousSpec l = device::test_scenes::hand_held_motion(frames, 0.04);
  s.motion = synth::lissajous_motion(l, frames);
  const synth::SyntheticCamera camera(s);
  Clip clip{.frames = {},
            .truth = {},
            .camera = device::test_scenes::true_camera(s),
            .peak_speed_m_s = synth::lissajous_peak_speed(l, s.fps)};
  for (int k = 0; k < frames; ++k) {
    synth::SyntheticFrame f = camera.render(k);
    clip.frames.push_back(Frame{f.image, k, f.truth.stamp_ns, "synthetic"});
    clip.truth.push_back(f.truth);
  }
  return clip;
}

struct Accuracy {
  int frames{0}, tracked{0};
  double sum_p2{0}, worst_p{0}, sum_a2{0}, worst_a{0};
  void add(const Eigen::Matrix3d& r, const Eigen::Vector3d& t, const synth::Pose& truth) {
    ++tracked;
    const double p = (t - truth.t).norm() * 1e3;
    const double a = Eigen::AngleAxisd(r.transpose() * truth.R).angle() / kDeg;
    sum_p2 += p * p, sum_a2 += a * a;
    worst_p = std::max(worst_p, p), worst_a = std::max(worst_a, a);
  }
  double rms_p() const { return tracked ? std::sqrt(sum_p2 / tracked) : NAN; }
  double rms_a() const { return tracked ? std::sqrt(sum_a2 / tracked) : NAN; }
};

// Runs `step(frame index)` over the clip in order, again and again, until `seconds` of CPU
// time; returns CPU ns per frame. The best of `repeats` runs (the machine is shared: other
// processes evict caches and steal cycles, which only ever makes a run slower).
double time_per_frame(const std::function<void(std::size_t)>& step, std::size_t frames,
                      double seconds, int repeats = 3) {
  double best = INFINITY;
  for (int r = 0; r < repeats; ++r) {
    std::size_t n = 0;
    const double t0 = cpu_seconds();
    double t1 = t0;
    do {
      for (std::size_t k = 0; k < frames; ++k) step(k);
      n += frames;
      t1 = cpu_seconds();
    } while (t1 - t0 < seconds);
    best = std::min(best, (t1 - t0) * 1e9 / static_cast<double>(n));
  }
  return best;
}

struct Stage {
  std::string name;
  double ns{0};
};

struct Result {
  std::string name;
  double ns{0};
  Accuracy accuracy;
  std::vector<Stage> stages;
  double roi_share{-1};  // frames served from the ROI windows
};

// ---- (a), (b): ours ---------------------------------------------------------------------

Result run_ours(const Clip& clip, bool roi, double seconds,
                device::CentreRefinement centre = device::CentreRefinement::Windowed) {
  device::Mouse6dProcessing cfg = device::default_mouse6d_processing();
  cfg.roi.enabled = roi;
  cfg.centre = centre;
  Result res;
  res.name = roi ? "ours, ROI tracking" : "ours, full frame";
  if (centre == device::CentreRefinement::Detector) res.name += " (detector's centres)";
  {
    device::Mouse6dProcessor p(device::CameraSource::from_model(clip.camera, "synthetic"), cfg);
    int from_roi = 0;
    // Two passes: the first warms the tracks up (the clip loops), the second is measured.
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t k = 0; k < clip.frames.size(); ++k) {
        const device::Mouse6dResult r = p.process(clip.frames[k]);
        if (pass == 0) continue;
        ++res.accuracy.frames;
        from_roi += r.from_roi;
        if (r.raw_pose)
          res.accuracy.add(r.raw_pose->rotation, r.raw_pose->position_m, *clip.truth[k].pose);
      }
    if (roi) res.roi_share = static_cast<double>(from_roi) / res.accuracy.frames;
  }
  device::Mouse6dProcessor p(device::CameraSource::from_model(clip.camera, "synthetic"), cfg);
  res.ns = time_per_frame([&](std::size_t k) { (void)p.process(clip.frames[k]); },
                          clip.frames.size(), seconds);
  return res;
}

// Ours on one frame processed again and again: the image, the code and the tables stay in the
// caches (a live camera's frame is new each time, so this is NOT the verdict's figure; it
// tells the memory traffic apart from the computation). With ROI tracking the tracks see the
// device at rest, so the windows are the smallest.
double warm_ns(const Clip& clip, bool roi, double seconds) {
  device::Mouse6dProcessing cfg = device::default_mouse6d_processing();
  cfg.roi.enabled = roi;
  device::Mouse6dProcessor p(device::CameraSource::from_model(clip.camera, "synthetic"), cfg);
  const Frame& frame = clip.frames.front();
  Frame next = frame;
  auto step = [&](std::size_t) {
    next.index += 1;
    next.capture_ns += 16'666'667;  // the stamps move on as a camera's would
    (void)p.process(next);
  };
  for (int k = 0; k < 3; ++k) step(0);
  return time_per_frame(step, 64, seconds);
}

// The stages of (a), each alone over the stored output of the one before.
std::vector<Stage> ours_stages(const Clip& clip, double seconds) {
  const device::Mouse6dProcessing cfg = device::default_mouse6d_processing();
  const std::size_t n = clip.frames.size();
  detect::BlobDetector detector(cfg.detect);
  std::vector<std::vector<detect::Target>> blobs(n);
  for (std::size_t k = 0; k < n; ++k)
    for (const auto& t : detector.detect(clip.frames[k].image).targets) blobs[k].push_back(t);
  std::vector<Stage> st;
  std::size_t total = 0;
  for (const auto& b : blobs) total += b.size();
  std::printf("blobs per frame (full frame detection): %.2f\n",
              static_cast<double>(total) / static_cast<double>(n));
  st.push_back({"blob detection (vg::detect)",
                time_per_frame([&](std::size_t k) { (void)detector.detect(clip.frames[k].image); },
                               n, seconds)});
  auto refined = blobs;
  const detect::WindowedCentroidParams centroid_params =
      device::default_mouse6d_processing().centroid;  // the processor's
  st.push_back({"centre refinement (windowed centroid)",
                time_per_frame(
                    [&](std::size_t k) {
                      for (auto& b : refined[k])
                        if (auto c = detect::windowed_centroid(clip.frames[k].image, b.centre,
                                                               b.area, centroid_params))
                          b.centre = *c;
                    },
                    n, seconds)});
  const camera::CameraModel& cam = clip.camera;
  identify::CameraHint hint{
      {clip.camera.cx(), clip.camera.cy()}, 0.5 * clip.camera.fx(), 2.0 * clip.camera.fx()};
  const identify::Identifier identifier(cfg.pattern, cfg.identify, hint);
  std::vector<identify::Identification> ids(n);
  std::vector<Eigen::Vector2d> px, ideal;
  auto identify_frame = [&](std::size_t k) {
    px.resize(refined[k].size());
    ideal.resize(refined[k].size());
    for (std::size_t i = 0; i < px.size(); ++i)
      px[i] = {refined[k][i].centre.x, refined[k][i].centre.y};
    cam.undistort_normalised(px, ideal);
    std::vector<detect::Target> u = refined[k];
    for (std::size_t i = 0; i < px.size(); ++i) {
      const Eigen::Vector2d q = (cam.k() * ideal[i].homogeneous()).hnormalized();
      u[i].centre = {q.x(), q.y()};
    }
    ids[k] = identifier.identify(u);
  };
  st.push_back({"undistort + identification", time_per_frame(identify_frame, n, seconds)});
  std::vector<pose6::Correspondences> corr(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!ids[k].identified()) continue;
    const auto pts = identify::labelled_points(cfg.pattern, ids[k], refined[k]);
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& p : pts)
        if ((pass == 0) == (p.role == identify::LedRole::Corner)) {
          corr[k].model.emplace_back(p.pattern_m.x, p.pattern_m.y);
          corr[k].image.emplace_back(p.image_px.x, p.image_px.y);
        }
  }
  pose6::CalibratedPoseSolver solver(cam);
  st.push_back({"calibrated pose (IPPE + LM)", time_per_frame(
                                                   [&](std::size_t k) {
                                                     if (!corr[k].model.empty())
                                                       (void)solver.solve(corr[k]);
                                                   },
                                                   n, seconds)});
  return st;
}

// ---- (c): the OpenCV baseline -----------------------------------------------------------

struct Baseline {
  const Clip& clip;
  const device::Mouse6dProcessing cfg = device::default_mouse6d_processing();
  cv::Mat kmat, dist;
  identify::Identifier identifier;
  cv::Mat binary;
  std::vector<std::vector<cv::Point>> contours;

  explicit Baseline(const Clip& c)
      : clip(c),
        kmat(cv::Mat(c.camera.camera_matrix())),
        dist(c.camera.dist_coeffs()),
        identifier(cfg.pattern, cfg.identify,
                   identify::CameraHint{
                       {c.camera.cx(), c.camera.cy()}, 0.5 * c.camera.fx(), 2.0 * c.camera.fx()}) {}

  std::vector<detect::Target> blobs(const cv::Mat& image) {
    cv::threshold(image, binary, cfg.detect.threshold, 255, cv::THRESH_BINARY);
    cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    std::vector<detect::Target> out;
    for (const auto& c : contours) {
      const cv::Moments m = cv::moments(c);
      if (m.m00 < cfg.detect.min_area || m.m00 > cfg.detect.max_area) continue;
      out.push_back(
          {{m.m10 / m.m00, m.m01 / m.m00}, static_cast<int>(std::lround(m.m00)), {}, 255});
    }
    return out;
  }
  identify::Identification identify_blobs(const std::vector<detect::Target>& b) {
    if (b.empty()) return identifier.identify(b);
    std::vector<cv::Point2d> in, out;
    for (const auto& x : b) in.push_back(x.centre);
    cv::undistortPoints(in, out, kmat, dist, cv::noArray(), kmat);
    std::vector<detect::Target> u = b;
    for (std::size_t i = 0; i < b.size(); ++i) u[i].centre = out[i];
    return identifier.identify(u);
  }
  // solvePnP(IPPE) on the undistorted labelled points (corners and L1, Lt when seen).
  std::optional<std::pair<Eigen::Matrix3d, Eigen::Vector3d>> pose(
      const identify::Identification& id, const std::vector<detect::Target>& b) {
    std::vector<cv::Point3d> object;
    std::vector<cv::Point2d> image, ideal;
    for (const auto& p : identify::labelled_points(cfg.pattern, id, b)) {
      object.emplace_back(p.pattern_m.x, p.pattern_m.y, 0);
      image.push_back(p.image_px);
    }
    if (image.size() < 4) return std::nullopt;
    cv::undistortPoints(image, ideal, kmat, dist);
    cv::Vec3d rvec, tvec;
    if (!cv::solvePnP(object, ideal, cv::Mat::eye(3, 3, CV_64F), cv::noArray(), rvec, tvec, false,
                      cv::SOLVEPNP_IPPE))
      return std::nullopt;
    cv::Mat r;
    cv::Rodrigues(rvec, r);
    Eigen::Matrix3d re;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) re(i, j) = r.at<double>(i, j);
    return std::make_pair(re, Eigen::Vector3d(tvec[0], tvec[1], tvec[2]));
  }
  void frame(std::size_t k, Accuracy* acc) {
    const auto b = blobs(clip.frames[k].image);
    const auto id = identify_blobs(b);
    if (!id.identified()) return;
    const auto p = pose(id, b);
    if (p && acc) acc->add(p->first, p->second, *clip.truth[k].pose);
  }
};

Result run_baseline(const Clip& clip, double seconds) {
  Result res;
  res.name = "OpenCV baseline";
  Baseline base(clip);
  for (std::size_t k = 0; k < clip.frames.size(); ++k) {
    ++res.accuracy.frames;
    base.frame(k, &res.accuracy);
  }
  res.ns =
      time_per_frame([&](std::size_t k) { base.frame(k, nullptr); }, clip.frames.size(), seconds);
  const std::size_t n = clip.frames.size();
  std::vector<std::vector<detect::Target>> blobs(n);
  std::vector<identify::Identification> ids(n);
  res.stages.push_back(
      {"threshold + findContours + moments",
       time_per_frame([&](std::size_t k) { blobs[k] = base.blobs(clip.frames[k].image); }, n,
                      seconds)});
  res.stages.push_back(
      {"undistortPoints + identification",
       time_per_frame([&](std::size_t k) { ids[k] = base.identify_blobs(blobs[k]); }, n, seconds)});
  res.stages.push_back({"undistortPoints + solvePnP(IPPE)", time_per_frame(
                                                                [&](std::size_t k) {
                                                                  if (ids[k].identified())
                                                                    (void)base.pose(ids[k],
                                                                                    blobs[k]);
                                                                },
                                                                n, seconds)});
  return res;
}

// Wall and CPU time of the processor per frame, frames given back to back or one per 60 Hz
// period (as a live camera does: the caches go cold in between, and on a loaded machine the
// thread waits for a core), to explain a wall-clock status figure against the CPU figure.
void paced(const Clip& clip, int frames) {
  for (const bool pace : {false, true}) {
    device::Mouse6dProcessor p(device::CameraSource::from_model(clip.camera, "synthetic"),
                               device::default_mouse6d_processing());
    double wall = 0, cpu = 0;
    for (int k = 0; k < frames; ++k) {
      if (pace) std::this_thread::sleep_for(std::chrono::microseconds(16667));
      const auto w0 = std::chrono::steady_clock::now();
      const double c0 = cpu_seconds();
      (void)p.process(clip.frames[static_cast<std::size_t>(k) % clip.frames.size()]);
      cpu += cpu_seconds() - c0;
      wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    }
    std::printf("%s: %d frames, wall %.1f us, CPU %.1f us per frame (wall / CPU %.2f)\n",
                pace ? "one frame per 16.7 ms" : "back to back", frames, 1e6 * wall / frames,
                1e6 * cpu / frames, wall / cpu);
  }
}

void print(const Result& r, double baseline_ns) {
  std::printf("| %s | %.2f | %.0f | %.2f | %d/%d | %.3f / %.3f | %.3f / %.3f |", r.name.c_str(),
              r.ns / 1e3, 1e9 / r.ns, r.ns / baseline_ns, r.accuracy.tracked, r.accuracy.frames,
              r.accuracy.rms_p(), r.accuracy.worst_p, r.accuracy.rms_a(), r.accuracy.worst_a);
  if (r.roi_share >= 0) std::printf(" %.1f%% of frames from the windows |", 100 * r.roi_share);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 240;
  double seconds = 0.3;
  std::string only;  // "roi" or "full": time just that one (for a profiler)
  int paced_frames = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames")
      frames = std::max(8, std::atoi(argv[i + 1]));
    else if (a == "--seconds")
      seconds = std::max(0.01, std::atof(argv[i + 1]));
    else if (a == "--only")
      only = argv[i + 1];
    else if (a == "--paced")
      paced_frames = std::max(1, std::atoi(argv[i + 1]));
    else {
      std::fprintf(
          stderr,
          "usage: %s [--frames N] [--seconds S] [--only roi|full|roi-warm|full-warm] [--paced N]\n",
          argv[0]);
      return 2;
    }
  }
  const Clip clip = render_clip(frames);
  if (paced_frames > 0) {
    paced(clip, paced_frames);
    return 0;
  }
  if (only == "roi-warm" || only == "full-warm") {
    std::printf("%s: %.2f us per frame (one frame repeated, warm caches)\n", only.c_str(),
                warm_ns(clip, only == "roi-warm", seconds) / 1e3);
    return 0;
  }
  if (!only.empty()) {
    const Result r = run_ours(clip, only == "roi", seconds);
    std::printf("%s: %.2f us per frame\n", r.name.c_str(), r.ns / 1e3);
    return 0;
  }
  std::printf("6-DOF algorithm-only rate, CPU time per frame on one thread (best of 3 runs)\n");
  std::printf(
      "%d frames 640x480 rendered first: k1 = -0.2, 37 deg, read noise 2 DN, device at "
      "30-40 cm, peak speed %.2f m/s, trigger 20 of 60 frames\n\n",
      frames, clip.peak_speed_m_s);
  Result full = run_ours(clip, false, seconds);
  full.stages = ours_stages(clip, seconds);
  const Result roi = run_ours(clip, true, seconds);
  const Result base = run_baseline(clip, seconds);
  const Result full_det = run_ours(clip, false, seconds, device::CentreRefinement::Detector);
  const double warm_full = warm_ns(clip, false, seconds);
  const double warm_roi = warm_ns(clip, true, seconds);

  std::printf(
      "| pipeline | us per frame | frames/s | time / baseline | tracked | position error "
      "RMS / worst (mm) | angle error RMS / worst (deg) |\n|---|---|---|---|---|---|---|\n");
  print(full, base.ns);
  print(roi, base.ns);
  print(base, base.ns);
  print(full_det, base.ns);
  std::printf("\n| stage (timed alone) | us per frame |\n|---|---|\n");
  for (const auto& s : full.stages)
    std::printf("| ours: %s | %.2f |\n", s.name.c_str(), s.ns / 1e3);
  for (const auto& s : base.stages)
    std::printf("| baseline: %s | %.2f |\n", s.name.c_str(), s.ns / 1e3);

  std::printf(
      "\n| warm caches: one frame processed again and again (NOT the verdicts' basis: a live "
      "camera's frame is new each time) | us per frame | frames/s |\n|---|---|---|\n");
  std::printf("| ours, full frame, warm | %.2f | %.0f |\n", warm_full / 1e3, 1e9 / warm_full);
  std::printf("| ours, ROI tracking, warm (device at rest) | %.2f | %.0f |\n", warm_roi / 1e3,
              1e9 / warm_roi);

  const double full_fps = 1e9 / full.ns, roi_fps = 1e9 / roi.ns;
  const bool full_ok = full_fps >= 25000 && full.ns < base.ns;
  const bool roi_ok = roi_fps >= 100000 && roi.ns < base.ns;
  const bool accurate = full.accuracy.tracked >= base.accuracy.tracked &&
                        roi.accuracy.tracked >= full.accuracy.tracked &&
                        full.accuracy.rms_p() <= base.accuracy.rms_p() &&
                        roi.accuracy.rms_p() <= 1.05 * full.accuracy.rms_p();
  std::printf(
      "\nverdict: full frame %.0f frames/s (goal >= 25,000 and faster than the baseline, "
      "%.2fx its time): %s\n",
      full_fps, full.ns / base.ns, full_ok ? "MET" : "NOT MET");
  std::printf(
      "verdict: ROI tracking %.0f frames/s (goal >= 100,000 and faster than the baseline, "
      "%.2fx its time): %s\n",
      roi_fps, roi.ns / base.ns, roi_ok ? "MET" : "NOT MET");
  std::printf(
      "verdict: accuracy kept (ours track at least the baseline's frames, ROI all of full "
      "frame's, ours' position RMS not worse): %s\n",
      accurate ? "YES" : "NO");
  std::printf("(thesis, algorithm only: 14 Hz)\n");
  return 0;
}
