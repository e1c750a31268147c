#include "core/control/duty_cycle_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/common/angles.h"

namespace needlesteer {
namespace {

constexpr double kDt = 0.001;
constexpr double kHome6 = -kPi / 2.0;  // joint 6 with the bevel on side +1

DutyCycleSchedule schedule(std::initializer_list<DutyCycleSegment> segments) {
    DutyCycleSchedule s;
    for (const DutyCycleSegment& seg : segments) {
        s.segments[static_cast<std::size_t>(s.count++)] = seg;
    }
    return s;
}

struct Event {
    double t;
    DutyCycleState to;
};

// Runs the FSM with a depth integrated from its nu and a joint 6 that follows its command
// through a first-order lag (tau = 0 follows exactly).
struct FsmRun {
    DutyCycleController fsm;
    double t = 0.0;
    double depth_mm = 0.0;
    double joint6 = kHome6;
    double tau = 0.0;
    bool stuck = false;
    std::vector<Event> events;
    double max_joint6 = -1e9, min_joint6 = 1e9;
    double spin_time = 0.0;  // time with omega != 0

    explicit FsmRun(const DutyCycleConfig& c) : fsm(c) { fsm.reset(kHome6, 1); }

    DutyCycleOutput step() {
        const DutyCycleOutput out = fsm.update(kDt, depth_mm, joint6);
        for (int i = 0; i < fsm.transitionCount(); ++i) {
            events.push_back({t + fsm.transition(i).offset_s, fsm.transition(i).to});
        }
        depth_mm += out.nu_mm_s * kDt;
        if (!stuck) {
            joint6 = tau > 0.0
                         ? out.joint6_command + (joint6 - out.joint6_command) * std::exp(-kDt / tau)
                         : out.joint6_command;
        }
        max_joint6 = std::max(max_joint6, out.joint6_command);
        min_joint6 = std::min(min_joint6, out.joint6_command);
        if (std::abs(out.omega_rad_s) > 1e-9) {
            spin_time += kDt;
        }
        t += kDt;
        return out;
    }
    void runFor(double seconds) {
        const int n = static_cast<int>(std::lround(seconds / kDt));
        for (int i = 0; i < n; ++i) {
            step();
        }
    }
    std::vector<Event> eventsTo(DutyCycleState s) const {
        std::vector<Event> out;
        for (const Event& e : events) {
            if (e.to == s) {
                out.push_back(e);
            }
        }
        return out;
    }
};

TEST(DutyCycleController, HalfDutyCycleAlternatesOneSecondTurnsAndInsertions) {
    // omega_ref = 360 deg/s, n = 1: T_rot = 1 s; DC = 0.5: T = 2 s, T_ins = 1 s;
    // nu = delta_s / T = 0.5 mm/s.
    FsmRun run(DutyCycleConfig{});
    run.fsm.setSchedule(schedule({{0.0, 100.0, 0.5, 1}}));
    run.fsm.start();
    const DutyCycleOutput first = run.step();
    EXPECT_EQ(first.state, DutyCycleState::RotIns);
    EXPECT_NEAR(first.nu_mm_s, 0.5, 1e-12);
    EXPECT_NEAR(first.omega_rad_s, 2.0 * kPi, 1e-9);
    EXPECT_NEAR(run.fsm.rotationPeriodS(), 1.0, 1e-12);
    EXPECT_NEAR(run.fsm.insertionPeriodS(), 1.0, 1e-12);
    run.runFor(6.0 - kDt);

    ASSERT_GE(run.events.size(), 2U);
    EXPECT_EQ(run.events[0].to, DutyCycleState::Init);
    EXPECT_EQ(run.events[1].to, DutyCycleState::RotIns);
    const auto rot = run.eventsTo(DutyCycleState::RotIns);
    const auto ins = run.eventsTo(DutyCycleState::Ins);
    ASSERT_EQ(rot.size(), 3U);
    ASSERT_EQ(ins.size(), 3U);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(rot[static_cast<std::size_t>(c)].t, 2.0 * c, 1e-9);
        EXPECT_NEAR(ins[static_cast<std::size_t>(c)].t, 2.0 * c + 1.0, 1e-9);
    }
    EXPECT_NEAR(run.depth_mm, 3.0, 1e-9);     // delta_s per cycle
    EXPECT_NEAR(run.spin_time, 3.0, 1.5e-3);  // DC = T_rot / T, (1)
}

TEST(DutyCycleController, ZeroDutyCycleIsPureInsertion) {
    FsmRun run(DutyCycleConfig{});
    run.fsm.setSchedule(schedule({{0.0, 100.0, 0.0, 1}}));
    run.fsm.start();
    const DutyCycleOutput first = run.step();
    EXPECT_EQ(first.state, DutyCycleState::Ins);
    EXPECT_NEAR(first.nu_mm_s, 1.0, 1e-12);  // T = T_rot = 1 s for DC = 0
    run.runFor(5.0 - kDt);
    EXPECT_TRUE(run.eventsTo(DutyCycleState::RotIns).empty());
    // One INIT per 1 s cycle: at 0, 1, 2, 3, 4 s (and the one at 5 s ends the last update).
    int inits = 0;
    for (const Event& e : run.eventsTo(DutyCycleState::Init)) {
        inits += e.t < 5.0 - 1e-6 ? 1 : 0;
        EXPECT_NEAR(e.t, std::round(e.t), 1e-9);
    }
    EXPECT_EQ(inits, 5);
    EXPECT_EQ(run.spin_time, 0.0);
    EXPECT_DOUBLE_EQ(run.joint6, kHome6);
    EXPECT_NEAR(run.depth_mm, 5.0, 1e-9);
}

TEST(DutyCycleController, FullDutyCycleSpinsTheWholeCycle) {
    FsmRun run(DutyCycleConfig{});
    run.fsm.setSchedule(schedule({{0.0, 100.0, 1.0, 1}}));
    run.fsm.start();
    run.runFor(4.0);
    EXPECT_TRUE(run.eventsTo(DutyCycleState::Ins).empty());
    const auto rot = run.eventsTo(DutyCycleState::RotIns);
    ASSERT_EQ(rot.size(), 4U);
    for (std::size_t c = 0; c < rot.size(); ++c) {
        EXPECT_NEAR(rot[c].t, static_cast<double>(c), 1e-9);
    }
    EXPECT_NEAR(run.depth_mm, 4.0, 1e-9);
    EXPECT_NEAR(run.spin_time, 4.0, 1.5e-3);
}

TEST(DutyCycleController, JointSixAlternatesItsSpinWithinItsRange) {
    // From -90 deg a turn goes to +270 deg; the next one would reach 630 deg, beyond the
    // +-360 deg range, so it turns back to -90 deg; and so on, always a full turn.
    FsmRun run(DutyCycleConfig{});
    run.fsm.setSchedule(schedule({{0.0, 100.0, 1.0, 1}}));
    run.fsm.start();
    run.runFor(1.0);
    EXPECT_NEAR(radToDeg(run.joint6), 270.0, 1e-9);
    run.runFor(1.0);
    EXPECT_NEAR(radToDeg(run.joint6), -90.0, 1e-9);
    EXPECT_EQ(run.fsm.spinSign(), -1);
    run.runFor(1.0);
    EXPECT_NEAR(radToDeg(run.joint6), 270.0, 1e-9);
    EXPECT_LE(radToDeg(run.max_joint6), 355.0);
    EXPECT_GE(radToDeg(run.min_joint6), -355.0);
}

TEST(DutyCycleController, DirectionChangeMakesAHalfTurnAndKeepsTheDutyCycle) {
    // Bevel side +1 up to 1.9 mm, then -1. Cycles of 1 mm (DC = 0.5): at 2 mm the INIT finds
    // the side inverted and turns by pi: T_rot' = 0.5 s, T_ins' = T_rot' (1 - DC) / DC = 0.5 s.
    FsmRun run(DutyCycleConfig{});
    run.fsm.setSchedule(schedule({{0.0, 1.9, 0.5, 1}, {1.9, 100.0, 0.5, -1}}));
    run.fsm.start();
    run.runFor(4.0);  // two full cycles: 2 mm
    EXPECT_NEAR(run.depth_mm, 2.0, 1e-9);
    EXPECT_NEAR(radToDeg(run.joint6), -90.0, 1e-9);  // two full turns, there and back
    run.step();
    EXPECT_EQ(run.fsm.state(), DutyCycleState::RotIns);
    EXPECT_NEAR(run.fsm.rotationPeriodS(), 0.5, 1e-12);
    EXPECT_NEAR(run.fsm.insertionPeriodS(), 0.5, 1e-12);
    run.runFor(1.0 - 2.0 * kDt);
    EXPECT_NEAR(std::abs(radToDeg(run.joint6) + 90.0), 180.0, 1e-9);  // the half turn
    run.runFor(2.0 * kDt);
    const auto ins = run.eventsTo(DutyCycleState::Ins);
    ASSERT_EQ(ins.size(), 3U);
    EXPECT_NEAR(ins[2].t, 4.5, 1e-9);
    const auto init = run.eventsTo(DutyCycleState::Init);
    EXPECT_NEAR(init.back().t, 5.0, 1e-9);
    EXPECT_NEAR(run.depth_mm, 2.5, 1e-3);  // nu unchanged: 0.5 mm/s
    // The next cycle on the same side is a full turn again.
    run.runFor(1.0);
    EXPECT_NEAR(run.fsm.rotationPeriodS(), 1.0, 1e-12);
    EXPECT_EQ(run.fsm.schedule().at(run.depth_mm)->direction, -1);
}

TEST(DutyCycleController, InsertionWaitsForJointSixAndKeepsThePeriod) {
    // A 20 ms servo lag: the measured joint 6 ends its turn about 20 ms after the command;
    // INS starts only then, and ends on time, so the period stays T = 2 s.
    FsmRun run(DutyCycleConfig{});
    run.tau = 0.02;
    run.fsm.setSchedule(schedule({{0.0, 100.0, 0.5, 1}}));
    run.fsm.start();
    run.runFor(4.5);
    const auto ins = run.eventsTo(DutyCycleState::Ins);
    const auto init = run.eventsTo(DutyCycleState::Init);
    ASSERT_EQ(ins.size(), 2U);
    // Lag of a first-order servo behind a ramp: omega tau = 7.2 deg, down to 1 deg after
    // tau ln(7.2) = 39 ms.
    EXPECT_GT(ins[0].t - 1.0, 0.030);
    EXPECT_LT(ins[0].t - 1.0, 0.045);
    ASSERT_GE(init.size(), 3U);
    EXPECT_NEAR(init[1].t, 2.0, 1e-9);
    EXPECT_NEAR(init[2].t, 4.0, 1e-9);
}

TEST(DutyCycleController, StuckJointSixFaultsAfterTheTimeout) {
    FsmRun run(DutyCycleConfig{});
    run.stuck = true;
    run.fsm.setSchedule(schedule({{0.0, 100.0, 0.5, 1}}));
    run.fsm.start();
    run.runFor(1.4);
    EXPECT_EQ(run.fsm.state(), DutyCycleState::RotIns);
    run.runFor(0.2);  // commanded turn done at 1 s, timeout 0.5 s
    EXPECT_EQ(run.fsm.state(), DutyCycleState::Stop);
    const DutyCycleOutput out = run.step();
    EXPECT_TRUE(hasFault(out.faults, Fault::SpinIncomplete));
    EXPECT_EQ(out.nu_mm_s, 0.0);
    EXPECT_EQ(out.omega_rad_s, 0.0);
}

TEST(DutyCycleController, StopsAtTheScheduleEndAndWithoutASchedule) {
    FsmRun idle(DutyCycleConfig{});
    idle.fsm.start();
    EXPECT_EQ(idle.step().state, DutyCycleState::Stop);  // nothing to do
    FsmRun run(DutyCycleConfig{});
    run.fsm.setSchedule(schedule({{0.0, 1.5, 0.5, 1}}));
    run.fsm.start();
    run.runFor(4.0);
    const DutyCycleOutput out = run.step();
    EXPECT_EQ(out.state, DutyCycleState::Stop);
    EXPECT_TRUE(out.complete);
    EXPECT_NEAR(run.depth_mm, 1.5, 1e-3);  // stops mid-cycle at the end depth
    // A new, longer schedule (a replan) continues the insertion.
    run.fsm.setSchedule(schedule({{0.0, 3.0, 0.5, 1}}));
    EXPECT_NE(run.step().state, DutyCycleState::Stop);
}

TEST(DutyCycleController, ANewScheduleTakesEffectAtTheNextInit) {
    FsmRun run(DutyCycleConfig{});
    run.fsm.setSchedule(schedule({{0.0, 100.0, 0.5, 1}}));
    run.fsm.start();
    run.runFor(0.5);
    run.fsm.setSchedule(schedule({{0.0, 100.0, 1.0, 1}}));
    run.runFor(1.0);  // still the DC = 0.5 cycle: INS from 1 s
    EXPECT_EQ(run.fsm.state(), DutyCycleState::Ins);
    run.runFor(1.0);  // from 2 s: DC = 1
    EXPECT_EQ(run.fsm.state(), DutyCycleState::RotIns);
    EXPECT_NEAR(run.fsm.nominalPeriodS(), 1.0, 1e-12);
}

}  // namespace
}  // namespace needlesteer
