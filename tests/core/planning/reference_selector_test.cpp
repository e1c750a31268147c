#include "core/planning/reference_selector.h"

#include <gtest/gtest.h>

#include "planning_test_support.h"

namespace needlesteer {
namespace {

using testing_support::pose;

// A chain of arcs with the given curvatures and lengths from (0, 0) heading +y.
Plan chain(const std::vector<std::pair<double, double>>& kappa_length, double start_depth) {
    Plan plan;
    plan.id = 42;
    plan.start = pose(0, 0, 90);
    plan.start_depth_mm = start_depth;
    Configuration q = plan.start;
    for (const auto& [kappa, length] : kappa_length) {
        plan.arcs.push_back(Arc{q, kappa, length});
        q = plan.arcs.back().end();
    }
    return plan;
}

TEST(ReferenceSelector, DutyCycleFromCurvatureByEquationTwo) {
    const ReferenceSelector selector(0.0125);
    EXPECT_DOUBLE_EQ(selector.dutyCycle(0.0), 1.0);     // straight: spin all the time
    EXPECT_DOUBLE_EQ(selector.dutyCycle(0.0125), 0.0);  // natural curvature: no spin
    EXPECT_DOUBLE_EQ(selector.dutyCycle(-0.00625), 0.5);
    EXPECT_DOUBLE_EQ(selector.dutyCycle(0.003125), 0.75);
    EXPECT_DOUBLE_EQ(selector.dutyCycle(0.0125 * (1 + 1e-12)), 0.0);  // rounding accepted
    EXPECT_THROW(selector.dutyCycle(0.013), ReferenceError);
}

TEST(ReferenceSelector, ScheduleOfAKnownPathByDepth) {
    // Planned from the tip at depth 30: segments start at 30 and follow the arc lengths.
    const Plan plan = chain({{0.00625, 10}, {0.0, 20}, {-0.0125, 5}, {0.003125, 15}}, 30.0);
    const DutyCycleSchedule s = ReferenceSelector(0.0125).schedule(plan);
    ASSERT_EQ(s.count, 4);
    EXPECT_EQ(s.plan_id, 42U);
    const double from[] = {30, 40, 60, 65};
    const double to[] = {40, 60, 65, 80};
    const double dc[] = {0.5, 1.0, 0.0, 0.75};
    const int direction[] = {1, 1, -1, 1};  // the straight one keeps the previous side
    for (int i = 0; i < 4; ++i) {
        EXPECT_DOUBLE_EQ(s.segments[i].from_depth_mm, from[i]) << i;
        EXPECT_DOUBLE_EQ(s.segments[i].to_depth_mm, to[i]) << i;
        EXPECT_DOUBLE_EQ(s.segments[i].duty_cycle, dc[i]) << i;
        EXPECT_EQ(s.segments[i].direction, direction[i]) << i;
    }
    EXPECT_DOUBLE_EQ(s.endDepthMm(), 80.0);
    // Lookup at the current depth.
    EXPECT_EQ(ReferenceSelector::referenceAt(s, 35.0), &s.segments[0]);
    EXPECT_EQ(ReferenceSelector::referenceAt(s, 60.0), &s.segments[2]);  // [60, 65)
    EXPECT_EQ(ReferenceSelector::referenceAt(s, 79.9), &s.segments[3]);
    EXPECT_EQ(ReferenceSelector::referenceAt(s, 120.0), &s.segments[3]);  // beyond: the last
    EXPECT_EQ(ReferenceSelector::referenceAt(s, 0.0), &s.segments[0]);    // before: the first
}

TEST(ReferenceSelector, LeadingStraightTakesTheFirstCurvedDirection) {
    const DutyCycleSchedule s =
        ReferenceSelector(0.004).schedule(chain({{0.0, 10}, {-0.002, 50}}, 0.0));
    EXPECT_EQ(s.segments[0].direction, -1);
    EXPECT_DOUBLE_EQ(s.segments[1].duty_cycle, 0.5);
    const DutyCycleSchedule straight = ReferenceSelector(0.004).schedule(chain({{0.0, 10}}, 0.0));
    EXPECT_EQ(straight.segments[0].direction, 1);
}

TEST(ReferenceSelector, TooManyArcsIsAnErrorNotATruncation) {
    std::vector<std::pair<double, double>> arcs(DutyCycleSchedule::kCapacity + 1, {0.001, 1.0});
    EXPECT_THROW(ReferenceSelector(0.004).schedule(chain(arcs, 0.0)), ReferenceError);
    arcs.pop_back();
    EXPECT_EQ(ReferenceSelector(0.004).schedule(chain(arcs, 0.0)).count,
              DutyCycleSchedule::kCapacity);
}

TEST(ReferenceSelector, RejectsACurvatureBeyondKappaMaxAndABadKappaMax) {
    EXPECT_THROW(ReferenceSelector(0.004).schedule(chain({{0.005, 10}}, 0.0)), ReferenceError);
    EXPECT_THROW(ReferenceSelector(0.0), ReferenceError);
}

TEST(ReferenceSelector, EmptyPlanGivesAnEmptySchedule) {
    const DutyCycleSchedule s = ReferenceSelector(0.004).schedule(Plan{});
    EXPECT_TRUE(s.empty());
    EXPECT_EQ(ReferenceSelector::referenceAt(s, 10.0), nullptr);
}

}  // namespace
}  // namespace needlesteer
