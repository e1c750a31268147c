#pragma once

#include <cstdint>
#include <random>

namespace needlesteer {

// Seeded uniform numbers that are the same on every platform: std::mt19937_64's sequence is
// fixed by the standard, and the conversion to [0, 1) below is too (unlike
// std::uniform_real_distribution, whose algorithm each library chooses).
class RandomSource {
  public:
    explicit RandomSource(std::uint64_t seed) : engine_(seed) {}

    // 53 random bits scaled into [0, 1).
    double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

  private:
    std::mt19937_64 engine_;
};

}  // namespace needlesteer
