#include "core/geometry/clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/polygon.h"
#include "core/geometry/segment.h"

namespace needlesteer {
namespace {

// Radii beyond this are handled as the chord (inflated by the sagitta): the circle form would
// subtract numbers of this size and lose more than the sagitta bound.
constexpr double kLargeRadiusMm = 1e7;

// Whether the arc is treated as its chord; sets the conservative inflation.
bool useChord(const Arc& arc, double* inflation) {
    if (isNearlyStraight(arc, inflation)) {
        return true;
    }
    return std::abs(arc.kappa) * kLargeRadiusMm < 1.0;
}

double polarAngle(const Eigen::Vector2d& v) {
    return std::atan2(v.y(), v.x());
}

// Minimum over the polygon's edges of the arc-to-edge distance.
double distanceArcToEdges(const Arc& arc, const Polygon& polygon) {
    const auto& v = polygon.vertices;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < v.size() && best > 0.0; ++i) {
        best = std::min(best, distanceArcToSegment(arc, v[i], v[(i + 1) % v.size()]));
    }
    return best;
}

}  // namespace

double distanceArcToPoint(const Arc& arc, const Eigen::Vector2d& p) {
    const Eigen::Vector2d p0 = arc.start.position;
    const Eigen::Vector2d p1 = arc.end().position;
    double inflation = 0.0;
    if (useChord(arc, &inflation)) {
        return std::max(0.0, distancePointToSegment(p, p0, p1) - inflation);
    }
    const ArcCircle c = arcCircle(arc);
    double best = std::min((p - p0).norm(), (p - p1).norm());
    const Eigen::Vector2d v = p - c.center;
    const double r = v.norm();
    if (r <= 0.0) {
        return std::min(best, c.radius);
    }
    if (c.spans(polarAngle(v))) {
        best = std::min(best, std::abs(r - c.radius));
    }
    return best;
}

double distanceArcToSegment(const Arc& arc, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d p0 = arc.start.position;
    const Eigen::Vector2d p1 = arc.end().position;
    double inflation = 0.0;
    if (useChord(arc, &inflation)) {
        return std::max(0.0, distanceSegmentToSegment(p0, p1, a, b) - inflation);
    }
    const Eigen::Vector2d d = b - a;
    const double len = d.norm();
    if (len <= 0.0) {
        return distanceArcToPoint(arc, a);
    }
    const ArcCircle c = arcCircle(arc);
    const Eigen::Vector2d dir = d / len;
    const Eigen::Vector2d normal(-dir.y(), dir.x());

    // Crossings of the segment's line with the circle, in the line's own frame: the centre is
    // at (t0, h); the crossings are at t0 -+ w with w = sqrt(R^2 - h^2).
    const Eigen::Vector2d ac = c.center - a;
    const double t0 = ac.dot(dir);
    const double h = ac.dot(normal);
    if (std::abs(h) <= c.radius) {
        const double w = std::sqrt((c.radius - std::abs(h)) * (c.radius + std::abs(h)));
        for (const double t : {t0 - w, t0 + w}) {
            if (t >= 0.0 && t <= len && c.spans(polarAngle(a + t * dir - c.center))) {
                return 0.0;
            }
        }
    }

    // No crossing: the closest pair involves an end point, or the arc point whose radius is
    // along the segment's normal and whose foot falls inside the segment.
    double best = std::min({distanceArcToPoint(arc, a), distanceArcToPoint(arc, b),
                            distancePointToSegment(p0, a, b), distancePointToSegment(p1, a, b)});
    for (const double side : {-1.0, 1.0}) {
        const Eigen::Vector2d radial = side * normal;
        if (!c.spans(polarAngle(radial))) {
            continue;
        }
        const Eigen::Vector2d q = c.center + c.radius * radial;
        const double t = (q - a).dot(dir);
        if (t > 0.0 && t < len) {
            best = std::min(best, std::abs((q - a).dot(normal)));
        }
    }
    return best;
}

double clearance(const Eigen::Vector2d& p, const Obstacle& obstacle) {
    if (const auto* circle = std::get_if<Circle>(&obstacle.shape)) {
        return (p - circle->center).norm() - circle->radius;
    }
    const auto& polygon = std::get<Polygon>(obstacle.shape);
    const double d = distanceToBoundary(polygon, p);
    return containsPoint(polygon, p) ? -d : d;
}

double clearance(const Arc& arc, const Obstacle& obstacle) {
    if (const auto* circle = std::get_if<Circle>(&obstacle.shape)) {
        return distanceArcToPoint(arc, circle->center) - circle->radius;
    }
    const auto& polygon = std::get<Polygon>(obstacle.shape);
    const double d = distanceArcToEdges(arc, polygon);
    if (d <= 0.0) {
        return 0.0;
    }
    // The arc meets no edge, so it lies wholly inside or wholly outside: its start says which.
    return containsPoint(polygon, arc.start.position) ? -d : d;
}

double borderClearance(const Eigen::Vector2d& p, const Workspace& workspace) {
    const double d = distanceToBoundary(workspace.polygon, p);
    return containsPoint(workspace.polygon, p) ? d : -d;
}

double borderClearance(const Arc& arc, const Workspace& workspace) {
    const double d = distanceArcToEdges(arc, workspace.polygon);
    if (d <= 0.0) {
        return 0.0;
    }
    return containsPoint(workspace.polygon, arc.start.position) ? d : -d;
}

BoundingBox boundingBox(const Obstacle& obstacle) {
    if (const auto* circle = std::get_if<Circle>(&obstacle.shape)) {
        BoundingBox box;
        box.extend(circle->center);
        return box.inflated(circle->radius);
    }
    return boundingBox(std::get<Polygon>(obstacle.shape));
}

}  // namespace needlesteer
