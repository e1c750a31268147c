#include <gtest/gtest.h>

#include <cmath>

#include "core/common/angles.h"
#include "core/control/duty_cycle_controller.h"

// DutyCycleConfig::bevel_roll_rad: the bevel angle of side +1 is the reset angle plus the
// roll, and the first cycle turns joint 6 to it the short way, however small it is.
namespace needlesteer {
namespace {

DutyCycleSchedule pureInsertion(double to_mm, int direction = 1) {
    DutyCycleSchedule s;
    s.segments[0] = {0.0, to_mm, 0.0, direction};
    s.count = 1;
    s.plan_id = 1;
    return s;
}

// Runs the controller with joint 6 following its command exactly; returns the command after
// `seconds` and the largest |command - reset angle| on the way.
double runFor(DutyCycleController& c, double seconds, double joint6_start, double* largest) {
    double joint6 = joint6_start, depth = 0.0;
    *largest = 0.0;
    for (int i = 0; i < static_cast<int>(seconds / 0.001); ++i) {
        const DutyCycleOutput out = c.update(0.001, depth, joint6);
        joint6 = out.joint6_command;
        depth += out.nu_mm_s * 0.001;
        *largest = std::max(*largest, std::abs(joint6 - joint6_start));
    }
    return joint6;
}

TEST(DutyCycleBevelRoll, APureInsertionTurnsToTheRolledBevelTheShortWay) {
    for (double roll_deg : {-3.0, -0.4, 0.5, 7.0}) {
        DutyCycleConfig config;
        config.bevel_roll_rad = degToRad(roll_deg);
        DutyCycleController c(config);
        const double home = -kPi / 2.0;
        c.reset(home, 1);
        c.setSchedule(pureInsertion(5.0));
        c.start();
        double largest = 0.0;
        const double end = runFor(c, 2.0, home, &largest);
        EXPECT_NEAR(radToDeg(end - home), roll_deg, 1e-9) << roll_deg;
        EXPECT_NEAR(radToDeg(largest), std::abs(roll_deg), 1e-9) << roll_deg;  // never further
    }
}

TEST(DutyCycleBevelRoll, NoRollLeavesJointSixAlone) {
    DutyCycleController c(DutyCycleConfig{});
    c.reset(0.3, 1);
    c.setSchedule(pureInsertion(5.0));
    c.start();
    double largest = 1.0;
    EXPECT_EQ(runFor(c, 2.0, 0.3, &largest), 0.3);
    EXPECT_EQ(largest, 0.0);
}

TEST(DutyCycleBevelRoll, TheOtherSideIsHalfATurnFromTheRolledBevel) {
    DutyCycleConfig config;
    config.bevel_roll_rad = degToRad(5.0);
    DutyCycleController c(config);
    c.reset(0.0, 1);
    c.setSchedule(pureInsertion(5.0, -1));
    c.start();
    double largest = 0.0;
    const double end = runFor(c, 3.0, 0.0, &largest);
    EXPECT_NEAR(radToDeg(end), 185.0, 1e-9);
}

}  // namespace
}  // namespace needlesteer
