#include "core/planning/plan_following.h"

#include <gtest/gtest.h>

#include "core/common/angles.h"

namespace needlesteer {
namespace {

// A plan of two arcs from depth 10: 20 mm straight, then 30 mm at 0.01/mm.
Plan twoArcs() {
    Plan p;
    p.start_depth_mm = 10.0;
    p.start.position = {0.0, 0.0};
    p.start.angle_rad = degToRad(90.0);
    Arc a;
    a.start = p.start;
    a.kappa = 0.0;
    a.length = 20.0;
    Arc b;
    b.start = a.end();
    b.kappa = 0.01;
    b.length = 30.0;
    p.arcs = {a, b};
    return p;
}

TEST(PlanFollowing, TheRestOfThePlanIsReAnchoredAtTheTip) {
    Configuration tip;
    tip.position = {2.0, 25.0};  // 2 mm to the side of the plan, 5 mm short of its depth
    tip.angle_rad = degToRad(85.0);
    const std::vector<Arc> rest = remainingArcsFrom(twoArcs(), tip, 35.0);  // 25 mm into it
    ASSERT_EQ(rest.size(), 1U);  // the straight arc ended at depth 30
    EXPECT_EQ(rest[0].start, tip);
    EXPECT_DOUBLE_EQ(rest[0].kappa, 0.01);
    EXPECT_DOUBLE_EQ(rest[0].length, 25.0);  // ends at depth 60 like the plan
    const std::vector<Arc> both = remainingArcsFrom(twoArcs(), tip, 15.0);
    ASSERT_EQ(both.size(), 2U);
    EXPECT_DOUBLE_EQ(both[0].length, 15.0);
    EXPECT_DOUBLE_EQ(both[1].length, 30.0);
    EXPECT_NEAR((both[1].start.position - both[0].end().position).norm(), 0.0, 1e-12);
    EXPECT_TRUE(remainingArcsFrom(twoArcs(), tip, 60.0).empty());
}

TEST(PlanFollowing, FollowingIntoAnObstacleIsUnsafe) {
    const Workspace ws = Workspace::rect(-50, -10, 50, 100);
    const Plan plan = twoArcs();
    Configuration tip = plan.start;
    const StateValidityChecker clear(ws, {}, 0.0);
    EXPECT_TRUE(followingIsSafe(plan, tip, 10.0, ArcMotionValidator(clear)));
    // An obstacle 2 mm to the side of the plan: the plan itself passes, but a tip 2 mm off
    // towards it, following the same arcs, runs into it.
    const StateValidityChecker blocked(ws, {{"o", Circle{{3.0, 15.0}, 1.5}}}, 0.0);
    EXPECT_TRUE(followingIsSafe(plan, tip, 10.0, ArcMotionValidator(blocked)));
    tip.position.x() += 2.5;
    EXPECT_FALSE(followingIsSafe(plan, tip, 10.0, ArcMotionValidator(blocked)));
    // The obstacle is 13.5 mm ahead: beyond a 10 mm lookahead, within a 15 mm one.
    EXPECT_TRUE(followingIsSafe(plan, tip, 10.0, ArcMotionValidator(blocked), 10.0));
    EXPECT_FALSE(followingIsSafe(plan, tip, 10.0, ArcMotionValidator(blocked), 15.0));
}

}  // namespace
}  // namespace needlesteer
