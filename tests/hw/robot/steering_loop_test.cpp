#include "hw/robot/steering_loop.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/control/faults.h"
#include "hw/rt/realtime_loop.h"
#include "tests/support/rig_harness.h"

namespace needlesteer {
namespace {

using testing_support::makeSchedule;
using testing_support::paperScenario;
using testing_support::RigHarness;

// Simulated time for the real-time loop: sleeping jumps to the deadline, plus the lateness the
// test scripts for one wake-up.
class InjectedClock : public LoopClock {
  public:
    std::int64_t nowNs() override { return now_; }
    void sleepUntilNs(std::int64_t deadline) override {
        now_ = std::max(now_, deadline);
        if (wakeups_++ == late_wakeup_) {
            now_ += lateness_ns_;
        }
    }
    std::uint64_t late_wakeup_ = ~0ULL;
    std::int64_t lateness_ns_ = 0;

  private:
    std::int64_t now_ = 1'000'000'000;
    std::uint64_t wakeups_ = 0;
};

LoopOptions options(double late_limit_s) {
    LoopOptions o;
    o.realtime_priority = false;
    o.lock_memory = false;
    o.late_wakeup_limit_s = late_limit_s;
    return o;
}

TEST(SteeringLoop, RunsUnderTheRealtimeLoopWithMeasuredTime) {
    RigHarness h(paperScenario());
    h.start(makeSchedule({{0.0, 100.0, 0.5, 1}}));
    InjectedClock clock;
    clock.late_wakeup_ = 1000;
    clock.lateness_ns_ = 20'000'000;  // 20 ms late: under the 50 ms limit
    RealtimeLoop loop(h.loop, options(0.05), &clock);
    loop.runCycles(3000);
    const TelemetrySample& s = h.loop.lastSample();
    EXPECT_EQ(s.fault_flags, 0U);
    // 3 s of loop time (the late cycle's 20 ms come out of the skipped deadlines, not a
    // burst), at 0.5 mm/s.
    EXPECT_NEAR(s.t_s, 3.0 + 0.020, 1e-9);
    EXPECT_NEAR(h.cycle.depthMm(), 0.5 * 3.02, 0.02);
    EXPECT_EQ(loop.statistics().overruns, 20U);
    EXPECT_EQ(loop.statistics().cycles, 3000U);
    // Telemetry went out through the channel every cycle.
    h.channels->telemetry.drain([](const TelemetrySample&) {});
    EXPECT_EQ(h.channels->telemetry.dropped(), 0U);
}

TEST(SteeringLoop, AWakeUpBeyondTheLimitIsAFaultThatStopsTheMotion) {
    RigHarness h(paperScenario());
    h.start(makeSchedule({{0.0, 100.0, 0.5, 1}}));
    InjectedClock clock;
    clock.late_wakeup_ = 1500;
    clock.lateness_ns_ = 80'000'000;  // 80 ms late: beyond the 50 ms limit
    RealtimeLoop loop(h.loop, options(0.05), &clock);
    loop.runCycles(1500);
    EXPECT_EQ(h.cycle.faults(), 0U);
    loop.runCycles(1);
    EXPECT_TRUE(hasFault(h.cycle.faults(), Fault::LateWakeup));
    EXPECT_EQ(h.loop.lastSample().nu_mm_s, 0.0);
    const JointVector at_fault = h.rig.viper().truePositions();
    const double depth = h.rig.truth().depth_mm;
    loop.runCycles(1000);
    EXPECT_LT((h.rig.viper().truePositions() - at_fault).norm(), 1e-5);
    EXPECT_NEAR(h.rig.truth().depth_mm, depth, 1e-3);
    EXPECT_EQ(loop.statistics().late_wakeups, 1U);
}

TEST(SteeringLoop, RepeatedOverrunsAreAFaultThatStopsTheMotion) {
    RigHarness h(paperScenario());
    h.start(makeSchedule({{0.0, 100.0, 0.5, 1}}));
    h.runFor(1.0);
    ASSERT_EQ(h.cycle.faults(), 0U);
    ASSERT_GT(h.loop.lastSample().nu_mm_s, 0.0);
    // The loop flags the task (RealtimeLoop's policy): the very cycle stops the needle.
    h.loop.runCycle(h.t, RigHarness::kDt, 0.0, false, 0.0015, true);
    EXPECT_TRUE(hasFault(h.cycle.faults(), Fault::LoopOverrun));
    EXPECT_EQ(h.loop.lastSample().nu_mm_s, 0.0);
    EXPECT_EQ(h.loop.lastSample().omega_rad_s, 0.0);
}

TEST(SteeringLoop, CommandsAndSchedulesArriveThroughTheChannels) {
    RigHarness h(paperScenario());
    h.runFor(0.1);
    EXPECT_EQ(h.loop.lastSample().fsm_state, DutyCycleState::Stop);  // no schedule yet
    h.start(makeSchedule({{0.0, 100.0, 1.0, 1}}));
    h.runFor(1.0);
    EXPECT_NEAR(h.cycle.depthMm(), 1.0, 0.02);
    // A replanned schedule through the LatestValue, and a pause through the command queue.
    h.channels->schedule.publish(makeSchedule({{0.0, 100.0, 0.0, -1}}));
    h.runFor(1.6);
    EXPECT_EQ(h.loop.lastSample().direction, -1);
    h.channels->commands.tryPush(SteeringCommand::Stop);
    h.step();
    const double paused_depth = h.cycle.depthMm();
    h.runFor(1.0);
    EXPECT_EQ(h.loop.lastSample().fsm_state, DutyCycleState::Stop);
    EXPECT_NEAR(h.cycle.depthMm(), paused_depth, 0.02);  // only the servo lag settles
    h.channels->commands.tryPush(SteeringCommand::Start);
    h.runFor(1.0);
    EXPECT_GT(h.cycle.depthMm(), paused_depth + 0.5);
    // A tip observation restarts the model tip.
    TipCorrection tip;
    tip.x_mm = 45.0;
    tip.y_mm = 9.0;
    tip.angle_rad = 1.5;
    tip.depth_mm = h.cycle.depthMm();
    h.channels->tip.publish(tip);
    h.step();
    EXPECT_NEAR(h.loop.lastSample().model_tip_x_mm, 45.0, 0.01);
    EXPECT_EQ(h.loop.lastSample().fault_flags, 0U);
}

}  // namespace
}  // namespace needlesteer
