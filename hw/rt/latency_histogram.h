#pragma once

#include <array>
#include <atomic>
#include <cstdint>

// A fixed histogram of durations that one thread records into and any thread reads, lock-free
// and allocation-free (the control thread records every cycle; the console and the recorder
// read percentiles whenever they like). Bins: 0.25 us wide up to 512 us, then 50 us wide up to
// about 100 ms, then one overflow bin; the maximum is kept exactly.
namespace needlesteer {

class LatencyHistogram {
  public:
    static constexpr int kFineBins = 2048;
    static constexpr std::int64_t kFineWidthNs = 250;
    static constexpr int kCoarseBins = 2048;
    static constexpr std::int64_t kCoarseWidthNs = 50000;
    static constexpr int kBins = kFineBins + kCoarseBins + 1;

    // Writer side (one thread).
    void record(std::int64_t ns) noexcept;
    void clear() noexcept;

    // Reader side (any thread): the value below which `fraction` of the samples lie, as the
    // upper edge of its bin (0 when empty).
    std::int64_t percentileNs(double fraction) const noexcept;
    std::int64_t maxNs() const noexcept { return max_ns_.load(std::memory_order_relaxed); }
    std::uint64_t count() const noexcept { return count_.load(std::memory_order_relaxed); }

  private:
    static int binOf(std::int64_t ns) noexcept;
    static std::int64_t upperEdgeNs(int bin) noexcept;

    std::array<std::atomic<std::uint32_t>, kBins> bins_{};
    std::atomic<std::uint64_t> count_{0};
    std::atomic<std::int64_t> max_ns_{0};
};

}  // namespace needlesteer
