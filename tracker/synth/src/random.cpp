#include "random.hpp"

#include <array>
#include <vector>

namespace vg::synth::detail {

Random::Random(std::uint64_t seed) {
  std::uint64_t state = seed;
  for (auto& word : s_) word = splitmix64(state);
}

double Random::poisson(double mean) {
  if (mean <= 0.0) return 0.0;
  if (mean >= 30.0) {
    const double x = mean + std::sqrt(mean) * static_cast<double>(normal());
    return x < 0.0 ? 0.0 : std::round(x);
  }
  const double limit = std::exp(-mean);
  double product = uniform();
  double count = 0.0;
  while (product > limit) {
    product *= uniform();
    count += 1.0;
  }
  return count;
}

const float* Random::normal_table() {
  // Quantiles of the standard normal at p = (i + 0.5) / 65536, by Newton's method on Phi,
  // warm-started from the previous quantile (Phi is concave for z > 0, so iterates approach
  // each root from below); the lower half by symmetry.
  static const std::vector<float> table = [] {
    constexpr int kSize = 65536;
    std::vector<float> t(kSize);
    double z = 0.0;
    for (int i = kSize / 2; i < kSize; ++i) {
      const double p = (i + 0.5) / kSize;
      for (int iter = 0; iter < 100; ++iter) {
        const double step = (normal_cdf(z) - p) / normal_pdf(z);
        z -= step;
        if (std::abs(step) < 1e-13) break;
      }
      t[static_cast<std::size_t>(i)] = static_cast<float>(z);
      t[static_cast<std::size_t>(kSize - 1 - i)] = static_cast<float>(-z);
    }
    return t;
  }();
  return table.data();
}

}  // namespace vg::synth::detail
