#include "core/common/telemetry_history.h"

#include <algorithm>
#include <cmath>

namespace needlesteer {

TelemetryHistory::TelemetryHistory(std::size_t capacity)
    : capacity_(std::max<std::size_t>(capacity, 2)), slots_(new Slot[capacity_]) {}

bool TelemetryHistory::record(const TelemetryPoint& p) {
    if (!std::isfinite(p.t_s) || !std::isfinite(p.depth_mm) || !std::isfinite(p.duty_cycle) ||
        p.t_s < newest_t_) {
        return false;
    }
    const std::uint64_t k = count_.load(std::memory_order_relaxed);
    Slot& slot = slots_[k % capacity_];
    // The seqlock without fences (which ThreadSanitizer does not model): each field is stored
    // with release, so a reader that acquires a new field value also sees the odd sequence
    // stored before it, and its re-check of the sequence fails.
    slot.sequence.store(2 * k + 1, std::memory_order_relaxed);  // odd: being written
    slot.t_s.store(p.t_s, std::memory_order_release);
    slot.depth_mm.store(p.depth_mm, std::memory_order_release);
    slot.duty_cycle.store(p.duty_cycle, std::memory_order_release);
    slot.direction.store(p.direction, std::memory_order_release);
    slot.sequence.store(2 * (k + 1), std::memory_order_release);
    count_.store(k + 1, std::memory_order_release);
    newest_t_ = p.t_s;
    return true;
}

std::optional<TelemetryPoint> TelemetryHistory::read(std::uint64_t k) const {
    const Slot& slot = slots_[k % capacity_];
    const std::uint64_t before = slot.sequence.load(std::memory_order_acquire);
    if (before != 2 * (k + 1)) {
        return std::nullopt;
    }
    TelemetryPoint p;
    // Acquire loads: the sequence's re-check below cannot be read before them.
    p.t_s = slot.t_s.load(std::memory_order_acquire);
    p.depth_mm = slot.depth_mm.load(std::memory_order_acquire);
    p.duty_cycle = slot.duty_cycle.load(std::memory_order_acquire);
    p.direction = slot.direction.load(std::memory_order_acquire);
    if (slot.sequence.load(std::memory_order_relaxed) != before) {
        return std::nullopt;  // overwritten while read
    }
    return p;
}

std::size_t TelemetryHistory::size() const {
    return static_cast<std::size_t>(
        std::min<std::uint64_t>(count_.load(std::memory_order_acquire), capacity_));
}

std::optional<TelemetryPoint> TelemetryHistory::newest() const {
    const std::uint64_t n = count_.load(std::memory_order_acquire);
    return n == 0 ? std::nullopt : read(n - 1);
}

std::optional<TelemetryPoint> TelemetryHistory::at(double t_s) const {
    const std::uint64_t n = count_.load(std::memory_order_acquire);
    if (n == 0 || !std::isfinite(t_s)) {
        return std::nullopt;
    }
    // The oldest slot may be overwritten while we search: keep one slot of margin.
    std::uint64_t lo = n > capacity_ ? n - capacity_ + 1 : 0;
    std::uint64_t hi = n - 1;
    const std::optional<TelemetryPoint> last = read(hi);
    const std::optional<TelemetryPoint> first = read(lo);
    if (!last || !first) {
        return std::nullopt;
    }
    if (t_s >= last->t_s) {
        return last;
    }
    if (t_s < first->t_s) {
        return std::nullopt;
    }
    // Binary search for the last sample not after t: times never decrease.
    while (hi - lo > 1) {
        const std::uint64_t mid = lo + (hi - lo) / 2;
        const std::optional<TelemetryPoint> m = read(mid);
        if (!m) {
            return std::nullopt;
        }
        (m->t_s <= t_s ? lo : hi) = mid;
    }
    const std::optional<TelemetryPoint> a = read(lo);
    const std::optional<TelemetryPoint> b = read(hi);
    if (!a || !b) {
        return std::nullopt;
    }
    TelemetryPoint p = *a;
    const double span = b->t_s - a->t_s;
    if (span > 0.0) {
        const double f = std::clamp((t_s - a->t_s) / span, 0.0, 1.0);
        p.depth_mm = a->depth_mm + f * (b->depth_mm - a->depth_mm);
    }
    p.t_s = t_s;
    return p;
}

}  // namespace needlesteer
