#include "screen_painter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace vg::synth::detail {

namespace {

struct EdgeLine {
  double a, b, c;  // a u + b v + c = signed distance (px), positive inside
};

// floor() without a libm call; the argument is bounded (a screen coordinate over a cell size).
long floor_to_long(double x) {
  x = std::clamp(x, -1e9, 1e9);
  const auto t = static_cast<long>(x);
  return static_cast<double>(t) > x ? t - 1 : t;
}

// The ideal normalised coordinates (the ray x/z, y/z) of every pixel centre of a lens's image,
// kept per thread for the last lens (the undistortion's Newton steps cost more than the
// painting; a scene's lens does not change from frame to frame).
class IdealMap {
 public:
  static const IdealMap& of(const camera::CameraModel& lens) {
    thread_local std::unique_ptr<IdealMap> cached;
    if (!cached || !cached->same_lens(lens)) cached.reset(new IdealMap(lens));
    return *cached;
  }
  Eigen::Vector2d at(int i, int j) const {
    return map_[static_cast<std::size_t>(j) * static_cast<std::size_t>(w_) +
                static_cast<std::size_t>(i)];
  }
  // Bilinear between the pixel centres (the map is smooth: sub-pixel samples near the edges).
  Eigen::Vector2d interpolate(double u, double v) const {
    const int i = std::clamp(static_cast<int>(std::floor(u)), 0, w_ - 2);
    const int j = std::clamp(static_cast<int>(std::floor(v)), 0, h_ - 2);
    const double a = u - i, b = v - j;
    return (1 - b) * ((1 - a) * at(i, j) + a * at(i + 1, j)) +
           b * ((1 - a) * at(i, j + 1) + a * at(i + 1, j + 1));
  }

 private:
  explicit IdealMap(const camera::CameraModel& lens)
      : lens_(lens), w_(lens.width()), h_(lens.height()) {
    std::vector<Eigen::Vector2d> px;
    px.reserve(static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_));
    for (int j = 0; j < h_; ++j)
      for (int i = 0; i < w_; ++i) px.emplace_back(i, j);
    map_ = lens.undistort_normalised(px);
  }
  bool same_lens(const camera::CameraModel& lens) const {
    return lens.k() == lens_.k() && lens.distortion() == lens_.distortion() &&
           lens.image_size() == lens_.image_size();
  }
  camera::CameraModel lens_;
  int w_, h_;
  std::vector<Eigen::Vector2d> map_;
};

// The screen seen through its lens: each pixel's ray (IdealMap) through the plane's
// homography; inside/outside against the straight edges of the ideal quadrilateral, pixels
// within about a pixel of an edge 4 x 4 supersampled (so the curved edges' area is integrated
// as the straight ones' is).
void paint_through_lens(SignalImage& signal, const ProjectedScreen& screen, double white,
                        double dark) {
  const camera::CameraModel& lens = *screen.lens;
  if (lens.width() != signal.width() || lens.height() != signal.height()) return;
  const IdealMap& map = IdealMap::of(lens);
  const cv::Matx33d H = screen.camera_to_screen();  // ideal normalised -> screen
  const cv::Matx33d Hi = screen.screen_to_camera();
  std::array<Eigen::Vector2d, 4> q{};
  const std::array<cv::Point2d, 4> sc{cv::Point2d(0, 0), cv::Point2d(screen.screen_width, 0),
                                      cv::Point2d(screen.screen_width, screen.screen_height),
                                      cv::Point2d(0, screen.screen_height)};
  for (std::size_t k = 0; k < 4; ++k) {
    const cv::Vec3d p = Hi * cv::Vec3d(sc[k].x, sc[k].y, 1.0);
    q[k] = {p[0] / p[2], p[1] / p[2]};
  }
  double area2 = 0.0;
  for (std::size_t k = 0; k < 4; ++k)
    area2 += q[k].x() * q[(k + 1) % 4].y() - q[(k + 1) % 4].x() * q[k].y();
  const double orient = area2 >= 0.0 ? 1.0 : -1.0;
  std::array<EdgeLine, 4> edges{};
  const double f = lens.mean_focal_px();  // normalised distance -> about a pixel
  for (std::size_t k = 0; k < 4; ++k) {
    const Eigen::Vector2d d = q[(k + 1) % 4] - q[k];
    const double len = d.norm();
    if (len < 1e-12) return;
    const double a = orient * -d.y() / len * f, b = orient * d.x() / len * f;
    edges[k] = {a, b, -(a * q[k].x() + b * q[k].y())};
  }
  const int cells_x = std::max(1, screen.content_cells);
  const int cells_y = std::max(1, cells_x * 3 / 4);
  const double cell_w = static_cast<double>(screen.screen_width) / cells_x;
  const double cell_h = static_cast<double>(screen.screen_height) / cells_y;
  auto content = [&](const Eigen::Vector2d& n) {
    if (dark == white) return white;
    const cv::Vec3d p = H * cv::Vec3d(n.x(), n.y(), 1.0);
    const long cx = floor_to_long(p[0] / p[2] / cell_w);
    const long cy = floor_to_long(p[1] / p[2] / cell_h);
    return ((cx + cy) & 1) != 0 ? dark : white;
  };
  auto distance = [&](const Eigen::Vector2d& n) {
    double d = 1e300;
    for (const auto& e : edges) d = std::min(d, e.a * n.x() + e.b * n.y() + e.c);
    return d;
  };
  // Barrel or pincushion, a pixel near an edge is within 1.5 "ideal pixels" of it inside any
  // real field of view (the local scale of a real lens stays within 0.5-1.5).
  constexpr double kNear = 1.5;
  constexpr int kSub = 4;
  for (int j = 0; j < signal.height(); ++j) {
    float* row = signal.signal().ptr<float>(j);
    for (int i = 0; i < signal.width(); ++i) {
      const Eigen::Vector2d n = map.at(i, j);
      const double d = distance(n);
      if (d >= kNear) {
        row[i] += static_cast<float>(content(n));
      } else if (d > -kNear) {
        double sum = 0.0;
        for (int sj = 0; sj < kSub; ++sj)
          for (int si = 0; si < kSub; ++si) {
            const Eigen::Vector2d m =
                map.interpolate(i - 0.5 + (si + 0.5) / kSub, j - 0.5 + (sj + 0.5) / kSub);
            if (distance(m) >= 0.0) sum += content(m);
          }
        row[i] += static_cast<float>(sum / (kSub * kSub));
      }
    }
  }
}

}  // namespace

void paint_screen(SignalImage& signal, const ProjectedScreen& screen, double contrast,
                  double scale) {
  if (screen.lens) {
    const double white = screen.level_dn * scale;
    paint_through_lens(signal, screen, white, white * (1.0 - std::clamp(contrast, 0.0, 1.0)));
    return;
  }
  const auto& q = screen.corners_px;
  double area2 = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& p0 = q[i];
    const auto& p1 = q[(i + 1) % 4];
    area2 += p0.x * p1.y - p1.x * p0.y;
  }
  const double orient = area2 >= 0.0 ? 1.0 : -1.0;
  std::array<EdgeLine, 4> edges{};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& p0 = q[i];
    const auto& p1 = q[(i + 1) % 4];
    const double dx = p1.x - p0.x, dy = p1.y - p0.y;
    const double len = std::hypot(dx, dy);
    if (len < 1e-9) return;
    // Left normal (-dy, dx) points inside for a positively oriented polygon.
    const double a = orient * -dy / len, b = orient * dx / len;
    edges[i] = {a, b, -(a * p0.x + b * p0.y)};
  }
  double umin = q[0].x, umax = q[0].x, vmin = q[0].y, vmax = q[0].y;
  for (const auto& p : q) {
    umin = std::min(umin, p.x), umax = std::max(umax, p.x);
    vmin = std::min(vmin, p.y), vmax = std::max(vmax, p.y);
  }
  auto index = [](double x, int limit) {
    return static_cast<int>(std::clamp(x, -1.0, static_cast<double>(limit)));
  };
  const int i0 = std::max(0, index(std::floor(umin), signal.width()));
  const int i1 = std::min(signal.width() - 1, index(std::ceil(umax), signal.width()));
  const int j0 = std::max(0, index(std::floor(vmin), signal.height()));
  const int j1 = std::min(signal.height() - 1, index(std::ceil(vmax), signal.height()));
  if (i0 > i1 || j0 > j1) return;

  const cv::Matx33d H = screen.camera_to_screen();
  const int cells_x = std::max(1, screen.content_cells);
  const int cells_y = std::max(1, cells_x * 3 / 4);
  const double cell_w = static_cast<double>(screen.screen_width) / cells_x;
  const double cell_h = static_cast<double>(screen.screen_height) / cells_y;
  const double white = screen.level_dn * scale;
  const double dark = white * (1.0 - std::clamp(contrast, 0.0, 1.0));
  const double inv_cell_w = 1.0 / cell_w, inv_cell_h = 1.0 / cell_h;
  const bool plain = dark == white;
  // Checkerboard value at screen coordinates given as homogeneous (x, y, w).
  auto content_h = [&](double x, double y, double w) {
    if (plain) return white;
    const double inv = 1.0 / w;
    const long cx = floor_to_long(x * inv * inv_cell_w);
    const long cy = floor_to_long(y * inv * inv_cell_h);
    return ((cx + cy) & 1) != 0 ? dark : white;
  };
  auto content = [&](double u, double v) {
    return content_h(H(0, 0) * u + H(0, 1) * v + H(0, 2), H(1, 0) * u + H(1, 1) * v + H(1, 2),
                     H(2, 0) * u + H(2, 1) * v + H(2, 2));
  };
  constexpr int kSub = 4;  // sub-samples per side in pixels that an edge crosses
  constexpr double kHalfDiagonal = 0.7072;
  for (int j = j0; j <= j1; ++j) {
    float* row = signal.signal().ptr<float>(j);
    // Screen coordinates and edge distances are affine in u along a row: step them.
    double x = H(0, 0) * i0 + H(0, 1) * j + H(0, 2);
    double y = H(1, 0) * i0 + H(1, 1) * j + H(1, 2);
    double w = H(2, 0) * i0 + H(2, 1) * j + H(2, 2);
    std::array<double, 4> d{};
    for (std::size_t e = 0; e < 4; ++e) d[e] = edges[e].a * i0 + edges[e].b * j + edges[e].c;
    for (int i = i0; i <= i1; ++i) {
      const double dmin = std::min(std::min(d[0], d[1]), std::min(d[2], d[3]));
      if (dmin >= kHalfDiagonal) {
        row[i] += static_cast<float>(content_h(x, y, w));
      } else if (dmin > -kHalfDiagonal) {
        double sum = 0.0;
        for (int sj = 0; sj < kSub; ++sj)
          for (int si = 0; si < kSub; ++si) {
            const double u = i - 0.5 + (si + 0.5) / kSub;
            const double v = j - 0.5 + (sj + 0.5) / kSub;
            bool inside = true;
            for (const auto& e : edges) inside = inside && e.a * u + e.b * v + e.c >= 0.0;
            if (inside) sum += content(u, v);
          }
        row[i] += static_cast<float>(sum / (kSub * kSub));
      }
      x += H(0, 0), y += H(1, 0), w += H(2, 0);
      for (std::size_t e = 0; e < 4; ++e) d[e] += edges[e].a;
    }
  }
}

}  // namespace vg::synth::detail
