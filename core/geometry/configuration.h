#pragma once

#include <cmath>

#include <Eigen/Core>

namespace needlesteer {

// The needle tip configuration q = (x, y, phi) of the paper's section IV-A, in the plane
// frame: millimetres, x right, y down; phi in radians from +x towards +y.
struct Configuration {
    Eigen::Vector2d position{0.0, 0.0};
    double angle_rad = 0.0;

    Eigen::Vector2d heading() const { return {std::cos(angle_rad), std::sin(angle_rad)}; }
};

// Exact equality (the scenario writer's round trip is exact); use a tolerance elsewhere.
inline bool operator==(const Configuration& a, const Configuration& b) {
    return a.position == b.position && a.angle_rad == b.angle_rad;
}
inline bool operator!=(const Configuration& a, const Configuration& b) {
    return !(a == b);
}

}  // namespace needlesteer
