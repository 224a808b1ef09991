#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vg/detect/windowed_centroid.hpp"

namespace vg::detect {
namespace {

// A disc of `radius` px at (u, v) with a gaussian blur and a wide dim halo, integrated over
// each pixel (rendered 8x finer, then area-averaged), on a 40 x 40 background of 6 DN.
cv::Mat spot_image(double u, double v, double radius) {
  constexpr int k = 8;
  cv::Mat fine(40 * k, 40 * k, CV_32F, cv::Scalar(0));
  const cv::Point2d c((u + 0.5) * k - 0.5, (v + 0.5) * k - 0.5);
  cv::circle(fine, cv::Point(cvRound(c.x * 16), cvRound(c.y * 16)), cvRound(radius * k * 16),
             cv::Scalar(220), cv::FILLED, cv::LINE_AA, 4);
  cv::Mat blurred, halo;
  cv::GaussianBlur(fine, blurred, cv::Size(0, 0), 0.6 * k);
  cv::GaussianBlur(fine, halo, cv::Size(0, 0), 3.0 * k);
  cv::Mat coarse;
  cv::resize(blurred + 0.05 * halo, coarse, cv::Size(40, 40), 0, 0, cv::INTER_AREA);
  cv::Mat out;
  coarse.convertTo(out, CV_8U, 1.0, 6.0);
  return out;
}

TEST(WindowedCentroid, UnbiasedAtEverySubPixelPhase) {
  double worst = 0;
  for (double fx = 0; fx < 1; fx += 0.125)
    for (double fy = 0; fy < 1; fy += 0.25) {
      const double u = 19 + fx, v = 20 + fy;
      const cv::Mat im = spot_image(u, v, 1.5);
      // Start from a deliberately poor guess, as a box centroid of a thresholded blob can be.
      const auto c = windowed_centroid(im, {u + 0.3, v - 0.25}, 12);
      ASSERT_TRUE(c);
      worst = std::max(worst, std::hypot(c->x - u, c->y - v));
    }
  // 8-bit rounding of the image limits it.
  EXPECT_LT(worst, 0.01);
}

TEST(WindowedCentroid, RefusesWhatItCannotMeasure) {
  const cv::Mat im = spot_image(20, 20, 1.5);
  EXPECT_TRUE(windowed_centroid(im, {20, 20}, 12));
  EXPECT_FALSE(windowed_centroid(cv::Mat(), {20, 20}, 12));
  cv::Mat f;
  im.convertTo(f, CV_32F);
  EXPECT_FALSE(windowed_centroid(f, {20, 20}, 12));
  EXPECT_FALSE(windowed_centroid(im, {2, 20}, 12));  // window leaves the image
  EXPECT_FALSE(windowed_centroid(im, {std::nan(""), 20}, 12));
  const cv::Mat dark(40, 40, CV_8UC1, cv::Scalar(6));
  EXPECT_FALSE(windowed_centroid(dark, {20, 20}, 12));  // nothing above the background
}

// The straightforward form of the same iteration (one exp per window row and column, a square
// scan for the ring median, double throughout): the reference the optimised loops (float
// column sums) must reproduce to far below the noise of a spot centre.
std::optional<cv::Point2d> reference_windowed_centroid(const cv::Mat& image, cv::Point2d start,
                                                       double area_px) {
  const WindowedCentroidParams p;
  const double diameter = 2 * std::sqrt(std::max(area_px, 0.0) / std::numbers::pi);
  const double s = std::max(p.min_sigma_px, p.sigma_per_diameter * diameter);
  const double reach = 4 * s;
  const int half = static_cast<int>(std::ceil(reach + s + 1));
  const int side = 2 * half + 1;
  const int px0 = static_cast<int>(std::lround(start.x)) - half;
  const int py0 = static_cast<int>(std::lround(start.y)) - half;
  if (px0 < 0 || py0 < 0 || px0 + side > image.cols || py0 + side > image.rows) return std::nullopt;
  std::array<int, 256> hist{};
  int n = 0;
  const double r0 = reach, r1 = reach + 2;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const double d2 = (x - start.x) * (x - start.x) + (y - start.y) * (y - start.y);
      if (d2 >= r0 * r0 && d2 <= r1 * r1) ++hist[image.at<std::uint8_t>(y, x)], ++n;
    }
  double b = 0;
  for (int v = 0, acc = 0; v < 256 && n > 0; ++v)
    if ((acc += hist[v]) * 2 >= n) {
      b = v;
      break;
    }
  cv::Point2d c = start;
  for (int it = 0; it < p.iterations; ++it) {
    double sw = 0, swx = 0, swy = 0, swr2 = 0;
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i) {
        const double dx = px0 + i - c.x, dy = py0 + j - c.y;
        if (std::abs(dx) > reach + 1 || std::abs(dy) > reach + 1) continue;
        // The window is cut at the whole pixels within `reach` of the centre on each axis.
        const double cx = c.x - px0, cy = c.y - py0;
        if (i < std::floor(cx - reach) || i > std::ceil(cx + reach) || j < std::floor(cy - reach) ||
            j > std::ceil(cy + reach))
          continue;
        const double w = std::exp(-(dx * dx + dy * dy) / (2 * s * s)) *
                         (image.at<std::uint8_t>(py0 + j, px0 + i) - b);
        sw += w, swx += w * dx, swy += w * dy, swr2 += w * (dx * dx + dy * dy);
      }
    if (!(sw > 0)) return std::nullopt;
    const double q = std::clamp(swr2 / sw / 2 / (s * s), 0.0, 0.5);
    const cv::Point2d step(swx / sw / (1 - q), swy / sw / (1 - q));
    c += step;
    if (cv::norm(c - start) > s + 1) return std::nullopt;
    if (std::abs(step.x) < p.tolerance_px && std::abs(step.y) < p.tolerance_px) break;
  }
  return c;
}

// Read noise (and an optional background offset), row by row, saturated to 8 bits.
void add_noise(cv::Mat& im, int offset, std::normal_distribution<double>& noise,
               std::mt19937& rng) {
  for (int y = 0; y < im.rows; ++y)
    for (int x = 0; x < im.cols; ++x)
      im.at<std::uint8_t>(y, x) =
          cv::saturate_cast<std::uint8_t>(im.at<std::uint8_t>(y, x) + offset + noise(rng));
}

TEST(WindowedCentroid, MatchesTheStraightforwardIteration) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> frac(0, 1), radius(1.0, 4.5);
  std::normal_distribution<double> noise(0, 2);
  for (int trial = 0; trial < 40; ++trial) {
    const double u = 19 + frac(rng), v = 19 + frac(rng), r = radius(rng);
    cv::Mat im = spot_image(u, v, r);
    add_noise(im, 0, noise, rng);
    const double area = std::numbers::pi * r * r;
    const cv::Point2d start(u + 0.6 * (frac(rng) - 0.5), v + 0.6 * (frac(rng) - 0.5));
    const auto fast = windowed_centroid(im, start, area);
    const auto ref = reference_windowed_centroid(im, start, area);
    ASSERT_EQ(fast.has_value(), ref.has_value()) << trial;
    if (fast) {
      EXPECT_LT(cv::norm(*fast - *ref), 1e-5) << trial;  // float column sums
    }
  }
}

// The column sums (AVX2, SSE2, plain C++) and the moments (SSE2, plain C++) give the same
// centre to the last bit, so a figure measured on one machine holds on another.
TEST(WindowedCentroid, EveryInstructionSetGivesTheSameBits) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> frac(0, 1), radius(0.6, 6.0);
  std::normal_distribution<double> noise(0, 2);
  for (int trial = 0; trial < 60; ++trial) {
    const double u = 19 + frac(rng), v = 19 + frac(rng), r = radius(rng);
    cv::Mat im = spot_image(u, v, r);
    add_noise(im, 0, noise, rng);
    const cv::Point2d start(u + 0.6 * (frac(rng) - 0.5), v + 0.6 * (frac(rng) - 0.5));
    const double area = std::numbers::pi * r * r;
    WindowedCentroidParams newton;  // the 6-DOF mouse's
    newton.newton_stop_px = 2e-4;
    newton.ring_row_step = 2;
    for (const WindowedCentroidParams& p : {WindowedCentroidParams{}, newton}) {
      const auto best = detail::windowed_centroid(im, start, area, p, detail::ColumnIsa::Best, -1);
      for (const auto isa : {detail::ColumnIsa::Sse2, detail::ColumnIsa::Scalar}) {
        const auto other = detail::windowed_centroid(im, start, area, p, isa, -1);
        ASSERT_EQ(best.has_value(), other.has_value()) << trial;
        if (best) {
          EXPECT_EQ(best->centre.x, other->centre.x) << trial;
          EXPECT_EQ(best->centre.y, other->centre.y) << trial;
          EXPECT_EQ(best->background, other->background) << trial;  // the ring's spans too
        }
      }
    }
  }
}

// The ring's row spans (four rows per AVX2 instruction on Best, scalar otherwise) select the
// same pixels: on uniform noise, where one pixel more or less in the ring often moves the
// median, every start and size gives the same median on every path.
TEST(WindowedCentroid, RingSpansAreTheSameOnEveryPath) {
  std::mt19937 rng(19);
  std::uniform_int_distribution<int> level(0, 120);
  std::uniform_real_distribution<double> pos(19.5, 20.5), radius(1.0, 3.0);
  std::set<int> medians;
  int checked = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const double r = radius(rng);
    cv::Mat im = spot_image(pos(rng), pos(rng), r);  // a spot the iteration converges on
    for (int y = 0; y < im.rows; ++y)
      for (int x = 0; x < im.cols; ++x)
        im.at<std::uint8_t>(y, x) =
            cv::saturate_cast<std::uint8_t>(im.at<std::uint8_t>(y, x) + level(rng));
    const cv::Point2d start(pos(rng), pos(rng));
    const double area = std::numbers::pi * r * r;
    WindowedCentroidParams p;
    p.ring_row_step = 1 + trial % 2;  // every row, every other row
    const auto best = detail::windowed_centroid(im, start, area, p, detail::ColumnIsa::Best, -1);
    const auto plain = detail::windowed_centroid(im, start, area, p, detail::ColumnIsa::Scalar, -1);
    ASSERT_EQ(best.has_value(), plain.has_value()) << trial;
    if (!best) continue;
    ++checked;
    EXPECT_EQ(best->background, plain->background) << trial;
    medians.insert(best->background);
  }
  EXPECT_GT(checked, 60);
  EXPECT_GT(medians.size(), 10u);  // the medians do depend on the ring's pixels
}

// Newton's step (newton_stop_px > 0): the error left after one step of h px is within
// 0.5 h^2 / sigma of the fixed point (the bound the stop relies on; plus the float sums'
// ~1e-5 px), the iteration ends within newton_stop_px of it, and from a start as near as a
// detector's centroid usually is (<= 0.015 px; sigma >= 1.4 px) it ends after that one step.
TEST(WindowedCentroid, NewtonStepErrorIsQuadraticAndBounded) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> frac(0, 1), radius(0.6, 4.0),
      angle(0, 2 * std::numbers::pi);
  std::normal_distribution<double> noise(0, 2);
  WindowedCentroidParams converged;  // the gain steps to the last bit
  converged.iterations = 60;
  converged.tolerance_px = 0;
  WindowedCentroidParams newton;
  newton.newton_stop_px = 2e-4;
  WindowedCentroidParams one_step = newton;
  one_step.iterations = 1;
  int checked = 0, near_starts = 0, one_step_ends = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const double u = 19 + frac(rng), v = 19 + frac(rng), r = radius(rng);
    cv::Mat im = spot_image(u, v, r);
    add_noise(im, 0, noise, rng);
    const double area = std::numbers::pi * r * r;
    const double s = std::max(0.8, 0.35 * 2 * r);  // the window's sigma (default params)
    for (const double offset : {0.002, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3}) {
      const double a = angle(rng);
      const cv::Point2d start(u + offset * std::cos(a), v + offset * std::sin(a));
      const auto fixed = windowed_centroid(im, start, area, converged);
      const auto first = windowed_centroid(im, start, area, one_step);
      const auto full = windowed_centroid(im, start, area, newton);
      ASSERT_EQ(fixed.has_value(), full.has_value()) << trial;
      if (!fixed) continue;
      ASSERT_TRUE(first) << trial;
      ++checked;
      const double h = cv::norm(*first - start);
      EXPECT_LT(cv::norm(*first - *fixed), 0.5 * h * h / s + 2e-5)
          << trial << " r " << r << " step " << h;
      EXPECT_LT(cv::norm(*full - *fixed), newton.newton_stop_px + 2e-5) << trial << " r " << r;
      if (cv::norm(start - *fixed) <= 0.015 && r >= 2) {
        ++near_starts;
        one_step_ends += *full == *first;
      }
    }
  }
  EXPECT_GT(checked, 500);
  EXPECT_GT(near_starts, 50);
  EXPECT_EQ(one_step_ends, near_starts);
}

// The ring on every other row (ring_row_step = 2, the 6-DOF mouse's): half the pixels, the
// median within 1 DN of the whole ring's and the centre within 1e-4 px, on spots with read
// noise over a dark and a bright background.
TEST(WindowedCentroid, RingOnEveryOtherRowKeepsTheBackgroundAndTheCentre) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> frac(0, 1), radius(1.0, 4.0);
  std::normal_distribution<double> noise(0, 2);
  WindowedCentroidParams sparse;
  sparse.ring_row_step = 2;
  int checked = 0, moved = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double u = 19 + frac(rng), v = 19 + frac(rng), r = radius(rng);
    cv::Mat im = spot_image(u, v, r);
    const int offset = trial % 3 == 0 ? 100 : 0;
    add_noise(im, offset, noise, rng);
    const cv::Point2d start(u + 0.1 * (frac(rng) - 0.5), v + 0.1 * (frac(rng) - 0.5));
    const double area = std::numbers::pi * r * r;
    const auto whole = windowed_centroid_with_background(im, start, area, -1);
    const auto half = windowed_centroid_with_background(im, start, area, -1, sparse);
    ASSERT_EQ(whole.has_value(), half.has_value()) << trial;
    if (!whole) continue;
    ++checked;
    EXPECT_LE(std::abs(half->background - whole->background), 1) << trial;
    moved += half->background != whole->background;
    EXPECT_LT(cv::norm(half->centre - whole->centre), 1e-4) << trial << " r " << r;
  }
  EXPECT_GT(checked, 50);
  EXPECT_GT(moved, 0);  // the sparse ring is a different sample, not the same pixels
}

// The background hint changes only the cost of the ring median: any hint (none, far below,
// right, far above, out of range) gives the same centre to the last bit and the same median,
// the image's background within the noise.
TEST(WindowedCentroid, BackgroundHintChangesNoBit) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> frac(0, 1), radius(0.8, 5.0);
  std::normal_distribution<double> noise(0, 2);
  for (int trial = 0; trial < 40; ++trial) {
    const double u = 19 + frac(rng), v = 19 + frac(rng), r = radius(rng);
    cv::Mat im = spot_image(u, v, r);
    const int offset = trial % 4 == 0 ? 100 : 0;  // some brighter backgrounds too
    add_noise(im, offset, noise, rng);
    const cv::Point2d start(u + 0.6 * (frac(rng) - 0.5), v + 0.6 * (frac(rng) - 0.5));
    const double area = std::numbers::pi * r * r;
    const auto plain = windowed_centroid(im, start, area);
    const auto unhinted = windowed_centroid_with_background(im, start, area, -1);
    ASSERT_EQ(plain.has_value(), unhinted.has_value()) << trial;
    if (!plain) continue;
    EXPECT_EQ(plain->x, unhinted->centre.x) << trial;
    EXPECT_EQ(plain->y, unhinted->centre.y) << trial;
    EXPECT_NEAR(unhinted->background, 6 + offset, 3) << trial;
    for (const int hint : {0, 1, unhinted->background - 1, unhinted->background,
                           unhinted->background + 1, 200, 254, 255, 1000}) {
      const auto hinted = windowed_centroid_with_background(im, start, area, hint);
      ASSERT_TRUE(hinted.has_value()) << trial << " hint " << hint;
      EXPECT_EQ(hinted->background, unhinted->background) << trial << " hint " << hint;
      EXPECT_EQ(hinted->centre.x, plain->x) << trial << " hint " << hint;
      EXPECT_EQ(hinted->centre.y, plain->y) << trial << " hint " << hint;
    }
  }
}

// A spot in a window of a larger image (a non-continuous cv::Mat, as an ROI view is) gives the
// same centre as in its own image: the row step is honoured and nothing past the view is read.
TEST(WindowedCentroid, HonoursTheRowStepOfAView) {
  const cv::Mat im = spot_image(20.3, 19.6, 2.5);
  cv::Mat big(80, 90, CV_8UC1, cv::Scalar(6));
  im.copyTo(big(cv::Rect(30, 25, 40, 40)));
  const cv::Mat view = big(cv::Rect(30, 25, 40, 40));
  ASSERT_FALSE(view.isContinuous());
  const auto a = windowed_centroid(im, {20.5, 19.5}, 20);
  const auto b = windowed_centroid(view, {20.5, 19.5}, 20);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->x, b->x);
  EXPECT_EQ(a->y, b->y);
}

}  // namespace
}  // namespace vg::detect
