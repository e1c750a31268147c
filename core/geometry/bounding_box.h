#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace needlesteer {

// Axis-aligned box; a cheap first test before the exact clearance computations.
struct BoundingBox {
    Eigen::Vector2d min{std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::infinity()};
    Eigen::Vector2d max{-std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};

    void extend(const Eigen::Vector2d& p) {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    BoundingBox inflated(double by) const {
        BoundingBox b = *this;
        b.min.array() -= by;
        b.max.array() += by;
        return b;
    }
    bool overlaps(const BoundingBox& o) const {
        return min.x() <= o.max.x() && o.min.x() <= max.x() && min.y() <= o.max.y() &&
               o.min.y() <= max.y();
    }
    bool contains(const Eigen::Vector2d& p) const {
        return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
    }
    // Distance from p to the box (0 inside): a lower bound of the distance to anything in it.
    double distanceTo(const Eigen::Vector2d& p) const {
        const double dx = std::max({min.x() - p.x(), 0.0, p.x() - max.x()});
        const double dy = std::max({min.y() - p.y(), 0.0, p.y() - max.y()});
        return std::hypot(dx, dy);
    }
};

}  // namespace needlesteer
