#pragma once

#include <cmath>

// Internally every angle is in radians; degrees appear only at user-facing surfaces
// (scenario files, command-line output, the console), as docs/architecture.md, "Frames and units",
// says.
namespace needlesteer {

inline constexpr double kPi = 3.14159265358979323846;

constexpr double degToRad(double deg) {
    return deg * kPi / 180.0;
}
constexpr double radToDeg(double rad) {
    return rad * 180.0 / kPi;
}

// Wraps an angle to (-pi, pi].
inline double wrapAngle(double rad) {
    double a = std::fmod(rad + kPi, 2.0 * kPi);
    if (a <= 0.0) {
        a += 2.0 * kPi;
    }
    return a - kPi;
}

}  // namespace needlesteer
