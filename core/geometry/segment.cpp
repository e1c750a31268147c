#include "core/geometry/segment.h"

#include <algorithm>

namespace needlesteer {
namespace {

// For c known to be collinear with [a, b]: whether it lies within the segment's box.
bool onSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return c.x() >= std::min(a.x(), b.x()) && c.x() <= std::max(a.x(), b.x()) &&
           c.y() >= std::min(a.y(), b.y()) && c.y() <= std::max(a.y(), b.y());
}

int sign(double v) {
    return (v > 0.0) - (v < 0.0);
}

}  // namespace

double distancePointToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    if (len2 <= 0.0) {
        return (p - a).norm();
    }
    const double u = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
    return (p - (a + u * ab)).norm();
}

bool segmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
    const int o1 = sign(orientation(a, b, c));
    const int o2 = sign(orientation(a, b, d));
    const int o3 = sign(orientation(c, d, a));
    const int o4 = sign(orientation(c, d, b));
    if (o1 != o2 && o3 != o4) {
        return true;
    }
    return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
           (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
}

double distanceSegmentToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
    if (segmentsIntersect(a, b, c, d)) {
        return 0.0;
    }
    // Disjoint segments are closest at an end point of one of them.
    return std::min({distancePointToSegment(a, c, d), distancePointToSegment(b, c, d),
                     distancePointToSegment(c, a, b), distancePointToSegment(d, a, b)});
}

}  // namespace needlesteer
