#include "core/geometry/biarc.h"

#include <cmath>

#include "core/common/angles.h"

namespace needlesteer {

std::optional<std::array<Arc, 2>> biarc(const Configuration& from, const Configuration& to) {
    const Eigen::Vector2d t0 = from.heading();
    const Eigen::Vector2d t1 = to.heading();
    const Eigen::Vector2d v = to.position - from.position;
    const double vv = v.squaredNorm();
    if (vv <= 0.0) {
        return std::nullopt;
    }
    const Eigen::Vector2d t = t0 + t1;
    const double vt = v.dot(t);
    // |v - d t|^2 = 4 d^2  <=>  2 (1 - t0.t1) d^2 + 2 (v.t) d - v.v = 0.
    const double a = 2.0 * (1.0 - t0.dot(t1));
    double d = 0.0;
    if (a < 1e-12) {
        if (vt <= 0.0) {
            return std::nullopt;  // parallel headings pointing away from each other
        }
        d = vv / (2.0 * vt);
    } else {
        d = (-vt + std::sqrt(vt * vt + a * vv)) / a;
    }
    if (!(d > 0.0) || !std::isfinite(d)) {
        return std::nullopt;
    }
    const Eigen::Vector2d junction = 0.5 * ((from.position + d * t0) + (to.position - d * t1));
    const auto first = arcThrough(from, junction);
    if (!first) {
        return std::nullopt;
    }
    const auto second = arcThrough(first->end(), to.position);
    if (!second) {
        return std::nullopt;
    }
    // The construction guarantees the end heading; a mismatch means a degenerate case.
    if (std::abs(wrapAngle(second->end().angle_rad - to.angle_rad)) > 1e-6) {
        return std::nullopt;
    }
    return std::array<Arc, 2>{*first, *second};
}

}  // namespace needlesteer
