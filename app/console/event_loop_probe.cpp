#include "app/console/event_loop_probe.h"

#include <algorithm>
#include <vector>

namespace needlesteer::console {

EventLoopProbe::EventLoopProbe(QObject* parent) : QObject(parent) {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(kIntervalMs);
    connect(&timer_, &QTimer::timeout, this, &EventLoopProbe::onTick);
    clock_.start();
    last_ns_ = clock_.nsecsElapsed();
    timer_.start();
}

void EventLoopProbe::onTick() {
    const qint64 now = clock_.nsecsElapsed();
    const double late = static_cast<double>(now - last_ns_) * 1e-6 - kIntervalMs;
    last_ns_ = now;
    lateness_ms_[static_cast<std::size_t>(next_)] = std::max(0.0, late);
    next_ = (next_ + 1) % static_cast<int>(lateness_ms_.size());
    filled_ = std::min(filled_ + 1, static_cast<int>(lateness_ms_.size()));
}

double EventLoopProbe::latencyP99Ms() const {
    if (filled_ == 0) {
        return 0.0;
    }
    std::vector<double> v(lateness_ms_.begin(), lateness_ms_.begin() + filled_);
    const auto k = static_cast<std::size_t>(0.99 * static_cast<double>(v.size() - 1) + 0.5);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

double EventLoopProbe::latencyMaxMs() const {
    return filled_ == 0 ? 0.0
                        : *std::max_element(lateness_ms_.begin(), lateness_ms_.begin() + filled_);
}

}  // namespace needlesteer::console
