#include "hw/rt/realtime_loop.h"

#include <algorithm>

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <iostream>

namespace needlesteer {
namespace {

void touchStack() {
    // Fault the first pages of the stack in now, not in the first cycles.
    volatile unsigned char page[64 * 1024];
    for (std::size_t i = 0; i < sizeof(page); i += 4096) {
        page[i] = 0;
    }
}

}  // namespace

RealtimeLoop::RealtimeLoop(RealtimeTask& task, const LoopOptions& options, LoopClock* clock)
    : task_(task), options_(options), clock_(clock != nullptr ? *clock : monotonic_) {
    const double rate =
        options_.rate_hz > 0.0 && std::isfinite(options_.rate_hz) ? options_.rate_hz : 1000.0;
    period_ns_ = static_cast<std::int64_t>(std::llround(1e9 / rate));
    late_limit_ns_ = static_cast<std::int64_t>(std::llround(options_.late_wakeup_limit_s * 1e9));
    overrun_limit_ = static_cast<std::size_t>(
        std::clamp(options_.work_overrun_limit, 1, static_cast<int>(kMaxOverrunLimit)));
    overrun_window_ns_ = static_cast<std::int64_t>(
        std::llround(std::max(0.0, options_.work_overrun_window_s) * 1e9));
}

RealtimeLoop::~RealtimeLoop() {
    stop();
}

void RealtimeLoop::runOne() {
    if (!started_) {
        start_ns_ = clock_.nowNs();
        next_deadline_ns_ = start_ns_ + period_ns_;
        last_wake_ns_ = start_ns_;
        started_ = true;
    }
    clock_.sleepUntilNs(next_deadline_ns_);
    const std::int64_t wake = clock_.nowNs();
    const std::int64_t latency = wake > next_deadline_ns_ ? wake - next_deadline_ns_ : 0;
    const std::int64_t dt = wake - last_wake_ns_;

    CycleTiming timing;
    timing.index = index_++;
    timing.t_s = static_cast<double>(wake - start_ns_) * 1e-9;
    timing.dt_s = static_cast<double>(dt) * 1e-9;
    timing.wake_latency_s = static_cast<double>(latency) * 1e-9;
    timing.late = latency > late_limit_ns_;
    timing.previous_work_s = static_cast<double>(last_work_ns_) * 1e-9;
    timing.overrunning = overrunning_;
    task_.cycle(timing);
    const std::int64_t end = clock_.nowNs();

    last_work_ns_ = end - wake;
    if (last_work_ns_ > period_ns_) {
        // One more than the limit within the window: the oldest of the last `limit` is
        // recent enough.
        if (overrun_count_ == overrun_limit_ &&
            end - overrun_end_ns_[overrun_head_] <= overrun_window_ns_) {
            overrunning_ = true;
        }
        overrun_end_ns_[overrun_head_] = end;
        overrun_head_ = (overrun_head_ + 1) % overrun_limit_;
        overrun_count_ = std::min(overrun_count_ + 1, overrun_limit_);
        work_overruns_.fetch_add(1, std::memory_order_relaxed);
    }
    last_wake_ns_ = wake;
    // The next deadline is the next grid point after this cycle's end: deadlines already
    // passed are skipped (counted), never run back to back.
    next_deadline_ns_ += period_ns_;
    std::uint64_t skipped = 0;
    if (next_deadline_ns_ <= end) {
        const std::int64_t behind = (end - next_deadline_ns_) / period_ns_ + 1;
        next_deadline_ns_ += behind * period_ns_;
        skipped = static_cast<std::uint64_t>(behind);
    }

    cycles_.fetch_add(1, std::memory_order_relaxed);
    overruns_.fetch_add(skipped, std::memory_order_relaxed);
    late_wakeups_.fetch_add(timing.late ? 1 : 0, std::memory_order_relaxed);
    if (timing.index > 0) {
        period_sum_ns_.fetch_add(dt, std::memory_order_relaxed);
        jitter_.record(dt > period_ns_ ? dt - period_ns_ : period_ns_ - dt);
    }
    wake_latency_.record(latency);
    work_.record(last_work_ns_);
}

void RealtimeLoop::runCycles(std::uint64_t cycles) {
    for (std::uint64_t i = 0; i < cycles; ++i) {
        runOne();
    }
}

std::string RealtimeLoop::applyRealtimeSettings() {
    std::string problems;
    if (options_.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
        problems += std::string("mlockall refused (") + std::strerror(errno) + ")";
    }
    if (options_.realtime_priority) {
        sched_param param{};
        param.sched_priority = options_.priority;
        const int rc = pthread_setschedparam(thread_.native_handle(), SCHED_FIFO, &param);
        if (rc != 0) {
            problems += std::string(problems.empty() ? "" : "; ") + "SCHED_FIFO priority " +
                        std::to_string(options_.priority) + " refused (" + std::strerror(rc) + ")";
        }
    }
    if (problems.empty()) {
        return {};
    }
    return "real-time loop: " + problems +
           "; running at normal priority, so wake-ups may be late (grant CAP_SYS_NICE and "
           "CAP_IPC_LOCK or raise RLIMIT_RTPRIO/RLIMIT_MEMLOCK for real-time behaviour)";
}

bool RealtimeLoop::start() {
    if (running_.load(std::memory_order_acquire)) {
        return false;
    }
    stop_requested_.store(false, std::memory_order_release);
    running_.store(true, std::memory_order_release);
    thread_ = std::thread([this] { threadMain(); });
    if (options_.thread_name != nullptr) {
        pthread_setname_np(thread_.native_handle(), options_.thread_name);
    }
    warning_ = applyRealtimeSettings();
    if (!warning_.empty()) {
        if (options_.warn) {
            options_.warn(warning_);
        } else {
            std::cerr << "warning: " << warning_ << '\n';
        }
    }
    return true;
}

void RealtimeLoop::threadMain() {
    touchStack();
    while (!stop_requested_.load(std::memory_order_acquire)) {
        runOne();
    }
    running_.store(false, std::memory_order_release);
}

void RealtimeLoop::stop() {
    stop_requested_.store(true, std::memory_order_release);
    // The cycle never blocks, so the thread ends within one period.
    if (thread_.joinable()) {
        thread_.join();
    }
}

LoopStatistics RealtimeLoop::statistics() const {
    LoopStatistics s;
    s.cycles = cycles_.load(std::memory_order_relaxed);
    s.overruns = overruns_.load(std::memory_order_relaxed);
    s.late_wakeups = late_wakeups_.load(std::memory_order_relaxed);
    s.work_overruns = work_overruns_.load(std::memory_order_relaxed);
    const std::uint64_t periods = jitter_.count();
    s.period_mean_s = periods > 0
                          ? static_cast<double>(period_sum_ns_.load(std::memory_order_relaxed)) *
                                1e-9 / static_cast<double>(periods)
                          : 0.0;
    s.jitter_p50_s = static_cast<double>(jitter_.percentileNs(0.50)) * 1e-9;
    s.jitter_p99_s = static_cast<double>(jitter_.percentileNs(0.99)) * 1e-9;
    s.jitter_max_s = static_cast<double>(jitter_.maxNs()) * 1e-9;
    s.wake_latency_p50_s = static_cast<double>(wake_latency_.percentileNs(0.50)) * 1e-9;
    s.wake_latency_p99_s = static_cast<double>(wake_latency_.percentileNs(0.99)) * 1e-9;
    s.wake_latency_max_s = static_cast<double>(wake_latency_.maxNs()) * 1e-9;
    s.work_p50_s = static_cast<double>(work_.percentileNs(0.50)) * 1e-9;
    s.work_p99_s = static_cast<double>(work_.percentileNs(0.99)) * 1e-9;
    s.work_max_s = static_cast<double>(work_.maxNs()) * 1e-9;
    return s;
}

void RealtimeLoop::resetStatistics() {
    cycles_.store(0, std::memory_order_relaxed);
    overruns_.store(0, std::memory_order_relaxed);
    late_wakeups_.store(0, std::memory_order_relaxed);
    work_overruns_.store(0, std::memory_order_relaxed);
    period_sum_ns_.store(0, std::memory_order_relaxed);
    jitter_.clear();
    wake_latency_.clear();
    work_.clear();
}

}  // namespace needlesteer
