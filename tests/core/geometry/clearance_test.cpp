#include "core/geometry/clearance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/common/angles.h"
#include "core/geometry/polygon.h"
#include "core/geometry/segment.h"

namespace needlesteer {
namespace {

Configuration at(double x, double y, double deg) {
    Configuration q;
    q.position = {x, y};
    q.angle_rad = degToRad(deg);
    return q;
}

// The quarter circle of radius 10 about (0, 10), from (0, 0) heading +x to (10, 10).
Arc quarter() {
    return Arc{at(0, 0, 0), 0.1, 5.0 * kPi};
}

Obstacle circle(double x, double y, double r) {
    return Obstacle{"c", Circle{{x, y}, r}};
}
Obstacle polygon(std::vector<Eigen::Vector2d> v) {
    return Obstacle{"p", Polygon{std::move(v)}};
}

TEST(ArcClearance, ArcToPointByHand) {
    EXPECT_NEAR(distanceArcToPoint(quarter(), {0, 10}), 10.0, 1e-12);   // the centre
    EXPECT_NEAR(distanceArcToPoint(quarter(), {20, 10}), 10.0, 1e-12);  // radially outside
    EXPECT_NEAR(distanceArcToPoint(quarter(), {3, 7}), 10.0 - std::hypot(3, 3), 1e-12);
    EXPECT_NEAR(distanceArcToPoint(quarter(), {0, -5}), 5.0, 1e-12);  // beyond the start
    // (-5, 0) looks at the circle outside the arc's span: the start point is closest.
    EXPECT_NEAR(distanceArcToPoint(quarter(), {-5, 0}), 5.0, 1e-12);
    EXPECT_NEAR(distanceArcToPoint(quarter(), {10, 14}), 4.0, 1e-12);  // beyond the end
}

TEST(ArcClearance, ArcToSegmentByHand) {
    // The vertical line x = 12 is closest to the arc's end region, at (10, 10): 2 mm.
    EXPECT_NEAR(distanceArcToSegment(quarter(), {12, 0}, {12, 20}), 2.0, 1e-12);
    // The interior critical point: the segment y = -3 .. the arc's start (0, 0) is closest.
    EXPECT_NEAR(distanceArcToSegment(quarter(), {-5, -3}, {5, -3}), 3.0, 1e-12);
    // A chord-like segment on x - y = 3 (9.19 from the centre, < 10) crosses the arc twice,
    // at (3.72, 0.72) and (9.28, 6.28): 0.
    EXPECT_EQ(distanceArcToSegment(quarter(), {2, -1}, {12, 9}), 0.0);
    // The line x - y = 10 is 20/sqrt(2) = 14.142 from the centre along the -45 deg radius,
    // which the arc spans: the closest arc point is interior, (7.07, 2.93), at 4.142.
    EXPECT_NEAR(distanceArcToSegment(quarter(), {5, -5}, {20, 10}), 20.0 / std::sqrt(2.0) - 10.0,
                1e-12);
    // The line x + y = 30 faces the +45 deg radius, outside the span: the arc's end (10, 10)
    // is closest, at 10 / sqrt(2).
    EXPECT_NEAR(distanceArcToSegment(quarter(), {10, 20}, {20, 10}), 10.0 / std::sqrt(2.0), 1e-12);
    // Crossing the arc: 0.
    EXPECT_EQ(distanceArcToSegment(quarter(), {5, 0}, {5, 5}), 0.0);
}

TEST(ArcClearance, StraightArcToSegment) {
    const Arc line{at(0, 0, 0), 0.0, 10.0};
    EXPECT_NEAR(distanceArcToSegment(line, {5, 3}, {5, 8}), 3.0, 1e-12);
    EXPECT_EQ(distanceArcToSegment(line, {5, -3}, {5, 8}), 0.0);
}

TEST(ArcClearance, CircleObstacle) {
    EXPECT_NEAR(clearance(quarter(), circle(20, 10, 3)), 7.0, 1e-12);
    EXPECT_NEAR(clearance(quarter(), circle(0, 10, 4)), 6.0, 1e-12);
    EXPECT_LT(clearance(quarter(), circle(7, 3, 1)), 0.0);  // the arc runs through it
    EXPECT_NEAR(clearance(Eigen::Vector2d(0, 0), circle(3, 4, 2)), 3.0, 1e-12);
}

TEST(ArcClearance, ThinPolygonCornerIsNeverMissed) {
    // A spike 0.01 mm wide pokes across the quarter arc near 45 deg, between two 1 mm samples.
    const Obstacle spike = polygon({{30, -20}, {30.01, -20}, {7.03, 2.95}});
    const Arc a = quarter();
    double sampled = std::numeric_limits<double>::infinity();
    for (double s = 0.0; s <= a.length; s += 1.0) {
        sampled = std::min(sampled, clearance(a.pointAt(s).position, spike));
    }
    EXPECT_GT(sampled, 0.0) << "1 mm samples all miss the spike";
    EXPECT_EQ(clearance(a, spike), 0.0) << "the exact check does not";
    // Just short of the arc, the spike's tip is at its exact distance.
    const Obstacle short_spike = polygon({{30, -20}, {30.01, -20}, {7.5, 2.5}});
    EXPECT_NEAR(clearance(a, short_spike), std::hypot(7.5, 7.5) - 10.0, 1e-9);
}

TEST(ArcClearance, ArcInsideAPolygonIsNegative) {
    const Obstacle big = polygon({{-50, -50}, {50, -50}, {50, 50}, {-50, 50}});
    EXPECT_LT(clearance(quarter(), big), 0.0);
    const Obstacle away = polygon({{20, 0}, {30, 0}, {30, 5}, {20, 5}});
    // Closest to the corner (20, 5), which the arc faces at polar angle -14 deg: the distance
    // is |(20, 5) - (0, 10)| - 10 = sqrt(425) - 10.
    EXPECT_NEAR(clearance(quarter(), away), std::sqrt(425.0) - 10.0, 1e-12);
}

TEST(ArcClearance, WorkspaceBorder) {
    const Workspace w = Workspace::rect(0, 0, 100, 100);
    EXPECT_NEAR(borderClearance(Arc{at(50, 50, 0), 0.0, 30.0}, w), 20.0, 1e-12);
    EXPECT_EQ(borderClearance(Arc{at(50, 50, 0), 0.0, 60.0}, w), 0.0);   // leaves
    EXPECT_LT(borderClearance(Arc{at(150, 50, 0), 0.0, 10.0}, w), 0.0);  // outside
    EXPECT_NEAR(borderClearance(Eigen::Vector2d(10, 30), w), 10.0, 1e-12);
    EXPECT_NEAR(borderClearance(Eigen::Vector2d(-3, 50), w), -3.0, 1e-12);
    // A quarter circle about (50, 60) from (50, 50): its bottom... stays 40 from the right.
    EXPECT_NEAR(borderClearance(Arc{at(50, 50, 0), 0.1, 5.0 * kPi}, w), 40.0, 1e-12);
}

TEST(ArcClearance, NearlyStraightArcsAreConservativeByAtMostAMicrometre) {
    for (const double kappa : {1e-9, -3e-8, 2e-7}) {
        const Arc a{at(0, 0, 10), kappa, 150.0};
        const Eigen::Vector2d p(75, 20);
        double sampled = std::numeric_limits<double>::infinity();
        for (int k = 0; k <= 150000; ++k) {
            sampled = std::min(sampled, (a.pointAt(a.length * k / 150000.0).position - p).norm());
        }
        const double exact = distanceArcToPoint(a, p);
        EXPECT_LE(exact, sampled + 1e-9) << kappa;
        EXPECT_GE(exact, sampled - 1e-3 - 1e-6) << kappa;  // 1 um sample spacing + bound
    }
}

// Property: on random arcs and segments, the exact distances never exceed a dense sampling
// and are within the sampling's resolution of it.
TEST(ArcClearance, AgreesWithDenseSamplingOnRandomCases) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int c = 0; c < 300; ++c) {
        const Arc a{at(20 * u(rng), 20 * u(rng), 180 * u(rng)), 0.2 * u(rng),
                    5 + 25 * (1 + u(rng))};
        const Eigen::Vector2d s0(30 * u(rng), 30 * u(rng));
        const Eigen::Vector2d s1(30 * u(rng), 30 * u(rng));
        const int n = 20000;
        double to_segment = std::numeric_limits<double>::infinity();
        double to_point = std::numeric_limits<double>::infinity();
        for (int k = 0; k <= n; ++k) {
            const Eigen::Vector2d p = a.pointAt(a.length * k / n).position;
            to_segment = std::min(to_segment, distancePointToSegment(p, s0, s1));
            to_point = std::min(to_point, (p - s0).norm());
        }
        const double step = a.length / n;
        const double exact_segment = distanceArcToSegment(a, s0, s1);
        const double exact_point = distanceArcToPoint(a, s0);
        EXPECT_LE(exact_segment, to_segment + 1e-9) << c;
        EXPECT_GE(exact_segment, to_segment - step) << c;
        EXPECT_LE(exact_point, to_point + 1e-9) << c;
        EXPECT_GE(exact_point, to_point - step) << c;
    }
}

}  // namespace
}  // namespace needlesteer
