#include "core/planning/straight_approach.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planning_test_support.h"

namespace needlesteer {
namespace {

using testing_support::pose;

// A straight approach is tangent to the turn and ends on the target.
void expectTangentAndOnTarget(const std::vector<Arc>& arcs, const Eigen::Vector2d& target) {
    ASSERT_EQ(arcs.size(), 2U);
    EXPECT_EQ(arcs[1].kappa, 0.0);
    EXPECT_LT((arcs[1].start.position - arcs[0].end().position).norm(), 1e-12);
    EXPECT_NEAR(arcs[1].start.angle_rad, arcs[0].end().angle_rad, 1e-12);
    EXPECT_LT((arcs[1].end().position - target).norm(), 1e-9);
}

TEST(TurnThenStraight, TurnsTowardsTheTargetsSideOnEitherSide) {
    const Configuration start = pose(0, 0, 0);  // heading +x
    const auto left = turnThenStraight(start, {100, 20}, 0.01);
    ASSERT_TRUE(left);
    EXPECT_NEAR((*left)[0].kappa, 0.01, 1e-15);  // +y is to the left of +x
    expectTangentAndOnTarget(*left, {100, 20});
    const auto right = turnThenStraight(start, {100, -20}, 0.01);
    ASSERT_TRUE(right);
    EXPECT_NEAR((*right)[0].kappa, -0.01, 1e-15);
    expectTangentAndOnTarget(*right, {100, -20});
    // Mirror images: the same lengths.
    EXPECT_NEAR((*left)[0].length, (*right)[0].length, 1e-9);
    EXPECT_NEAR((*left)[1].length, (*right)[1].length, 1e-9);
}

TEST(TurnThenStraight, NothingWhenTheTargetIsInsideTheTurningCircleOrBehind) {
    const Configuration start = pose(0, 0, 0);
    // Radius 100 about (0, 100): (50, 50) is 70.7 mm from the centre, inside.
    EXPECT_FALSE(turnThenStraight(start, {50, 50}, 0.01));
    // Outside the circle but only reached after turning more than 90 degrees.
    EXPECT_FALSE(turnThenStraight(start, {-50, 250}, 0.01));
    EXPECT_FALSE(turnThenStraight(start, {100, 20}, 0.0));
    // Straight ahead: no turn at all, the whole way straight.
    const auto ahead = turnThenStraight(start, {100, 0}, 0.01);
    ASSERT_TRUE(ahead);
    EXPECT_NEAR((*ahead)[0].length, 0.0, 1e-9);
    EXPECT_NEAR((*ahead)[1].length, 100.0, 1e-9);
}

class WithStraightApproach : public ::testing::Test {
  protected:
    Workspace workspace = Workspace::rect(-10, -60, 200, 60);
    Configuration start = pose(0, 0, 0);
    Eigen::Vector2d target{120, 20};
    Arc single() const { return *arcThrough(start, target); }
};

TEST_F(WithStraightApproach, ReplacesALastArcThatCurvesLessThanTheTurn) {
    const StateValidityChecker checker(workspace, {}, 1.0);
    const ArcMotionValidator validator(checker);
    const Arc before{pose(-5, 0, 0), 0.0, 5.0};
    start = before.end();
    const std::vector<Arc> out = withStraightApproach({before, single()}, 0.01, 500.0, validator);
    ASSERT_EQ(out.size(), 3U);
    EXPECT_EQ(out[0].length, before.length);  // arcs before the last are kept
    expectTangentAndOnTarget({out[1], out[2]}, target);
    EXPECT_GT(out[1].kappa, std::abs(single().kappa));
}

TEST_F(WithStraightApproach, KeepsTheArcWhenTheApproachIsNoBetterOrNotAllowed) {
    const StateValidityChecker free_space(workspace, {}, 1.0);
    const ArcMotionValidator validator(free_space);
    const std::vector<Arc> arc{single()};
    // Already at the turn's curvature.
    EXPECT_EQ(withStraightApproach(arc, std::abs(single().kappa), 500.0, validator).size(), 1U);
    // Longer than the depth left: the approach is 121.74 mm (17.82 turning, 103.92 straight;
    // the arc 122.21).
    EXPECT_EQ(withStraightApproach(arc, 0.01, 121.7, validator).size(), 1U);
    EXPECT_EQ(withStraightApproach(arc, 0.01, 121.8, validator).size(), 2U);
    // Obstacles on the turn's side, which the arc (4.9 mm off the entry axis at x = 60) clears
    // by the margin: one across the approach (9.2 mm off there), one that the approach would
    // clear too, but by 1.7 mm where the arc clears it by 6.
    for (const Eigen::Vector2d& centre : {Eigen::Vector2d(60, 9.2), Eigen::Vector2d(60, 12.9)}) {
        const StateValidityChecker checker(workspace, {{"o", Circle{centre, 2.0}}}, 1.0);
        const ArcMotionValidator validator_with(checker);
        ASSERT_TRUE(validator_with.checkMotion(single()));
        EXPECT_EQ(withStraightApproach(arc, 0.01, 500.0, validator_with).size(), 1U)
            << centre.transpose();
    }
    // Without the obstacle the same approach is taken.
    EXPECT_EQ(withStraightApproach(arc, 0.01, 500.0, validator).size(), 2U);
}

}  // namespace
}  // namespace needlesteer
