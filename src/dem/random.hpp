#pragma once
// A small seeded random generator (SplitMix64, Steele, Lea & Flood 2014) with its own
// uniform mapping, so a seed gives the same bed on every platform and standard library
// (std::uniform_real_distribution is not specified bit-for-bit).
#include <cstdint>

namespace hgmf::dem {

class Random {
 public:
  explicit Random(const std::uint64_t seed) noexcept : state_(seed) {}

  [[nodiscard]] std::uint64_t next() noexcept {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31U);
  }
  /// Uniform in [0, 1) with 53 random bits.
  [[nodiscard]] double uniform() noexcept { return static_cast<double>(next() >> 11U) * 0x1.0p-53; }
  [[nodiscard]] double uniform(const double low, const double high) noexcept {
    return low + (high - low) * uniform();
  }

 private:
  std::uint64_t state_;
};

}  // namespace hgmf::dem
