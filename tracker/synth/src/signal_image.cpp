#include "signal_image.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "random.hpp"

namespace vg::synth::detail {

namespace {

bool finite_non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

constexpr double kMaxLevelDn = 1e6;  // far beyond saturation; keeps every sum finite

struct Window {
  int i0, i1, j0, j1;  // inclusive pixel range; empty when i0 > i1 or j0 > j1
  bool empty() const { return i0 > i1 || j0 > j1; }
};

// Pixel index of a coordinate, clamped to [-1, limit] before the conversion (a far-away
// coordinate must not overflow int).
int pixel_index(double x, int limit) {
  return static_cast<int>(std::clamp(x, -1.0, static_cast<double>(limit)));
}

Window window_around(double u, double v, double reach, int width, int height) {
  return Window{std::max(0, pixel_index(std::floor(u - reach), width)),
                std::min(width - 1, pixel_index(std::ceil(u + reach), width)),
                std::max(0, pixel_index(std::floor(v - reach), height)),
                std::min(height - 1, pixel_index(std::ceil(v + reach), height))};
}

// Fraction of a gaussian (centre c, sigma s) falling in each pixel [k - 0.5, k + 0.5).
void gaussian_pixel_weights(double c, double sigma, int k0, int k1, std::vector<double>& w) {
  w.resize(static_cast<std::size_t>(k1 - k0 + 1));
  const NormalTables& nt = NormalTables::get();
  double lower = nt.cdf((k0 - 0.5 - c) / sigma);
  for (int k = k0; k <= k1; ++k) {
    const double upper = nt.cdf((k + 0.5 - c) / sigma);
    w[static_cast<std::size_t>(k - k0)] = upper - lower;
    lower = upper;
  }
}

// The halo grain's value at a pixel offset (di, dj) from the spot: approximately standard
// normal (the sum of four uniform deviates, scaled to unit variance), fixed by the seed.
double grain_value(std::uint64_t seed, long di, long dj) {
  std::uint64_t state = seed ^ (static_cast<std::uint64_t>(di) * 0x9E3779B97F4A7C15ULL) ^
                        (static_cast<std::uint64_t>(dj) * 0xC2B2AE3D27D4EB4FULL);
  const std::uint64_t bits = splitmix64(state);
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) sum += static_cast<double>((bits >> (16 * k)) & 0xFFFF) / 65536.0;
  return (sum - 2.0) * std::sqrt(3.0);  // 4 uniforms: mean 2, variance 1/3
}

}  // namespace

void validate(const SensorModel& s) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("synthetic sensor: " + what);
  };
  if (!(std::isfinite(s.psf_sigma_px) && s.psf_sigma_px >= 0.05 && s.psf_sigma_px <= 50.0))
    fail("psf_sigma_px must be in [0.05, 50] px");
  if (!finite_non_negative(s.ambient_dn) || s.ambient_dn > kMaxLevelDn)
    fail("ambient_dn must be in [0, 1e6]");
  if (!std::isfinite(s.ambient_gradient_u) || !std::isfinite(s.ambient_gradient_v))
    fail("ambient gradient must be finite");
  if (std::abs(s.ambient_gradient_u) > 1e3 || std::abs(s.ambient_gradient_v) > 1e3)
    fail("ambient gradient must be within +-1000 DN per px");
  if (!finite_non_negative(s.exposure_scale) || s.exposure_scale > 1e3)
    fail("exposure_scale must be in [0, 1000]");
  if (!(std::isfinite(s.analog_gain) && s.analog_gain >= 0.1 && s.analog_gain <= 64.0))
    fail("analog_gain must be in [0.1, 64]");
  if (!finite_non_negative(s.black_level_dn) || s.black_level_dn > 255.0)
    fail("black_level_dn must be in [0, 255]");
  if (!finite_non_negative(s.electrons_per_dn) || s.electrons_per_dn > 1e4 ||
      (s.electrons_per_dn > 0.0 && s.electrons_per_dn < 0.1))
    fail("electrons_per_dn must be 0 (no shot noise) or in [0.1, 1e4]");
  if (!finite_non_negative(s.read_noise_dn) || s.read_noise_dn > 100.0)
    fail("read_noise_dn must be in [0, 100]");
}

SignalImage::SignalImage(int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw std::invalid_argument("synthetic camera: image size must be 1..16384 px per side, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  signal_.create(height, width, CV_32FC1);
  clear();
}

void SignalImage::clear() { signal_.setTo(0.0f); }

void SignalImage::fill_ambient(const SensorModel& sensor, const std::vector<double>* row_scale) {
  const double cu = 0.5 * (width() - 1);
  const double cv = 0.5 * (height() - 1);
  for (int j = 0; j < height(); ++j) {
    auto* row = signal_.ptr<float>(j);
    const double scale = sensor.exposure_scale *
                         (row_scale != nullptr ? (*row_scale)[static_cast<std::size_t>(j)] : 1.0);
    const double row_level = sensor.ambient_dn + sensor.ambient_gradient_v * (j - cv);
    if (sensor.ambient_gradient_u == 0.0) {
      std::fill(row, row + width(), static_cast<float>(std::max(0.0, row_level) * scale));
      continue;
    }
    for (int i = 0; i < width(); ++i) {
      const double level = row_level + sensor.ambient_gradient_u * (i - cu);
      row[i] = static_cast<float>(std::max(0.0, level) * scale);
    }
  }
}

double SignalImage::reach(const Spot& spot, double psf_sigma_px) {
  const double r = 0.5 * spot.diameter_px;
  const double halo_sigma = spot.halo_sigma_px > 0.0 ? spot.halo_sigma_px : 1.5 * r + 1.0;
  const double disc = r + 5.0 * psf_sigma_px + 1.0;
  return spot.halo_fraction > 0.0 ? std::max(disc, 3.5 * halo_sigma + 1.0) : disc;
}

double SignalImage::add_spot(const Spot& spot, double psf_sigma_px, double weight, int row_lo,
                             int row_hi) {
  if (!std::isfinite(spot.u) || !std::isfinite(spot.v))
    throw std::invalid_argument("spot centre must be finite");
  if (!finite_non_negative(spot.diameter_px) || spot.diameter_px > 4096.0)
    throw std::invalid_argument("spot diameter must be in [0, 4096] px");
  if (!finite_non_negative(spot.peak_dn) || spot.peak_dn > kMaxLevelDn)
    throw std::invalid_argument("spot peak must be in [0, 1e6] DN");
  if (!finite_non_negative(spot.halo_fraction) || !finite_non_negative(spot.halo_sigma_px) ||
      !finite_non_negative(spot.halo_grain))
    throw std::invalid_argument("spot halo parameters must be finite and >= 0");

  const double r = 0.5 * spot.diameter_px;
  const double sigma = psf_sigma_px;
  const double level = spot.peak_dn * weight;
  const double disc_flux = level * std::numbers::pi * r * r;
  if (disc_flux <= 0.0) return 0.0;

  // Far outside the image: nothing to draw (also bounds the work for absurd centres).
  const double halo_sigma = spot.halo_sigma_px > 0.0 ? spot.halo_sigma_px : 1.5 * r + 1.0;
  const double halo_flux = spot.halo_fraction * disc_flux;
  const double reach = r + 5.0 * sigma + 1.0;
  Window win = window_around(spot.u, spot.v, reach, width(), height());
  win.j0 = std::max(win.j0, row_lo), win.j1 = std::min(win.j1, row_hi);

  if (!win.empty()) {
    // Pixel value = level * integral over the disc of B(x', y'), where B is the fraction of a
    // PSF centred at (x', y') that lands in the pixel: the disc convolved with the PSF and
    // integrated over the pixel's area. B separates into an x and a y factor; for each
    // abscissa x' = r sin(theta) the y integral over the chord |y'| <= r cos(theta) is closed
    // form (via Psi = integral of Phi), and theta is integrated by the midpoint rule, which is
    // accurate because the integrand is smooth in theta.
    const int k_count =
        std::clamp(static_cast<int>(std::ceil(2.0 * std::numbers::pi * r / sigma)) + 6, 8, 2048);
    const double dtheta = std::numbers::pi / k_count;
    const int cols = win.i1 - win.i0 + 1;
    const int rows = win.j1 - win.j0 + 1;
    std::vector<double> bx(static_cast<std::size_t>(cols) * k_count);
    std::vector<double> jy(static_cast<std::size_t>(rows) * k_count);
    std::vector<double> edge_cdf(static_cast<std::size_t>(cols + 1));
    std::vector<double> edge_psi(static_cast<std::size_t>(rows + 1) * 2);
    const NormalTables& nt = NormalTables::get();
    for (int k = 0; k < k_count; ++k) {
      const double theta = -0.5 * std::numbers::pi + (k + 0.5) * dtheta;
      const double xk = r * std::sin(theta);
      const double half_chord = r * std::cos(theta);
      const double wk = half_chord * dtheta;  // dx' = r cos(theta) dtheta
      for (int e = 0; e <= cols; ++e)
        edge_cdf[static_cast<std::size_t>(e)] = nt.cdf((win.i0 + e - 0.5 - spot.u - xk) / sigma);
      for (int c = 0; c < cols; ++c)
        bx[static_cast<std::size_t>(c) * k_count + k] =
            wk *
            (edge_cdf[static_cast<std::size_t>(c + 1)] - edge_cdf[static_cast<std::size_t>(c)]);
      for (int e = 0; e <= rows; ++e) {
        const double edge = win.j0 + e - 0.5 - spot.v;
        edge_psi[2 * static_cast<std::size_t>(e)] = nt.cdf_integral((edge + half_chord) / sigma);
        edge_psi[2 * static_cast<std::size_t>(e) + 1] =
            nt.cdf_integral((edge - half_chord) / sigma);
      }
      for (int rr = 0; rr < rows; ++rr) {
        const std::size_t a = 2 * static_cast<std::size_t>(rr);
        const std::size_t b = a + 2;
        jy[static_cast<std::size_t>(rr) * k_count + k] =
            sigma * (edge_psi[b] - edge_psi[b + 1] - edge_psi[a] + edge_psi[a + 1]);
      }
    }
    for (int rr = 0; rr < rows; ++rr) {
      float* out = signal_.ptr<float>(win.j0 + rr) + win.i0;
      const double* jrow = &jy[static_cast<std::size_t>(rr) * k_count];
      for (int c = 0; c < cols; ++c) {
        const double* brow = &bx[static_cast<std::size_t>(c) * k_count];
        double sum = 0.0;
        for (int k = 0; k < k_count; ++k) sum += brow[k] * jrow[k];
        out[c] += static_cast<float>(level * sum);
      }
    }
  }

  if (halo_flux > 0.0) {
    const double halo_reach = 3.5 * halo_sigma + 1.0;
    Window hw = window_around(spot.u, spot.v, halo_reach, width(), height());
    hw.j0 = std::max(hw.j0, row_lo), hw.j1 = std::min(hw.j1, row_hi);
    if (!hw.empty()) {
      std::vector<double> wx, wy;
      gaussian_pixel_weights(spot.u, halo_sigma, hw.i0, hw.i1, wx);
      gaussian_pixel_weights(spot.v, halo_sigma, hw.j0, hw.j1, wy);
      const long cu = std::lround(std::clamp(spot.u, -1e6, 1e6));
      const long cv = std::lround(std::clamp(spot.v, -1e6, 1e6));
      for (int j = hw.j0; j <= hw.j1; ++j) {
        float* out = signal_.ptr<float>(j);
        const double fy = halo_flux * wy[static_cast<std::size_t>(j - hw.j0)];
        for (int i = hw.i0; i <= hw.i1; ++i) {
          double value = fy * wx[static_cast<std::size_t>(i - hw.i0)];
          if (spot.halo_grain > 0.0)
            value *= std::max(
                0.0, 1.0 + spot.halo_grain * grain_value(spot.halo_grain_seed, i - cu, j - cv));
          out[i] += static_cast<float>(value);
        }
      }
    }
  }
  return disc_flux + halo_flux;
}

}  // namespace vg::synth::detail
