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

NormalTables::NormalTables() {
  for (int i = 0; i < kSize; ++i) {
    const double z = -kRange + static_cast<double>(i) / kPerUnit;
    cdf_[i] = normal_cdf(z);
    pdf_[i] = normal_pdf(z);
    psi_[i] = normal_cdf_integral(z);
  }
}

const NormalTables& NormalTables::get() {
  static const NormalTables tables;
  return tables;
}

double NormalTables::interpolate(double z, const double* f, const double* df, bool psi) const {
  if (z <= -kRange) return 0.0;
  if (z >= kRange) return psi ? z : 1.0;
  const double x = (z + kRange) * kPerUnit;
  int i = static_cast<int>(x);
  if (i >= kSize - 1) i = kSize - 2;
  const double t = x - i;
  constexpr double h = 1.0 / kPerUnit;
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t;
  const double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  return h00 * f[i] + h10 * h * df[i] + h01 * f[i + 1] + h11 * h * df[i + 1];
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
