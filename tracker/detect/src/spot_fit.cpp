#include "vg/detect/spot_fit.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <opencv2/core.hpp>

namespace vg::detect {
namespace {

using Vec6 = cv::Vec<double, 6>;
using Mat6 = cv::Matx<double, 6, 6>;
enum { U, V, A, B, R, W };

struct Pixel {
  double x, y, value;
};

struct Model {
  double value;
  Vec6 grad;
};

// I = b + A Phi(z), z = (R - r) / w.
Model evaluate(const Vec6& p, double x, double y) {
  const double dx = x - p[U], dy = y - p[V];
  const double r = std::sqrt(dx * dx + dy * dy);
  const double w = p[W];
  const double z = (p[R] - r) / w;
  const double phi_cdf = 0.5 * std::erfc(-z / std::numbers::sqrt2);
  const double phi = std::exp(-0.5 * z * z) / std::sqrt(2 * std::numbers::pi);
  const double k = p[A] * phi / w;  // dI/dR
  Model m;
  m.value = p[B] + p[A] * phi_cdf;
  const double inv_r = r > 1e-9 ? 1 / r : 0.0;
  m.grad = Vec6(k * dx * inv_r, k * dy * inv_r, phi_cdf, 1.0, k, -k * z);
  return m;
}

struct Normal {
  Mat6 jtj;
  Vec6 jtr;
  double chi2{0};
};

Normal accumulate(const std::vector<Pixel>& px, const Vec6& p, const SpotFitParams& s) {
  Normal n;
  const double read2 = s.read_noise_dn * s.read_noise_dn + 1.0 / 12;  // + quantisation
  for (const Pixel& q : px) {
    const Model m = evaluate(p, q.x, q.y);
    const double var =
        read2 + (s.electrons_per_dn > 0 ? std::max(m.value, 0.0) / s.electrons_per_dn : 0.0);
    const double wt = 1 / var;
    const double res = q.value - m.value;
    n.chi2 += wt * res * res;
    for (int i = 0; i < 6; ++i) {
      n.jtr[i] += wt * m.grad[i] * res;
      for (int j = i; j < 6; ++j) n.jtj(i, j) += wt * m.grad[i] * m.grad[j];
    }
  }
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < i; ++j) n.jtj(i, j) = n.jtj(j, i);
  return n;
}

bool finite(const Vec6& p) {
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(p[i])) return false;
  return true;
}

}  // namespace

std::optional<SpotFit> fit_spot(const cv::Mat& image, cv::Point2d start, double area_px,
                                const SpotFitParams& s) {
  if (image.empty() || image.type() != CV_8UC1 || !std::isfinite(start.x) ||
      !std::isfinite(start.y) || !std::isfinite(area_px))
    return std::nullopt;
  if (start.x < -0.5 || start.y < -0.5 || start.x >= image.cols - 0.5 ||
      start.y >= image.rows - 0.5)
    return std::nullopt;
  const double r0 = std::max(1.0, std::sqrt(std::max(area_px, 1.0) / std::numbers::pi));
  const double w0 = 0.8;
  const double reach = std::min(r0 + 3 * w0 + s.window_margin_px, 64.0);
  const int x0 = static_cast<int>(std::floor(start.x - reach));
  const int x1 = static_cast<int>(std::ceil(start.x + reach));
  const int y0 = static_cast<int>(std::floor(start.y - reach));
  const int y1 = static_cast<int>(std::ceil(start.y + reach));
  SpotFit fit;
  fit.clipped = x0 < 0 || y0 < 0 || x1 >= image.cols || y1 >= image.rows;
  std::vector<Pixel> px;
  std::vector<double> ring;
  double peak = 0;
  for (int y = std::max(0, y0); y <= std::min(image.rows - 1, y1); ++y) {
    const std::uint8_t* row = image.ptr<std::uint8_t>(y);
    for (int x = std::max(0, x0); x <= std::min(image.cols - 1, x1); ++x) {
      px.push_back({static_cast<double>(x), static_cast<double>(y), static_cast<double>(row[x])});
      peak = std::max(peak, px.back().value);
      if (std::hypot(x - start.x, y - start.y) > reach - 1.5) ring.push_back(row[x]);
    }
  }
  if (px.size() < 16 || ring.empty()) return std::nullopt;
  std::nth_element(ring.begin(), ring.begin() + ring.size() / 2, ring.end());
  const double b0 = ring[ring.size() / 2];
  Vec6 p(start.x, start.y, std::max(peak - b0, 1.0), b0, r0, w0);

  Normal n = accumulate(px, p, s);
  double lambda = 1e-3;
  for (fit.iterations = 0; fit.iterations < s.max_iterations; ++fit.iterations) {
    Mat6 a = n.jtj;
    for (int i = 0; i < 6; ++i) a(i, i) *= 1 + lambda;
    Vec6 step;
    if (!cv::solve(a, n.jtr, step, cv::DECOMP_CHOLESKY)) return std::nullopt;
    Vec6 q = p + step;
    q[W] = std::max(q[W], 0.2);  // the blur cannot vanish: the pixel itself integrates
    q[R] = std::max(q[R], 0.0);
    const Normal m = accumulate(px, q, s);
    if (finite(q) && m.chi2 <= n.chi2) {
      p = q;
      n = m;
      lambda = std::max(lambda / 10, 1e-9);
      if (std::abs(step[U]) < s.tolerance_px && std::abs(step[V]) < s.tolerance_px) break;
    } else {
      lambda *= 10;
      if (lambda > 1e6) break;
    }
  }
  // A spot must stand out of the pixel noise (a flat patch fits any small disc).
  const double noise = std::sqrt(s.read_noise_dn * s.read_noise_dn + 1.0 / 12);
  if (!finite(p) || !(p[A] > 5 * noise)) return std::nullopt;
  if (std::hypot(p[U] - start.x, p[V] - start.y) > p[R] + 2) return std::nullopt;

  // Covariance of the parameters: (J^T W J)^-1 scaled by the reduced chi^2 when above 1 (so a
  // noise model that is too optimistic, or a profile the disc model does not fit, widens the
  // errors instead of hiding them).
  Mat6 cov;
  if (!(cv::invert(n.jtj, cov, cv::DECOMP_CHOLESKY) > 0)) return std::nullopt;
  const double dof = static_cast<double>(px.size()) - 6;
  const double scale = std::max(n.chi2 / dof, 1.0);
  fit.centre = {p[U], p[V]};
  fit.sigma_u_px = std::sqrt(cov(U, U) * scale);
  fit.sigma_v_px = std::sqrt(cov(V, V) * scale);
  fit.amplitude_dn = p[A];
  fit.background_dn = p[B];
  fit.radius_px = p[R];
  fit.blur_px = p[W];
  fit.pixels = static_cast<int>(px.size());
  double rss = 0;
  for (const Pixel& q : px) {
    const double e = q.value - evaluate(p, q.x, q.y).value;
    rss += e * e;
  }
  fit.rms_residual_dn = std::sqrt(rss / static_cast<double>(px.size()));
  if (!std::isfinite(fit.sigma_u_px) || !std::isfinite(fit.sigma_v_px)) return std::nullopt;
  return fit;
}

}  // namespace vg::detect
