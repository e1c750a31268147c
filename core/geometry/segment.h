#pragma once

#include <Eigen/Core>

// Straight segments [a, b] of the plane frame: the edges of polygons and straight arcs.
namespace needlesteer {

double distancePointToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b);

// Whether the closed segments [a, b] and [c, d] share a point (touching and collinear
// overlap included).
bool segmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d);

// Exact minimum distance between two closed segments (0 when they intersect).
double distanceSegmentToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                const Eigen::Vector2d& c, const Eigen::Vector2d& d);

// z-component of (b - a) x (c - a): > 0 when c is on the +kappa side of a -> b.
inline double orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                          const Eigen::Vector2d& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

}  // namespace needlesteer
