#pragma once
// Internal: a small, fast, portable random source, so a seed gives identical bytes on every
// platform and standard library (std:: distributions are implementation-defined).
#include <cmath>
#include <cstdint>

namespace vg::synth::detail {

inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Seed of one frame (or sub-stream) derived from a scene seed, so frames can be rendered
// independently and in any order.
inline std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t s = seed ^ (stream * 0xD1B54A32D192ED03ULL);
  return splitmix64(s);
}

// xoshiro256** (Blackman & Vigna), with gaussian deviates from a 65536-entry inverse-CDF table
// (tails truncated at 4.17 sigma) and Poisson deviates for small means.
class Random {
 public:
  explicit Random(std::uint64_t seed);

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // 16 uniform random bits (a quarter of one 64-bit draw).
  std::uint16_t bits16() {
    if (left_ == 0) {
      bits_ = next();
      left_ = 4;
    }
    const auto b = static_cast<std::uint16_t>(bits_);
    bits_ >>= 16;
    --left_;
    return b;
  }

  // Standard normal deviate.
  float normal() { return normal_table()[bits16()]; }

  // Poisson deviate; exact (multiplication method) for mean < 30, gaussian approximation above.
  double poisson(double mean);

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static const float* normal_table();

  std::uint64_t s_[4];
  std::uint64_t bits_{0};
  int left_{0};
};

// Standard normal CDF and its integral, used by the area-integrated spot profile.
inline double normal_cdf(double z) { return 0.5 * std::erfc(-z * 0.7071067811865476); }
inline double normal_pdf(double z) { return 0.3989422804014327 * std::exp(-0.5 * z * z); }
// Psi(z) = integral of normal_cdf from -inf to z = z Phi(z) + phi(z).
inline double normal_cdf_integral(double z) { return z * normal_cdf(z) + normal_pdf(z); }

// Fast Phi and Psi: cubic Hermite interpolation of tables with their exact derivatives
// (Phi' = phi, Psi' = Phi), step 1/64 on [-9, 9]; absolute error below 1e-9.
class NormalTables {
 public:
  static const NormalTables& get();
  double cdf(double z) const { return interpolate(z, cdf_, pdf_, false); }
  double cdf_integral(double z) const { return interpolate(z, psi_, cdf_, true); }

 private:
  NormalTables();
  double interpolate(double z, const double* f, const double* df, bool psi) const;

  static constexpr double kRange = 9.0;
  static constexpr int kPerUnit = 64;
  static constexpr int kSize = static_cast<int>(2 * kRange) * kPerUnit + 1;
  double cdf_[kSize];
  double pdf_[kSize];
  double psi_[kSize];
};

}  // namespace vg::synth::detail
