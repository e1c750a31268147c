#include "hw/rt/realtime_loop.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>

namespace needlesteer {
namespace {

// A clock the test drives: sleeping jumps to the deadline plus a late-wake-up the test
// scripted for that wake-up; the task's work advances it by a chosen amount.
class ScriptedClock : public LoopClock {
  public:
    std::int64_t nowNs() override { return now_; }
    void sleepUntilNs(std::int64_t deadline) override {
        if (deadline > now_) {
            now_ = deadline;
        }
        const auto late = lateness_.find(wakeups_++);
        if (late != lateness_.end()) {
            now_ += late->second;
        }
    }
    void advance(std::int64_t ns) { now_ += ns; }
    std::map<std::uint64_t, std::int64_t> lateness_;  // wake-up index -> ns late

  private:
    std::int64_t now_ = 5'000'000'000;
    std::uint64_t wakeups_ = 0;
};

class RecordingTask : public RealtimeTask {
  public:
    explicit RecordingTask(ScriptedClock* clock = nullptr) : clock_(clock) {}
    void cycle(const CycleTiming& timing) noexcept override {
        if (timings.size() < timings.capacity()) {
            timings.push_back(timing);
        }
        if (clock_ != nullptr) {
            const auto w = work.find(timing.index);
            clock_->advance(w != work.end() ? w->second : 2000);  // 2 us of work
        }
    }
    std::vector<CycleTiming> timings;
    std::map<std::uint64_t, std::int64_t> work;

  private:
    ScriptedClock* clock_;
};

LoopOptions testOptions() {
    LoopOptions o;
    o.realtime_priority = false;  // never SCHED_FIFO or mlockall inside the test process
    o.lock_memory = false;
    o.late_wakeup_limit_s = 0.005;
    return o;
}

TEST(RealtimeLoop, WakesOnAbsoluteDeadlinesAtTheRate) {
    ScriptedClock clock;
    RecordingTask task(&clock);
    task.timings.reserve(2000);
    RealtimeLoop loop(task, testOptions(), &clock);
    loop.runCycles(1000);
    ASSERT_EQ(task.timings.size(), 1000U);
    for (std::size_t i = 0; i < task.timings.size(); ++i) {
        // The 2 us of work never shifts the grid: wake-ups stay at k ms.
        EXPECT_NEAR(task.timings[i].t_s, 0.001 * static_cast<double>(i + 1), 1e-12);
        EXPECT_NEAR(task.timings[i].dt_s, 0.001, 1e-12);
        EXPECT_FALSE(task.timings[i].late);
    }
    const LoopStatistics s = loop.statistics();
    EXPECT_EQ(s.cycles, 1000U);
    EXPECT_EQ(s.overruns, 0U);
    EXPECT_NEAR(s.period_mean_s, 0.001, 1e-12);
    EXPECT_EQ(s.wake_latency_max_s, 0.0);
    EXPECT_NEAR(s.work_p50_s, 2e-6, 0.25e-6);
    EXPECT_NEAR(task.timings[5].previous_work_s, 2e-6, 1e-12);
}

TEST(RealtimeLoop, ALateWakeUpGetsTheMeasuredDtAndNoCatchUpBurst) {
    ScriptedClock clock;
    clock.lateness_[10] = 3'500'000;  // the 11th wake-up comes 3.5 ms late
    RecordingTask task(&clock);
    task.timings.reserve(100);
    RealtimeLoop loop(task, testOptions(), &clock);
    loop.runCycles(20);
    const CycleTiming& late = task.timings[10];
    EXPECT_NEAR(late.t_s, 0.011 + 0.0035, 1e-12);
    EXPECT_NEAR(late.dt_s, 0.0045, 1e-12);  // measured, not the nominal 1 ms
    EXPECT_NEAR(late.wake_latency_s, 0.0035, 1e-12);
    EXPECT_FALSE(late.late);  // under the 5 ms limit
    // The next wake-up is the next grid point after the late cycle (15 ms), not three quick
    // cycles at 12, 13 and 14 ms.
    EXPECT_NEAR(task.timings[11].t_s, 0.015, 1e-12);
    EXPECT_NEAR(task.timings[11].dt_s, 0.0005, 1e-12);
    for (std::size_t i = 12; i < task.timings.size(); ++i) {
        EXPECT_NEAR(task.timings[i].dt_s, 0.001, 1e-12);
    }
    const LoopStatistics s = loop.statistics();
    EXPECT_EQ(s.overruns, 3U);  // the deadlines at 12, 13 and 14 ms were skipped
    EXPECT_NEAR(s.wake_latency_max_s, 0.0035, 1e-12);
    EXPECT_NEAR(s.jitter_max_s, 0.0035, 1e-12);
    EXPECT_EQ(s.late_wakeups, 0U);
}

TEST(RealtimeLoop, AWakeUpBeyondTheLimitIsFlaggedLate) {
    ScriptedClock clock;
    clock.lateness_[4] = 7'000'000;
    RecordingTask task(&clock);
    task.timings.reserve(100);
    RealtimeLoop loop(task, testOptions(), &clock);
    loop.runCycles(10);
    for (std::size_t i = 0; i < task.timings.size(); ++i) {
        EXPECT_EQ(task.timings[i].late, i == 4) << i;
    }
    EXPECT_EQ(loop.statistics().late_wakeups, 1U);
}

TEST(RealtimeLoop, ACycleOverrunningItsPeriodSkipsDeadlines) {
    ScriptedClock clock;
    RecordingTask task(&clock);
    task.timings.reserve(100);
    task.work[3] = 2'400'000;  // cycle 3 works 2.4 ms
    RealtimeLoop loop(task, testOptions(), &clock);
    loop.runCycles(8);
    EXPECT_NEAR(task.timings[4].t_s, 0.007, 1e-12);  // 4 ms + 2.4 ms -> next grid point 7 ms
    EXPECT_EQ(loop.statistics().overruns, 2U);
    EXPECT_NEAR(loop.statistics().work_max_s, 0.0024, 1e-12);
    EXPECT_NEAR(task.timings[4].previous_work_s, 0.0024, 1e-12);
}

TEST(LatencyHistogram, PercentilesAndMaximum) {
    LatencyHistogram h;
    EXPECT_EQ(h.percentileNs(0.5), 0);
    for (int i = 1; i <= 100; ++i) {
        h.record(i * 1000);  // 1..100 us
    }
    h.record(30'000'000);  // one 30 ms outlier
    EXPECT_EQ(h.count(), 101U);
    // The upper edge of the sample's 0.25 us bin: conservative by at most one bin.
    EXPECT_EQ(h.percentileNs(0.5), 51'250);    // the 51st of 101 samples is 51 us
    EXPECT_EQ(h.percentileNs(0.99), 100'250);  // the 100th is 100 us
    EXPECT_EQ(h.maxNs(), 30'000'000);
    EXPECT_EQ(h.percentileNs(1.0), 30'000'000);
    h.clear();
    EXPECT_EQ(h.count(), 0U);
}

TEST(RealtimeLoop, RunsOnItsOwnThreadAndStops) {
    // Real clock: the test checks that cycles happen and that stop() ends the thread, never
    // how punctual they were.
    RecordingTask task;
    task.timings.reserve(100000);
    LoopOptions options = testOptions();
    options.late_wakeup_limit_s = 10.0;
    RealtimeLoop loop(task, options);
    ASSERT_TRUE(loop.start());
    EXPECT_FALSE(loop.start());
    while (loop.statistics().cycles < 20) {
        std::this_thread::yield();
    }
    loop.stop();
    EXPECT_FALSE(loop.running());
    const std::uint64_t cycles = loop.statistics().cycles;
    EXPECT_GE(cycles, 20U);
    EXPECT_EQ(task.timings.size(), cycles);
    for (std::size_t i = 1; i < task.timings.size(); ++i) {
        EXPECT_GT(task.timings[i].t_s, task.timings[i - 1].t_s);
        EXPECT_EQ(task.timings[i].index, i);
    }
}

// The repeated-overrun policy: a cycle whose own work outlasts its period now and
// then is tolerated; more than work_overrun_limit of them within the window flags the task,
// from the next cycle on, for good. Late wake-ups (the scheduler's) do not count.
TEST(RealtimeLoop, RepeatedWorkOverrunsFlagTheTaskAndOccasionalOnesDoNot) {
    ScriptedClock clock;
    RecordingTask task(&clock);
    task.timings.reserve(2000);
    LoopOptions options = testOptions();
    options.work_overrun_limit = 3;
    options.work_overrun_window_s = 0.5;
    // Three overruns of 1.5 ms within the first 100 cycles (at the limit, not beyond), then,
    // some 800 ms later (outside any window with them), four close together.
    for (const std::size_t i : {10, 40, 70, 900, 905, 910, 915}) {
        task.work[i] = 1'500'000;
    }
    clock.lateness_[300] = 3'000'000;  // a late wake-up: not a work overrun
    RealtimeLoop loop(task, options, &clock);
    loop.runCycles(1000);
    std::size_t first_flagged = 0;
    for (std::size_t i = 0; i < task.timings.size(); ++i) {
        if (task.timings[i].overrunning) {
            first_flagged = i;
            break;
        }
    }
    ASSERT_GT(first_flagged, 0U) << "never flagged";
    // The fourth of the close ones (cycle 915) is one more than the limit within the window:
    // the flag comes with the cycle after it and stays.
    const std::size_t fourth = [&] {
        std::size_t k = 0;
        for (std::size_t i = 0; i < task.timings.size(); ++i) {
            if (task.timings[i].index == 915) {
                k = i;
            }
        }
        return k;
    }();
    EXPECT_EQ(first_flagged, fourth + 1);
    for (std::size_t i = first_flagged; i < task.timings.size(); ++i) {
        ASSERT_TRUE(task.timings[i].overrunning) << i;
    }
    EXPECT_EQ(loop.statistics().work_overruns, 7U);
}

}  // namespace
}  // namespace needlesteer
