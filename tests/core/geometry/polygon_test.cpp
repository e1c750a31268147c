#include "core/geometry/polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/geometry/segment.h"

namespace needlesteer {
namespace {

Polygon square() {
    return Polygon{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}};
}

TEST(Polygon, SignedAreaFollowsWinding) {
    EXPECT_DOUBLE_EQ(signedArea(square()), 100.0);
    EXPECT_DOUBLE_EQ(signedArea(Polygon{{{0, 0}, {0, 10}, {10, 10}, {10, 0}}}), -100.0);
}

TEST(Polygon, ContainsPoint) {
    EXPECT_TRUE(containsPoint(square(), {5, 5}));
    EXPECT_FALSE(containsPoint(square(), {15, 5}));
    const Polygon l{{{0, 0}, {10, 0}, {10, 2}, {2, 2}, {2, 10}, {0, 10}}};  // an L
    EXPECT_TRUE(containsPoint(l, {1, 9}));
    EXPECT_FALSE(containsPoint(l, {5, 5}));
    EXPECT_DOUBLE_EQ(distanceToBoundary(l, {5, 5}), 3.0);
}

TEST(Polygon, SimpleOnesPass) {
    EXPECT_FALSE(simplePolygonProblem(square()).has_value());
    EXPECT_FALSE(simplePolygonProblem(Polygon{{{0, 0}, {10, 0}, {5, 1}}}).has_value());
}

TEST(Polygon, DetectsEveryKindOfDegeneracy) {
    EXPECT_NE(simplePolygonProblem(Polygon{{{0, 0}, {1, 1}}})->find("at least 3"),
              std::string::npos);
    EXPECT_NE(simplePolygonProblem(Polygon{{{0, 0}, {10, 0}, {10, 0}, {0, 10}}})->find("coincide"),
              std::string::npos);
    EXPECT_NE(simplePolygonProblem(Polygon{{{0, 0}, {10, 10}, {10, 0}, {0, 10}}})
                  ->find("self-intersecting"),
              std::string::npos);  // bow tie
    // A vertex touching a non-adjacent edge is not simple either.
    EXPECT_NE(simplePolygonProblem(Polygon{{{0, 0}, {10, 0}, {10, 10}, {5, 0}, {0, 10}}})
                  ->find("intersect"),
              std::string::npos);
    EXPECT_NE(simplePolygonProblem(Polygon{{{0, 0}, {10, 0}, {5, 0}}})->find("folds back"),
              std::string::npos);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_NE(simplePolygonProblem(Polygon{{{0, 0}, {10, 0}, {nan, 5}}})->find("not finite"),
              std::string::npos);
}

TEST(Segment, DistancesByHand) {
    EXPECT_DOUBLE_EQ(distancePointToSegment({5, 3}, {0, 0}, {10, 0}), 3.0);
    EXPECT_DOUBLE_EQ(distancePointToSegment({13, 4}, {0, 0}, {10, 0}), 5.0);
    EXPECT_DOUBLE_EQ(distanceSegmentToSegment({0, 0}, {10, 0}, {3, 2}, {8, 7}), 2.0);
    EXPECT_DOUBLE_EQ(distanceSegmentToSegment({0, 0}, {10, 0}, {5, -1}, {5, 1}), 0.0);
    EXPECT_TRUE(segmentsIntersect({0, 0}, {10, 0}, {10, 0}, {12, 5}));  // touching ends
    EXPECT_TRUE(segmentsIntersect({0, 0}, {10, 0}, {4, 0}, {12, 0}));   // collinear overlap
    EXPECT_FALSE(segmentsIntersect({0, 0}, {10, 0}, {11, 0}, {12, 0}));
}

}  // namespace
}  // namespace needlesteer
