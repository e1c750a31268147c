#include "core/planning/replan_trigger.h"

#include <gtest/gtest.h>

#include "core/common/angles.h"

namespace needlesteer {
namespace {

Plan straightDown() {
    Plan p;
    p.start.position = {0.0, 0.0};
    p.start.angle_rad = degToRad(90.0);
    Arc a;
    a.start = p.start;
    a.kappa = 0.0;
    a.length = 100.0;
    p.arcs = {a};
    return p;
}

Configuration at(double x, double y, double deg) {
    Configuration c;
    c.position = {x, y};
    c.angle_rad = degToRad(deg);
    return c;
}

TEST(ReplanTrigger, FiresOnlyWhenTheTipHasLeftThePlan) {
    ReplanTrigger trigger;
    const Plan plan = straightDown();
    EXPECT_FALSE(trigger.shouldReplan(at(0.1, 20.0, 90.2), 20.0, plan));
    EXPECT_TRUE(trigger.shouldReplan(at(0.3, 20.0, 90.0), 20.0, plan));  // 0.3 mm > 0.2
    EXPECT_TRUE(trigger.shouldReplan(at(0.0, 20.0, 91.0), 20.0, plan));  // 1 deg > 0.5
}

TEST(ReplanTrigger, WaitsAMillimetreAfterAReplanAndFiveAfterAFailedOne) {
    ReplanTrigger trigger;
    const Plan plan = straightDown();
    const Configuration off = at(1.0, 0.0, 90.0);
    trigger.replanned(20.0, true);
    EXPECT_FALSE(trigger.shouldReplan(off, 20.5, plan));
    EXPECT_TRUE(trigger.shouldReplan(off, 21.0, plan));
    trigger.replanned(21.0, false);
    EXPECT_FALSE(trigger.shouldReplan(off, 25.0, plan));
    EXPECT_TRUE(trigger.shouldReplan(off, 26.0, plan));
    trigger.reset();
    EXPECT_TRUE(trigger.shouldReplan(off, 26.1, plan));
}

}  // namespace
}  // namespace needlesteer
