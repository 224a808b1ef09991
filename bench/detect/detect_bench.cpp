// Detection speed (docs/detect.md, thesis Figure 3.4): 1, 16, 49, 100, 165 targets on 640x480
// synthetic frames; time and false detections of each detector and of the OpenCV baselines,
// with the plain memcpy of the frame measured in the same run; and the scaling from 320x240
// to 1920x1080. One thread. Usage: vg_detect_bench [--quick]
// (also --profile red-blue|blob N, --parts N [rounds]: see profile() and parts())
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "vg/detect/blob_detector.hpp"
#include "vg/detect/preprocess.hpp"
#include "vg/detect/red_blue_detector.hpp"
#include "vg/detect/run_image.hpp"
#include "vg/synth/spot.hpp"

namespace {

using vg::detect::BlobDetector;
using vg::detect::Detector;
using vg::detect::DetectParams;
using vg::detect::RedBlueDetector;

double g_budget_s = 0.25;  // time spent per measurement

// Figures kept for the verdicts printed at the end (computed from this run's measurements).
struct Figures {
  double worst_rb_us{0}, worst_blob_us{0};      // full frame, over the target counts
  double worst_rb_mcpy{0}, worst_blob_mcpy{0};  // time / memcpy
  double worst_rb_cont{0}, worst_blob_cont{0};  // time / findContours
  int false_rb{0}, false_blob{0}, missed_rb{0}, missed_blob{0};
  double growth_px{0}, growth_rb{0}, growth_blob{0};  // 320x240 -> 1920x1080
};
Figures g_fig;

// CPU time of this thread in seconds. The machine is shared by many processes, so wall time
// would count the time others hold the core; thread CPU time counts only our own work.
double cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Median over 5 batches of the CPU time per call, in microseconds.
double time_us(const std::function<void()>& op) {
  op();  // warm up caches and buffers
  int n = 1;
  for (;;) {  // calls per batch: a batch lasts about budget / 5
    const double t0 = cpu_s();
    for (int i = 0; i < n; ++i) op();
    if (cpu_s() - t0 > g_budget_s / 5.0 || n > (1 << 24)) break;
    n *= 2;
  }
  std::vector<double> per_call;
  for (int b = 0; b < 5; ++b) {
    const double t0 = cpu_s();
    for (int i = 0; i < n; ++i) op();
    per_call.push_back(1e6 * (cpu_s() - t0) / n);
  }
  std::sort(per_call.begin(), per_call.end());
  return per_call[2];
}

struct Scene {
  cv::Mat image;
  std::vector<cv::Point2d> truth;
};

vg::synth::SensorModel sensor() {
  vg::synth::SensorModel s;
  s.read_noise_dn = 2.0;
  return s;
}

// n targets on a near-square grid filling the frame, each at its own sub-pixel offset.
Scene make_scene(int width, int height, int n, double diameter = 6.0) {
  const int cols = static_cast<int>(std::ceil(std::sqrt(n * static_cast<double>(width) / height)));
  const int rows = (n + cols - 1) / cols;
  std::vector<vg::synth::Spot> spots;
  for (int k = 0; k < n; ++k) {
    vg::synth::Spot s;
    s.u = (k % cols + 0.5) * width / cols + 0.37 * (k % 7) / 7.0;
    s.v = (k / cols + 0.5) * height / rows + 0.41 * (k % 5) / 5.0;
    s.diameter_px = diameter;
    s.peak_dn = 200.0;
    spots.push_back(s);
  }
  const auto img = vg::synth::render_spots(width, height, spots, sensor(), 42);
  Scene scene;
  scene.image = img.image;
  for (const auto& t : img.truth) scene.truth.emplace_back(t.u, t.v);
  return scene;
}

struct Errors {
  int false_targets{0};
  int missed{0};
};

Errors score(const std::vector<cv::Point2d>& found, const std::vector<cv::Point2d>& truth) {
  Errors e;
  std::vector<bool> hit(truth.size(), false);
  for (const auto& f : found) {
    bool matched = false;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (!hit[i] && std::hypot(f.x - truth[i].x, f.y - truth[i].y) < 2.0) {
        hit[i] = true;
        matched = true;
        break;
      }
    }
    if (!matched) ++e.false_targets;
  }
  for (const bool h : hit) e.missed += h ? 0 : 1;
  return e;
}

// OpenCV baseline 1: threshold + findContours + moments (buffers reused).
class ContoursBaseline {
 public:
  explicit ContoursBaseline(int threshold) : threshold_(threshold) {}
  const std::vector<cv::Point2d>& run(const cv::Mat& img) {
    cv::threshold(img, binary_, threshold_, 255, cv::THRESH_BINARY);
    cv::findContours(binary_, contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    centres_.clear();
    for (const auto& c : contours_) {
      const cv::Moments m = cv::moments(c);
      if (m.m00 > 0) centres_.emplace_back(m.m10 / m.m00, m.m01 / m.m00);
    }
    return centres_;
  }

 private:
  int threshold_;
  cv::Mat binary_;
  std::vector<std::vector<cv::Point>> contours_;
  std::vector<cv::Point2d> centres_;
};

// OpenCV baseline 2: SimpleBlobDetector on bright blobs.
class SimpleBlobBaseline {
 public:
  explicit SimpleBlobBaseline(int threshold) {
    cv::SimpleBlobDetector::Params p;
    p.blobColor = 255;
    p.minThreshold = static_cast<float>(threshold);
    p.maxThreshold = 255.0f;
    p.thresholdStep = 40.0f;
    p.minArea = 3.0f;
    p.filterByCircularity = false;
    p.filterByConvexity = false;
    p.filterByInertia = false;
    detector_ = cv::SimpleBlobDetector::create(p);
  }
  const std::vector<cv::Point2d>& run(const cv::Mat& img) {
    detector_->detect(img, keypoints_);
    centres_.clear();
    for (const auto& k : keypoints_) centres_.emplace_back(k.pt.x, k.pt.y);
    return centres_;
  }

 private:
  cv::Ptr<cv::SimpleBlobDetector> detector_;
  std::vector<cv::KeyPoint> keypoints_;
  std::vector<cv::Point2d> centres_;
};

std::vector<cv::Point2d> centres_of(Detector& det, const cv::Mat& img) {
  std::vector<cv::Point2d> c;
  for (const auto& t : det.detect(img).targets) c.push_back(t.centre);
  return c;
}

DetectParams params_for(const cv::Mat& img) {
  DetectParams p;
  p.threshold = vg::detect::background_sigma_threshold(img, 8.0);
  p.min_area = 3;
  return p;
}

double memcpy_us(const cv::Mat& img) {
  cv::Mat copy(img.size(), img.type());
  return time_us([&] {
    std::memcpy(copy.data, img.data, img.total());
    benchmark::DoNotOptimize(copy.data);
    benchmark::ClobberMemory();
  });
}

void figure_3_4() {
  std::printf(
      "\n== Thesis Figure 3.4: full-frame detection, 640x480, spots 6 px, read noise 2 DN\n");
  std::printf("%7s %8s | %9s %9s %9s %11s | %7s %9s %7s %8s | %s\n", "targets", "memcpy",
              "red-blue", "blob", "contours", "simpleblob", "rb/mcpy", "blob/mcpy", "rb/cont",
              "blob/cnt", "false (missed): red-blue blob contours simpleblob");
  for (const int n : {1, 16, 49, 100, 165}) {
    const Scene s = make_scene(640, 480, n);
    const DetectParams p = params_for(s.image);
    RedBlueDetector rb(p);
    BlobDetector blob(p);
    ContoursBaseline contours(p.threshold);
    SimpleBlobBaseline simple(p.threshold);
    const double t_mem = memcpy_us(s.image);
    const double t_rb = time_us([&] { benchmark::DoNotOptimize(rb.detect(s.image)); });
    const double t_blob = time_us([&] { benchmark::DoNotOptimize(blob.detect(s.image)); });
    const double t_cont = time_us([&] { benchmark::DoNotOptimize(contours.run(s.image)); });
    const double saved = g_budget_s;
    g_budget_s = std::min(g_budget_s, 0.1);  // ~20 ms a call
    const double t_simple = time_us([&] { benchmark::DoNotOptimize(simple.run(s.image)); });
    g_budget_s = saved;
    const Errors e_rb = score(centres_of(rb, s.image), s.truth);
    const Errors e_blob = score(centres_of(blob, s.image), s.truth);
    const Errors e_cont = score(contours.run(s.image), s.truth);
    const Errors e_simple = score(simple.run(s.image), s.truth);
    std::printf(
        "%7d %6.2fus | %7.2fus %7.2fus %7.2fus %9.0fus | %7.2f %9.2f %7.2f %8.2f | %d(%d) %d(%d) "
        "%d(%d) %d(%d)\n",
        n, t_mem, t_rb, t_blob, t_cont, t_simple, t_rb / t_mem, t_blob / t_mem, t_rb / t_cont,
        t_blob / t_cont, e_rb.false_targets, e_rb.missed, e_blob.false_targets, e_blob.missed,
        e_cont.false_targets, e_cont.missed, e_simple.false_targets, e_simple.missed);
    g_fig.worst_rb_us = std::max(g_fig.worst_rb_us, t_rb);
    g_fig.worst_blob_us = std::max(g_fig.worst_blob_us, t_blob);
    g_fig.worst_rb_mcpy = std::max(g_fig.worst_rb_mcpy, t_rb / t_mem);
    g_fig.worst_blob_mcpy = std::max(g_fig.worst_blob_mcpy, t_blob / t_mem);
    g_fig.worst_rb_cont = std::max(g_fig.worst_rb_cont, t_rb / t_cont);
    g_fig.worst_blob_cont = std::max(g_fig.worst_blob_cont, t_blob / t_cont);
    g_fig.false_rb += e_rb.false_targets;
    g_fig.false_blob += e_blob.false_targets;
    g_fig.missed_rb += e_rb.missed;
    g_fig.missed_blob += e_blob.missed;
  }
}

// The same frames without sub-pixel refinement: the thesis's algorithm alone (half-pixel
// centres), so the cost of the weighted centroid shows.
void unrefined() {
  std::printf("\n== The same, Refinement::none (detector centres only)\n");
  std::printf("%7s | %9s %9s | %7s %8s\n", "targets", "red-blue", "blob", "rb/mcpy", "blob/mcpy");
  for (const int n : {1, 16, 49, 100, 165}) {
    const Scene s = make_scene(640, 480, n);
    DetectParams p = params_for(s.image);
    p.refinement = vg::detect::Refinement::none;
    RedBlueDetector rb(p);
    BlobDetector blob(p);
    const double t_mem = memcpy_us(s.image);
    const double t_rb = time_us([&] { benchmark::DoNotOptimize(rb.detect(s.image)); });
    const double t_blob = time_us([&] { benchmark::DoNotOptimize(blob.detect(s.image)); });
    std::printf("%7d | %7.2fus %7.2fus | %7.2f %8.2f\n", n, t_rb, t_blob, t_rb / t_mem,
                t_blob / t_mem);
  }
}

void scaling() {
  std::printf("\n== Scaling with the frame size, 49 targets of 6 px\n");
  std::printf("%10s %8s | %9s %9s %9s | %10s %10s %9s\n", "size", "memcpy", "red-blue", "blob",
              "contours", "rb ns/px", "rb/mcpy", "rb/cont");
  double first_rb = 0, first_blob = 0, first_px = 0;
  for (const cv::Size sz :
       {cv::Size(320, 240), cv::Size(640, 480), cv::Size(1280, 720), cv::Size(1920, 1080)}) {
    const Scene s = make_scene(sz.width, sz.height, 49);
    const DetectParams p = params_for(s.image);
    RedBlueDetector rb(p);
    BlobDetector blob(p);
    ContoursBaseline contours(p.threshold);
    const double t_mem = memcpy_us(s.image);
    const double t_rb = time_us([&] { benchmark::DoNotOptimize(rb.detect(s.image)); });
    const double t_blob = time_us([&] { benchmark::DoNotOptimize(blob.detect(s.image)); });
    const double t_cont = time_us([&] { benchmark::DoNotOptimize(contours.run(s.image)); });
    std::printf("%4dx%-5d %6.2fus | %7.2fus %7.2fus %7.2fus | %10.4f %10.2f %9.2f\n", sz.width,
                sz.height, t_mem, t_rb, t_blob, t_cont, 1000.0 * t_rb / sz.area(), t_rb / t_mem,
                t_rb / t_cont);
    if (first_px == 0) {
      first_rb = t_rb;
      first_blob = t_blob;
      first_px = sz.area();
    }
    g_fig.growth_px = sz.area() / first_px;
    g_fig.growth_rb = t_rb / first_rb;
    g_fig.growth_blob = t_blob / first_blob;
  }
}

// The row scan's instruction sets (all this CPU has), on the Figure 3.4 frames at 1 and 165
// targets: the run-time choice against the SSE2 baseline every x86-64 has.
void scan_isas() {
  using vg::detect::RunImage;
  using vg::detect::ScanIsa;
  std::printf("\n== Row scan instruction sets (run-time choice: %s), 640x480, weighted\n",
              std::string(RunImage::name(RunImage::best_isa())).c_str());
  std::printf("%9s | %12s %12s | %12s %12s\n", "isa", "rb 1", "rb 165", "blob 1", "blob 165");
  const ScanIsa chosen = RunImage::default_isa();
  const Scene one = make_scene(640, 480, 1);
  const Scene many = make_scene(640, 480, 165);
  for (const ScanIsa isa : {ScanIsa::portable, ScanIsa::sse2, ScanIsa::avx2, ScanIsa::avx512}) {
    if (!RunImage::set_default_isa(isa)) {
      std::printf("%9s | not supported here\n", std::string(RunImage::name(isa)).c_str());
      continue;
    }
    double t[4];
    int k = 0;
    for (const Scene* sc : {&one, &many}) {
      RedBlueDetector rb(params_for(sc->image));
      BlobDetector blob(params_for(sc->image));
      t[k] = time_us([&] { benchmark::DoNotOptimize(rb.detect(sc->image)); });
      t[k + 2] = time_us([&] { benchmark::DoNotOptimize(blob.detect(sc->image)); });
      ++k;
    }
    std::printf("%9s | %10.2fus %10.2fus | %10.2fus %10.2fus\n",
                std::string(RunImage::name(isa)).c_str(), t[0], t[1], t[2], t[3]);
  }
  RunImage::set_default_isa(chosen);
}

void verdict(const char* goal, const char* figure, bool met) {
  std::printf("  %-58s %-34s %s\n", goal, figure, met ? "MET" : "NOT MET");
}

// The speed goals of docs/detect.md, judged on the figures measured above in this run.
void verdicts() {
  const Figures& f = g_fig;
  char buf[96];
  std::printf("\n== Speed goals, from the figures of this run\n");
  std::snprintf(buf, sizeof buf, "worst %.2f us", f.worst_rb_us);
  verdict("red-blue full frame <= 25 us at every target count", buf, f.worst_rb_us <= 25.0);
  std::snprintf(buf, sizeof buf, "worst %.2f us", f.worst_blob_us);
  verdict("blob full frame <= 25 us at every target count", buf, f.worst_blob_us <= 25.0);
  std::snprintf(buf, sizeof buf, "worst %.2f x", f.worst_rb_mcpy);
  verdict("red-blue <= 5 x memcpy at every target count", buf, f.worst_rb_mcpy <= 5.0);
  std::snprintf(buf, sizeof buf, "worst %.2f x", f.worst_blob_mcpy);
  verdict("blob <= 5 x memcpy at every target count", buf, f.worst_blob_mcpy <= 5.0);
  std::snprintf(buf, sizeof buf, "worst %.2f x contours", f.worst_rb_cont);
  verdict("red-blue >= 2 x faster than findContours at every count", buf, f.worst_rb_cont <= 0.5);
  std::snprintf(buf, sizeof buf, "worst %.2f x contours", f.worst_blob_cont);
  verdict("blob >= 2 x faster than findContours at every count", buf, f.worst_blob_cont <= 0.5);
  std::snprintf(buf, sizeof buf, "%d false, %d missed (rb); %d, %d (blob)", f.false_rb, f.missed_rb,
                f.false_blob, f.missed_blob);
  verdict("no false detection, no miss (both detectors)", buf,
          f.false_rb + f.missed_rb + f.false_blob + f.missed_blob == 0);
  std::snprintf(buf, sizeof buf, "pixels x%.1f: rb x%.1f, blob x%.1f", f.growth_px, f.growth_rb,
                f.growth_blob);
  verdict("cost grows no faster than the pixel count (320x240->1080p)", buf,
          f.growth_rb <= f.growth_px && f.growth_blob <= f.growth_px);
}

// --profile red-blue|blob N: loops one detector on N targets for about 3 s, for perf.
int profile(const std::string& which, int n) {
  g_budget_s = 3.0;
  const Scene s = make_scene(640, 480, n);
  DetectParams p = params_for(s.image);
  if (std::getenv("VG_BENCH_UNREFINED") != nullptr) p.refinement = vg::detect::Refinement::none;
  RedBlueDetector rb(p);
  BlobDetector blob(p);
  Detector& det = which == "blob" ? static_cast<Detector&>(blob) : static_cast<Detector&>(rb);
  std::printf("%s, %d targets: %.2f us per frame\n", which.c_str(), n,
              time_us([&] { benchmark::DoNotOptimize(det.detect(s.image)); }));
  return 0;
}

// --parts N [rounds]: where a detection's time goes on the Figure 3.4 frame with N targets,
// each part timed inside the same loop as the others (a part timed alone, on the same data
// again and again, can look faster than it is inside a detection): reading the frame (a blob
// detection of the same frame with threshold 254, where nothing is bright), then each
// detector without and with weighted refinement. Labelling and the component pass are a
// detection without refinement minus the reading; the refinement is the difference of the
// two detections. Also the run encoder alone (RunImage::encode: the row scan of the run
// labelling, used where the AVX-512 bit plane is not). The rounds (default 3) alternate the
// figures, and the smallest of each is printed: the machine is shared, and others' work only
// ever adds time.
int parts(int n, int rounds) {
  g_budget_s = 0.5;
  const Scene s = make_scene(640, 480, n);
  DetectParams p = params_for(s.image);
  DetectParams none = p;
  none.refinement = vg::detect::Refinement::none;
  DetectParams dark = none;
  dark.threshold = 254;
  BlobDetector blob(p), blob_none(none), blob_dark(dark);
  RedBlueDetector rb(p), rb_none(none);
  vg::detect::RunImage runs;
  const cv::Rect all(0, 0, s.image.cols, s.image.rows);
  runs.encode(s.image, all, p.threshold);
  const std::size_t run_count = runs.size();
  double t_mem = 1e30, t_read = 1e30, t_runs = 1e30, t_bn = 1e30, t_b = 1e30, t_rn = 1e30,
         t_r = 1e30;
  for (int r = 0; r < rounds; ++r) {
    t_mem = std::min(t_mem, memcpy_us(s.image));
    t_read =
        std::min(t_read, time_us([&] { benchmark::DoNotOptimize(blob_dark.detect(s.image)); }));
    t_runs = std::min(t_runs, time_us([&] {
                        runs.encode(s.image, all, p.threshold);
                        benchmark::DoNotOptimize(runs.size());
                      }));
    t_bn = std::min(t_bn, time_us([&] { benchmark::DoNotOptimize(blob_none.detect(s.image)); }));
    t_b = std::min(t_b, time_us([&] { benchmark::DoNotOptimize(blob.detect(s.image)); }));
    t_rn = std::min(t_rn, time_us([&] { benchmark::DoNotOptimize(rb_none.detect(s.image)); }));
    t_r = std::min(t_r, time_us([&] { benchmark::DoNotOptimize(rb.detect(s.image)); }));
  }
  std::printf("%d targets, %zu runs, 640x480, best of %d rounds (thread CPU time), row scan %s\n",
              n, run_count, rounds,
              std::string(vg::detect::RunImage::name(vg::detect::RunImage::default_isa())).c_str());
  std::printf(
      "  memcpy %.2f us | reading the frame (nothing bright) %.2f us | run encoder %.2f us\n",
      t_mem, t_read, t_runs);
  std::printf(
      "  blob:     %.2f us = reading %.2f + labelling and components %.2f + refinement %.2f "
      "(%.2f x memcpy)\n",
      t_b, t_read, t_bn - t_read, t_b - t_bn, t_b / t_mem);
  std::printf(
      "  red-blue: %.2f us = reading %.2f + labelling, components, junctions %.2f + refinement "
      "%.2f (%.2f x memcpy)\n",
      t_r, t_read, t_rn - t_read, t_r - t_rn, t_r / t_mem);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 3 && std::strcmp(argv[1], "--profile") == 0)
    return profile(argv[2], std::atoi(argv[3]));
  if (argc > 2 && std::strcmp(argv[1], "--parts") == 0)
    return parts(std::atoi(argv[2]), argc > 3 ? std::max(1, std::atoi(argv[3])) : 3);
  if (argc > 1 && std::strcmp(argv[1], "--quick") == 0) g_budget_s = 0.05;
  std::printf("vg_detect_bench: one thread, thread CPU time, median of 5 batches per figure\n");
  std::printf("row scan: %s (VG_DETECT_ISA=portable|sse2|avx2|avx512bw to force one)\n",
              std::string(vg::detect::RunImage::name(vg::detect::RunImage::default_isa())).c_str());
  figure_3_4();
  unrefined();
  scaling();
  scan_isas();
  verdicts();
  return 0;
}
