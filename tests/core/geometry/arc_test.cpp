#include "core/geometry/arc.h"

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

void expectPose(const Configuration& q, double x, double y, double deg, double tol = 1e-9) {
    EXPECT_NEAR(q.position.x(), x, tol);
    EXPECT_NEAR(q.position.y(), y, tol);
    EXPECT_NEAR(wrapAngle(q.angle_rad - degToRad(deg)), 0.0, 1e-12);
}

TEST(Arc, StraightSegmentEndsWhereExpected) {
    const Arc a{at(1, 2, 0), 0.0, 10.0};
    expectPose(a.end(), 11, 2, 0);
    const Arc down{at(60, 5, 90), 0.0, 30.0};
    expectPose(down.end(), 60, 35, 90);
}

TEST(Arc, QuarterCircleTurnsTowardsPlusYForPositiveKappa) {
    // R = 10: centre (0, 10); a quarter turn of length 5 pi ends at (10, 10) heading +y.
    const Arc a{at(0, 0, 0), 0.1, 5.0 * kPi};
    expectPose(a.end(), 10, 10, 90);
    expectPose(a.pointAt(2.5 * kPi), 10 * std::sin(kPi / 4), 10 * (1 - std::cos(kPi / 4)), 45);
    const Arc b{at(0, 0, 0), -0.1, 5.0 * kPi};
    expectPose(b.end(), 10, -10, -90);
}

TEST(Arc, HalfCircleAndLongerTurns) {
    const Arc a{at(0, 0, 0), 0.1, 10.0 * kPi};
    expectPose(a.end(), 0, 20, 180);
    // A full turn comes back to the start.
    const Arc full{at(3, 4, 30), -0.05, 2.0 * kPi * 20.0};
    expectPose(full.end(), 3, 4, 30, 1e-9);
}

TEST(Arc, TinyCurvatureIsContinuousWithStraight) {
    const Arc a{at(0, 0, 0), 1e-12, 100.0};
    // Sagitta 100^2 * 1e-12 / 2 = 5e-9 mm: the end is (100, 5e-9).
    expectPose(a.end(), 100.0, 5e-9, radToDeg(1e-10), 1e-12);
}

TEST(Arc, CircleForm) {
    const ArcCircle c = arcCircle(Arc{at(0, 0, 0), 0.1, 5.0 * kPi});
    EXPECT_NEAR(c.center.x(), 0.0, 1e-12);
    EXPECT_NEAR(c.center.y(), 10.0, 1e-12);
    EXPECT_NEAR(c.radius, 10.0, 1e-12);
    EXPECT_NEAR(c.start_angle, -kPi / 2, 1e-12);
    EXPECT_TRUE(c.spans(-kPi / 4));
    EXPECT_TRUE(c.spans(0.0));
    EXPECT_FALSE(c.spans(kPi / 4));
    const ArcCircle n = arcCircle(Arc{at(0, 0, 0), -0.1, 5.0 * kPi});
    EXPECT_NEAR(n.center.y(), -10.0, 1e-12);
    EXPECT_TRUE(n.spans(kPi / 4));
    EXPECT_FALSE(n.spans(-kPi / 4));
}

TEST(Arc, BoundingBoxIncludesTheExtremePoints) {
    const BoundingBox half = Arc{at(0, 0, 0), 0.1, 10.0 * kPi}.boundingBox();
    EXPECT_NEAR(half.min.x(), 0.0, 1e-9);
    EXPECT_NEAR(half.max.x(), 10.0, 1e-9);  // the circle's rightmost point (10, 10)
    EXPECT_NEAR(half.min.y(), 0.0, 1e-9);
    EXPECT_NEAR(half.max.y(), 20.0, 1e-9);
}

TEST(ArcThrough, CurvatureIsTwoSinThetaOverDistance) {
    // From the origin heading +x to (10, 10): theta = 45 deg, d = sqrt(200), so
    // kappa = 2 sin(45) / sqrt(200) = 0.1 and length = d theta / sin(theta) = 5 pi.
    const auto a = arcThrough(at(0, 0, 0), {10, 10});
    ASSERT_TRUE(a.has_value());
    EXPECT_NEAR(a->kappa, 0.1, 1e-12);
    EXPECT_NEAR(a->length, 5.0 * kPi, 1e-12);
    expectPose(a->end(), 10, 10, 90);  // ends turned by 2 theta
}

TEST(ArcThrough, PaperSingleArcByHand) {
    // Entry (40, 5) heading 90 deg, target (60, 125): v = (20, 120), theta = -atan(1/6),
    // kappa = 2 (-20) / 14800 = -1/370; length = sqrt(14800) * atan(1/6) * sqrt(37)
    // = 740 atan(1/6) = 122.210021 mm.
    const auto a = arcThrough(at(40, 5, 90), {60, 125});
    ASSERT_TRUE(a.has_value());
    EXPECT_NEAR(a->kappa, -1.0 / 370.0, 1e-15);
    EXPECT_NEAR(a->length, 740.0 * std::atan(1.0 / 6.0), 1e-10);
    EXPECT_NEAR(a->end().position.x(), 60.0, 1e-10);
    EXPECT_NEAR(a->end().position.y(), 125.0, 1e-10);
}

TEST(ArcThrough, IsTangentToTheStartHeading) {
    const Configuration q = at(3, -2, 37);
    const auto a = arcThrough(q, {20, 15});
    ASSERT_TRUE(a.has_value());
    const double h = 1e-6;
    const Eigen::Vector2d velocity = (a->pointAt(h).position - q.position) / h;
    EXPECT_NEAR(velocity.x(), std::cos(q.angle_rad), 1e-6);
    EXPECT_NEAR(velocity.y(), std::sin(q.angle_rad), 1e-6);
    EXPECT_NEAR((a->end().position - Eigen::Vector2d(20, 15)).norm(), 0.0, 1e-12);
}

TEST(ArcThrough, StraightAheadHasZeroCurvature) {
    const auto a = arcThrough(at(0, 0, 90), {0, 50});
    ASSERT_TRUE(a.has_value());
    EXPECT_NEAR(a->kappa, 0.0, 1e-17);  // cos(90 deg) is not exactly 0
    EXPECT_NEAR(a->length, 50.0, 1e-12);
}

TEST(ArcThrough, RejectsPointsBehindAbeamOrAtTheStart) {
    EXPECT_FALSE(arcThrough(at(0, 0, 0), {-1, 0.5}).has_value());
    EXPECT_FALSE(arcThrough(at(0, 0, 0), {0, 5}).has_value());  // abeam: a half turn
    EXPECT_FALSE(arcThrough(at(0, 0, 0), {0, 0}).has_value());
    EXPECT_TRUE(arcThrough(at(0, 0, 0), {1e-3, 5}).has_value());
}

TEST(ArcPath, LengthIsTheSum) {
    EXPECT_DOUBLE_EQ(pathLength({Arc{at(0, 0, 0), 0.0, 2.5}, Arc{at(2.5, 0, 0), 0.01, 4.0}}), 6.5);
}

}  // namespace
}  // namespace needlesteer
