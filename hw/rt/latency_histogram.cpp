#include "hw/rt/latency_histogram.h"

#include <algorithm>
#include <cmath>

namespace needlesteer {

int LatencyHistogram::binOf(std::int64_t ns) noexcept {
    if (ns < 0) {
        ns = 0;
    }
    if (ns < kFineBins * kFineWidthNs) {
        return static_cast<int>(ns / kFineWidthNs);
    }
    const std::int64_t coarse = (ns - kFineBins * kFineWidthNs) / kCoarseWidthNs;
    return coarse < kCoarseBins ? kFineBins + static_cast<int>(coarse) : kBins - 1;
}

std::int64_t LatencyHistogram::upperEdgeNs(int bin) noexcept {
    if (bin < kFineBins) {
        return (bin + 1) * kFineWidthNs;
    }
    return kFineBins * kFineWidthNs + (bin - kFineBins + 1) * kCoarseWidthNs;
}

void LatencyHistogram::record(std::int64_t ns) noexcept {
    // One writer: a relaxed load and store is an increment no reader can tear.
    auto& bin = bins_[static_cast<std::size_t>(binOf(ns))];
    bin.store(bin.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    count_.store(count_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    if (ns > max_ns_.load(std::memory_order_relaxed)) {
        max_ns_.store(ns, std::memory_order_relaxed);
    }
}

void LatencyHistogram::clear() noexcept {
    for (auto& b : bins_) {
        b.store(0, std::memory_order_relaxed);
    }
    count_.store(0, std::memory_order_relaxed);
    max_ns_.store(0, std::memory_order_relaxed);
}

std::int64_t LatencyHistogram::percentileNs(double fraction) const noexcept {
    std::uint64_t total = 0;
    for (const auto& b : bins_) {
        total += b.load(std::memory_order_relaxed);
    }
    if (total == 0) {
        return 0;
    }
    const double wanted = std::clamp(fraction, 0.0, 1.0) * static_cast<double>(total);
    const auto rank = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(wanted)));
    std::uint64_t seen = 0;
    for (int i = 0; i < kBins; ++i) {
        seen += bins_[static_cast<std::size_t>(i)].load(std::memory_order_relaxed);
        if (seen >= rank) {
            return i == kBins - 1 ? maxNs() : std::min(upperEdgeNs(i), maxNs());
        }
    }
    return maxNs();
}

}  // namespace needlesteer
