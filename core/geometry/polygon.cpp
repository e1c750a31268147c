#include "core/geometry/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/segment.h"

namespace needlesteer {

double signedArea(const Polygon& polygon) {
    const auto& v = polygon.vertices;
    double twice = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const auto& a = v[i];
        const auto& b = v[(i + 1) % v.size()];
        twice += a.x() * b.y() - b.x() * a.y();
    }
    return 0.5 * twice;
}

bool containsPoint(const Polygon& polygon, const Eigen::Vector2d& p) {
    const auto& v = polygon.vertices;
    bool inside = false;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
        const bool straddles = (v[i].y() > p.y()) != (v[j].y() > p.y());
        if (straddles) {
            const double x_cross =
                v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y());
            if (p.x() < x_cross) {
                inside = !inside;
            }
        }
    }
    return inside;
}

double distanceToBoundary(const Polygon& polygon, const Eigen::Vector2d& p) {
    const auto& v = polygon.vertices;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < v.size(); ++i) {
        best = std::min(best, distancePointToSegment(p, v[i], v[(i + 1) % v.size()]));
    }
    return best;
}

BoundingBox boundingBox(const Polygon& polygon) {
    BoundingBox box;
    for (const auto& p : polygon.vertices) {
        box.extend(p);
    }
    return box;
}

std::optional<std::string> simplePolygonProblem(const Polygon& polygon) {
    const auto& v = polygon.vertices;
    const std::size_t n = v.size();
    if (n < 3) {
        return "a polygon needs at least 3 vertices, got " + std::to_string(n);
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(v[i].x()) || !std::isfinite(v[i].y())) {
            return "vertex " + std::to_string(i) + " is not finite";
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (v[i] == v[(i + 1) % n]) {
            return "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
                   " coincide (degenerate edge)";
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        const auto& a = v[i];
        const auto& b = v[(i + 1) % n];
        for (std::size_t j = i + 1; j < n; ++j) {
            const auto& c = v[j];
            const auto& d = v[(j + 1) % n];
            const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
            if (!adjacent) {
                if (segmentsIntersect(a, b, c, d)) {
                    return "edges " + std::to_string(i) + " and " + std::to_string(j) +
                           " intersect (self-intersecting polygon)";
                }
                continue;
            }
            // Adjacent edges share one vertex; they must not fold back onto each other.
            const auto& shared = (j == i + 1) ? b : a;
            const auto& p = (j == i + 1) ? a : b;
            const auto& q = (j == i + 1) ? d : c;
            if (orientation(p, shared, q) == 0.0 && (p - shared).dot(q - shared) > 0.0) {
                return "edges " + std::to_string(i) + " and " + std::to_string(j) +
                       " overlap (the polygon folds back on itself)";
            }
        }
    }
    // A simple polygon can still be too thin to have an area worth the name.
    const BoundingBox box = boundingBox(polygon);
    const double scale = std::max((box.max - box.min).maxCoeff(), 1e-300);
    if (std::abs(signedArea(polygon)) <= 1e-12 * scale * scale) {
        return "the polygon has zero area (degenerate)";
    }
    return std::nullopt;
}

}  // namespace needlesteer
