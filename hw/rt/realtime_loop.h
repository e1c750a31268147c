#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>

#include "hw/rt/latency_histogram.h"
#include "hw/rt/loop_clock.h"

// The real-time loop runner (docs/architecture.md, "Threads"): a dedicated std::thread that wakes
// on absolute deadlines (clock_nanosleep TIMER_ABSTIME) at a fixed rate, default 1 kHz, and runs
// one task cycle per wake-up. SCHED_FIFO and mlockall when the system permits them, one clear
// warning when it does not. Nothing in the cycle allocates or locks; statistics are atomics
// any thread may read.
//
// Late wake-ups are normal on a non-real-time kernel (on the project's virtual machines ~4% of
// 1 kHz cycles wake more than 1 ms late, some tens of ms). The loop stays correct: the task gets
// the measured dt since the previous wake-up, missed deadlines are skipped and counted as
// overruns, never run as a burst of catch-up cycles, and a wake-up later than
// `late_wakeup_limit_s` is flagged to the task, which must stop the motion.
namespace needlesteer {

struct CycleTiming {
    std::uint64_t index = 0;
    double t_s = 0.0;              // wake-up time since the loop started
    double dt_s = 0.0;             // measured since the previous wake-up (the period at first)
    double wake_latency_s = 0.0;   // how late after its deadline this cycle woke
    bool late = false;             // wake_latency_s above the limit: stop the motion
    double previous_work_s = 0.0;  // the previous cycle's own work time
    // The loop's own work outlasted its period more than work_overrun_limit times within
    // work_overrun_window_s: the computer cannot keep the rate; stop the motion. Sticky.
    bool overrunning = false;
};

// What the loop runs. cycle() must not block, allocate or lock.
class RealtimeTask {
  public:
    virtual ~RealtimeTask() = default;
    virtual void cycle(const CycleTiming& timing) noexcept = 0;
};

struct LoopOptions {
    double rate_hz = 1000.0;
    double late_wakeup_limit_s = 0.05;
    // A cycle whose own work takes longer than the period is a work overrun (a late wake-up
    // is the scheduler's, counted apart); more than `work_overrun_limit` (1 to 63; 50 by default,
    // 5% of the cycles at 1 kHz: preemption inflates a work time now and then on a loaded machine)
    // of them within `work_overrun_window_s` flags the task (CycleTiming::overrunning).
    int work_overrun_limit = 50;
    double work_overrun_window_s = 1.0;
    bool realtime_priority = true;  // SCHED_FIFO at `priority`
    int priority = 80;
    bool lock_memory = true;  // mlockall(MCL_CURRENT | MCL_FUTURE)
    const char* thread_name = "ns-control";
    // Receives the one warning when real-time scheduling or memory locking is refused
    // (default: standard error).
    std::function<void(const std::string&)> warn;
};

// A consistent-enough snapshot of the loop statistics (each figure is read atomically).
struct LoopStatistics {
    std::uint64_t cycles = 0;
    std::uint64_t overruns = 0;       // deadlines skipped because a cycle ended after them
    std::uint64_t late_wakeups = 0;   // wake-ups beyond late_wakeup_limit_s
    std::uint64_t work_overruns = 0;  // cycles whose own work outlasted the period
    double period_mean_s = 0.0;
    double jitter_p50_s = 0.0, jitter_p99_s = 0.0, jitter_max_s = 0.0;  // |dt - period|
    double wake_latency_p50_s = 0.0, wake_latency_p99_s = 0.0, wake_latency_max_s = 0.0;
    double work_p50_s = 0.0, work_p99_s = 0.0, work_max_s = 0.0;
};

class RealtimeLoop {
  public:
    // `clock` defaults to MonotonicClock; both it and `task` must outlive the loop.
    RealtimeLoop(RealtimeTask& task, const LoopOptions& options, LoopClock* clock = nullptr);
    ~RealtimeLoop();
    RealtimeLoop(const RealtimeLoop&) = delete;
    RealtimeLoop& operator=(const RealtimeLoop&) = delete;

    // Starts the thread; false if it is already running.
    bool start();
    // Asks the thread to stop after its current cycle and joins it.
    void stop();
    bool running() const { return running_.load(std::memory_order_acquire); }

    // Runs `cycles` cycles on the calling thread (no thread, no priority change): how tests and
    // the simulation drive the loop with an injected clock.
    void runCycles(std::uint64_t cycles);

    LoopStatistics statistics() const;
    void resetStatistics();
    // The warning given at start (empty when SCHED_FIFO and mlockall were both granted).
    const std::string& realtimeWarning() const { return warning_; }
    double periodS() const { return static_cast<double>(period_ns_) * 1e-9; }

  private:
    void runOne();
    void threadMain();
    std::string applyRealtimeSettings();

    RealtimeTask& task_;
    LoopOptions options_;
    MonotonicClock monotonic_;
    LoopClock& clock_;
    std::int64_t period_ns_ = 1000000;
    std::int64_t late_limit_ns_ = 50000000;

    // Loop state, touched only by the thread that runs the cycles.
    bool started_ = false;
    std::int64_t start_ns_ = 0;
    std::int64_t next_deadline_ns_ = 0;
    std::int64_t last_wake_ns_ = 0;
    std::int64_t last_work_ns_ = 0;
    std::uint64_t index_ = 0;
    // When the latest work overruns ended (a ring of work_overrun_limit), for the policy.
    static constexpr std::size_t kMaxOverrunLimit = 63;
    std::array<std::int64_t, kMaxOverrunLimit> overrun_end_ns_{};
    std::size_t overrun_limit_ = 50;
    std::size_t overrun_head_ = 0;
    std::size_t overrun_count_ = 0;
    std::int64_t overrun_window_ns_ = 1000000000;
    bool overrunning_ = false;

    std::thread thread_;
    std::atomic<bool> stop_requested_{false};
    std::atomic<bool> running_{false};
    std::string warning_;

    std::atomic<std::uint64_t> cycles_{0};
    std::atomic<std::uint64_t> overruns_{0};
    std::atomic<std::uint64_t> late_wakeups_{0};
    std::atomic<std::uint64_t> work_overruns_{0};
    std::atomic<std::int64_t> period_sum_ns_{0};
    LatencyHistogram jitter_;
    LatencyHistogram wake_latency_;
    LatencyHistogram work_;
};

}  // namespace needlesteer
