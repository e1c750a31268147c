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

}  // namespace needlesteer
