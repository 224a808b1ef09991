#include "sensor_noise.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "random.hpp"

namespace vg::synth::detail {

namespace {

// Above this signal a pixel is white whatever the noise (the sensor model's bounds keep the
// noise far below it), so levels are capped there to keep the noise model's sums small.
constexpr float kSaturatedDn = 8192.0f;

float capped(float signal) { return std::clamp(signal, 0.0f, kSaturatedDn); }

// Exact Poisson deviates for small means. Every pixel's level is at least the frame's lowest
// level (the ambient floor), and a Poisson of mean a + b is the sum of independent Poissons of
// means a and b: the floor's count comes from a tabulated CDF by inversion (a guide table keeps
// the search short) and only the small excess is drawn by the multiplication method.
class SmallPoisson {
 public:
  explicit SmallPoisson(double floor_mean) : floor_(floor_mean > 0.0 ? floor_mean : 0.0) {
    if (floor_ <= 0.0) return;
    const int k_max = static_cast<int>(floor_ + 12.0 * std::sqrt(floor_) + 12.0);
    double p = std::exp(-floor_), sum = 0.0;
    for (int k = 0; k <= k_max; ++k) {
      sum += p;
      cdf_.push_back(sum);
      p *= floor_ / (k + 1);
    }
    cdf_.back() = 2.0;  // the far tail goes to the last entry
    std::size_t k = 0;
    for (std::size_t g = 0; g < kGuide; ++g) {
      while (cdf_[k] <= static_cast<double>(g) / kGuide) ++k;
      guide_[g] = static_cast<std::uint32_t>(k);
    }
  }

  double sample(double mean, Random& rng) const {
    if (floor_ <= 0.0 || mean < floor_) return rng.poisson(mean);
    const double u = rng.uniform();
    std::size_t k = guide_[static_cast<std::size_t>(u * kGuide)];
    while (cdf_[k] <= u) ++k;
    return static_cast<double>(k) + rng.poisson(mean - floor_);
  }

 private:
  static constexpr std::size_t kGuide = 256;
  double floor_;
  std::array<std::uint32_t, kGuide> guide_{};
  std::vector<double> cdf_;
};

// The exact distribution of the 8-bit output of a pixel at one signal level: Poisson electrons,
// gaussian read noise, black level, rounding and clipping. Sampling it takes one uniform
// deviate, so the large uniform areas of a frame (background, screen) cost little.
class LevelSampler {
 public:
  LevelSampler(float level, const SensorModel& sensor) : level_(level) {
    std::array<double, 256> p{};
    const double epd = sensor.electrons_per_dn;
    const double sigma = sensor.read_noise_dn;
    const NormalTables& nt = NormalTables::get();
    auto add = [&](double mean_dn, double weight) {
      const double mu = mean_dn + sensor.black_level_dn;
      if (sigma <= 0.0) {
        const double k = std::clamp(std::floor(std::clamp(mu, 0.0, 255.0) + 0.5), 0.0, 255.0);
        p[static_cast<std::size_t>(k)] += weight;
        return;
      }
      // Beyond 9 sigma the mass is negligible; a level far outside 0..255 puts it all at the end.
      const int k0 = static_cast<int>(std::clamp(mu - 9.0 * sigma, 0.0, 255.0));
      const int k1 = static_cast<int>(std::clamp(mu + 9.0 * sigma + 1.0, 0.0, 255.0));
      for (int k = k0; k <= k1; ++k) {
        const double lo = k == 0 ? 0.0 : nt.cdf((k - 0.5 - mu) / sigma);
        const double hi = k == 255 ? 1.0 : nt.cdf((k + 0.5 - mu) / sigma);
        p[static_cast<std::size_t>(k)] += weight * (hi - lo);
      }
    };
    const double lambda = static_cast<double>(level) * epd;
    if (epd <= 0.0 || lambda <= 0.0) {
      add(level, 1.0);
    } else {
      const double spread = 12.0 * std::sqrt(lambda) + 12.0;
      const int n0 = std::max(0, static_cast<int>(lambda - spread));
      const int n1 = static_cast<int>(lambda + spread);
      for (int n = n0; n <= n1; ++n)
        add(n / epd, std::exp(n * std::log(lambda) - lambda - std::lgamma(n + 1.0)));
    }
    double sum = 0.0;
    for (std::size_t k = 0; k < 256; ++k) cdf_[k] = (sum += p[k]);
    for (auto& c : cdf_) c /= sum;
    cdf_[255] = 2.0;
    std::size_t k = 0;
    for (std::size_t g = 0; g < kGuide; ++g) {
      while (cdf_[k] <= static_cast<double>(g) / kGuide) ++k;
      guide_[g] = static_cast<std::uint16_t>(k);
      // A bucket that lies inside one output value's CDF interval needs no further draw.
      if (cdf_[k] >= static_cast<double>(g + 1) / kGuide) guide_[g] |= kPure;
    }
  }

  float level() const { return level_; }

  // Samples out[i] for the leading run of pixels whose signal is this level; returns its length.
  // Works on a local copy of the generator so its state stays in registers.
  int sample_run(const float* in, std::uint8_t* out, int n, Random& rng) const {
    Random r = rng;
    int i = 0;
    for (; i < n && capped(in[i]) == level_; ++i) out[i] = sample(r);
    rng = r;
    return i;
  }

  // Exact inversion: a 12-bit bucket of u decides the value unless the bucket straddles a CDF
  // step, in which case the position inside the bucket is drawn too.
  std::uint8_t sample(Random& rng) const {
    const std::uint16_t g = rng.bits16() >> 4;
    const std::uint16_t entry = guide_[g];
    if ((entry & kPure) != 0) return static_cast<std::uint8_t>(entry);
    const double u = (g + rng.uniform()) / kGuide;
    std::size_t k = entry;
    while (cdf_[k] <= u) ++k;
    return static_cast<std::uint8_t>(k);
  }

 private:
  static constexpr std::size_t kGuide = 4096;
  static constexpr std::uint16_t kPure = 0x8000;
  float level_;
  std::array<double, 256> cdf_{};
  std::array<std::uint16_t, kGuide> guide_{};
};

// The levels sampled through a LevelSampler in one frame: a level becomes one when it fills
// kRun consecutive pixels. Which pixels take the fast path depends only on the frame itself, so
// a seed gives the same bytes whatever was rendered before; the samplers themselves (pure
// functions of level and sensor) are kept across frames.
class LevelSamplers {
 public:
  explicit LevelSamplers(const SensorModel& sensor) : sensor_(sensor) {
    auto& store = shared_store();
    if (store.epd != sensor.electrons_per_dn || store.read != sensor.read_noise_dn ||
        store.black != sensor.black_level_dn) {
      store = Store{sensor.electrons_per_dn, sensor.read_noise_dn, sensor.black_level_dn, {}};
    }
  }

  const LevelSampler* find(float s) {
    if (current_ != nullptr && s == current_->level()) return current_;
    for (const LevelSampler* a : active_)
      if (a->level() == s) return current_ = a;
    if (s == run_level_) {
      if (++run_ == kRun && active_.size() < kMaxActive) return current_ = activate(s);
    } else {
      run_level_ = s;
      run_ = 1;
    }
    return nullptr;
  }

 private:
  struct Store {
    double epd{-1}, read{-1}, black{-1};
    std::vector<std::unique_ptr<LevelSampler>> samplers;
  };
  static Store& shared_store() {
    thread_local Store store;
    return store;
  }

  const LevelSampler* activate(float s) {
    auto& store = shared_store();
    const LevelSampler* found = nullptr;
    for (const auto& p : store.samplers)
      if (p->level() == s) found = p.get();
    if (found == nullptr) {
      if (store.samplers.size() >= kMaxStored) store.samplers.erase(store.samplers.begin());
      store.samplers.push_back(std::make_unique<LevelSampler>(s, sensor_));
      found = store.samplers.back().get();
    }
    active_.push_back(found);
    return found;
  }

  static constexpr int kRun = 32;
  static constexpr std::size_t kMaxActive = 8;
  static constexpr std::size_t kMaxStored = 32;
  const SensorModel& sensor_;
  std::vector<const LevelSampler*> active_;
  const LevelSampler* current_{nullptr};
  float run_level_{-1.0f};
  int run_{0};
};

}  // namespace

SensorModel at_gain(const SensorModel& sensor) {
  SensorModel s = sensor;
  s.electrons_per_dn = sensor.electrons_per_dn / sensor.analog_gain;
  s.read_noise_dn = sensor.read_noise_dn * sensor.analog_gain;
  s.analog_gain = 1.0;
  return s;
}

void apply_sensor(cv::Mat& signal, const SensorModel& nominal, std::uint64_t seed, cv::Mat& out) {
  CV_Assert(signal.type() == CV_32FC1);
  if (nominal.analog_gain != 1.0) signal *= nominal.analog_gain;
  const SensorModel sensor = at_gain(nominal);
  out.create(signal.size(), CV_8UC1);
  const float black = static_cast<float>(sensor.black_level_dn);
  if (!sensor.noise) {
    signal.convertTo(out, CV_8U, 1.0, sensor.black_level_dn);  // rounds, saturates at 0 and 255
    return;
  }
  Random rng(seed);
  double floor_dn = 0.0;
  cv::minMaxLoc(signal, &floor_dn, nullptr);
  const double floor_electrons = std::max(0.0, floor_dn) * sensor.electrons_per_dn;
  const SmallPoisson small_poisson(floor_electrons < 30.0 ? floor_electrons : 0.0);
  LevelSamplers levels(sensor);
  const double epd = sensor.electrons_per_dn;
  const float read_var = static_cast<float>(sensor.read_noise_dn * sensor.read_noise_dn);
  const float read_sigma = static_cast<float>(sensor.read_noise_dn);
  const float inv_epd = epd > 0.0 ? static_cast<float>(1.0 / epd) : 0.0f;
  // Above this many electrons the Poisson is replaced by a gaussian of the same variance,
  // merged with the read noise into one deviate.
  const float gaussian_from_dn = epd > 0.0 ? static_cast<float>(30.0 / epd) : 0.0f;
  for (int j = 0; j < signal.rows; ++j) {
    const float* in = signal.ptr<float>(j);
    auto* o = out.ptr<std::uint8_t>(j);
    for (int i = 0; i < signal.cols; ++i) {
      const float s = capped(in[i]);
      if (const LevelSampler* fast = levels.find(s)) {
        i += fast->sample_run(in + i, o + i, signal.cols - i, rng) - 1;
        continue;
      }
      float x;
      if (epd <= 0.0 || s == 0.0f) {
        x = s + read_sigma * rng.normal();
      } else if (s >= gaussian_from_dn) {
        x = s + std::sqrt(s * inv_epd + read_var) * rng.normal();
      } else {
        x = static_cast<float>(small_poisson.sample(s * epd, rng)) * inv_epd +
            read_sigma * rng.normal();
      }
      o[i] = static_cast<std::uint8_t>(std::clamp(x + black, 0.0f, 255.0f) + 0.5f);
    }
  }
}

}  // namespace vg::synth::detail
