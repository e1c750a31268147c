#include "core/geometry/arc.h"

#include <cmath>

#include "core/common/angles.h"

namespace needlesteer {
namespace {

// sin(x) / x, accurate near 0 where the quotient would lose digits.
double sinc(double x) {
    if (std::abs(x) < 1e-4) {
        const double x2 = x * x;
        return 1.0 - x2 / 6.0 + x2 * x2 / 120.0;
    }
    return std::sin(x) / x;
}

// x / sin(x), for the arc length d * theta / sin(theta) of arcThrough.
double inverseSinc(double x) {
    return 1.0 / sinc(x);
}

constexpr double kStraightSagittaMm = 1e-7;

}  // namespace

Configuration Arc::pointAt(double s) const {
    const double half_turn = 0.5 * kappa * s;
    const double chord = s * sinc(half_turn);
    const double mid_angle = start.angle_rad + half_turn;
    Configuration q;
    q.position = start.position + chord * Eigen::Vector2d(std::cos(mid_angle), std::sin(mid_angle));
    q.angle_rad = wrapAngle(start.angle_rad + kappa * s);
    return q;
}

bool isNearlyStraight(const Arc& arc, double* sagitta_bound) {
    // The sagitta R (1 - cos(sweep / 2)) never exceeds length^2 |kappa| / 8.
    const double bound = arc.length * arc.length * std::abs(arc.kappa) / 8.0;
    if (sagitta_bound != nullptr) {
        *sagitta_bound = bound;
    }
    return bound < kStraightSagittaMm;
}

ArcCircle arcCircle(const Arc& arc) {
    ArcCircle c;
    const double phi = arc.start.angle_rad;
    const Eigen::Vector2d normal(-std::sin(phi), std::cos(phi));  // towards +kappa's centre
    c.radius = 1.0 / std::abs(arc.kappa);
    c.center = arc.start.position + normal / arc.kappa;
    c.start_angle = arc.kappa > 0.0 ? phi - 0.5 * kPi : phi + 0.5 * kPi;
    c.sweep = arc.sweep();
    return c;
}

bool ArcCircle::spans(double angle) const {
    constexpr double kTwoPi = 2.0 * kPi;
    if (std::abs(sweep) >= kTwoPi) {
        return true;
    }
    double delta = sweep >= 0.0 ? angle - start_angle : start_angle - angle;
    delta = std::fmod(delta, kTwoPi);
    if (delta < 0.0) {
        delta += kTwoPi;
    }
    constexpr double kTolerance = 1e-12;
    return delta <= std::abs(sweep) + kTolerance || delta >= kTwoPi - kTolerance;
}

BoundingBox Arc::boundingBox() const {
    BoundingBox box;
    box.extend(start.position);
    box.extend(end().position);
    double sagitta = 0.0;
    if (isNearlyStraight(*this, &sagitta)) {
        return box.inflated(sagitta);
    }
    const ArcCircle c = arcCircle(*this);
    for (int k = 0; k < 4; ++k) {
        const double a = 0.5 * kPi * k;
        if (c.spans(a)) {
            box.extend(c.center + c.radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
        }
    }
    return box;
}

bool arcThroughShape(const Configuration& from, const Eigen::Vector2d& point, double* kappa,
                     double* length) {
    const Eigen::Vector2d v = point - from.position;
    const double d2 = v.squaredNorm();
    if (d2 <= 0.0) {
        return false;
    }
    const double c = std::cos(from.angle_rad);
    const double s = std::sin(from.angle_rad);
    const double forward = c * v.x() + s * v.y();
    if (forward <= 0.0) {
        return false;  // behind or abeam: the arc would turn by pi or more
    }
    const double cross = c * v.y() - s * v.x();  // d sin(theta)
    const double theta = std::atan2(cross, forward);
    *kappa = 2.0 * cross / d2;  // 2 sin(theta) / d
    *length = std::sqrt(d2) * inverseSinc(theta);
    return true;
}

std::optional<Arc> arcThrough(const Configuration& from, const Eigen::Vector2d& point) {
    Arc arc;
    arc.start = from;
    if (!arcThroughShape(from, point, &arc.kappa, &arc.length)) {
        return std::nullopt;
    }
    return arc;
}

double pathLength(const std::vector<Arc>& arcs) {
    double total = 0.0;
    for (const Arc& a : arcs) {
        total += a.length;
    }
    return total;
}

}  // namespace needlesteer
