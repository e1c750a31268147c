#include "core/geometry/biarc.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/angles.h"

namespace needlesteer {
namespace {

Configuration at(double x, double y, double deg) {
    Configuration q;
    q.position = {x, y};
    q.angle_rad = degToRad(deg);
    return q;
}

TEST(Biarc, SymmetricSCurveByHand) {
    // From (0, 0) to (20, 2), both heading +x: by symmetry the junction is the midpoint
    // (10, 1); the first arc through it has kappa = 2 sin(theta) / d with d = sqrt(101) and
    // sin(theta) = 1 / sqrt(101), i.e. 2 / 101, and the second the opposite curvature.
    const auto b = biarc(at(0, 0, 0), at(20, 2, 0));
    ASSERT_TRUE(b.has_value());
    EXPECT_NEAR((*b)[0].end().position.x(), 10.0, 1e-12);
    EXPECT_NEAR((*b)[0].end().position.y(), 1.0, 1e-12);
    EXPECT_NEAR((*b)[0].kappa, 2.0 / 101.0, 1e-12);
    EXPECT_NEAR((*b)[1].kappa, -2.0 / 101.0, 1e-12);
    EXPECT_NEAR((*b)[1].end().position.x(), 20.0, 1e-12);
    EXPECT_NEAR((*b)[1].end().position.y(), 2.0, 1e-12);
    EXPECT_NEAR(wrapAngle((*b)[1].end().angle_rad), 0.0, 1e-12);
}

TEST(Biarc, ReachesArbitraryPosesWithContinuousHeading) {
    const Configuration from = at(3, 4, 80);
    for (const double end_deg : {60.0, 80.0, 95.0, 120.0}) {
        const Configuration to = at(12, 60, end_deg);
        const auto b = biarc(from, to);
        ASSERT_TRUE(b.has_value()) << end_deg;
        EXPECT_EQ((*b)[0].start, from);
        EXPECT_EQ((*b)[1].start, (*b)[0].end());
        EXPECT_NEAR(((*b)[1].end().position - to.position).norm(), 0.0, 1e-9);
        EXPECT_NEAR(wrapAngle((*b)[1].end().angle_rad - to.angle_rad), 0.0, 1e-9);
    }
}

TEST(Biarc, NoneWhenTheGoalIsBehind) {
    EXPECT_FALSE(biarc(at(0, 0, 0), at(-20, 0, 0)).has_value());
    EXPECT_FALSE(biarc(at(0, 0, 0), at(0, 0, 30)).has_value());
}

}  // namespace
}  // namespace needlesteer
