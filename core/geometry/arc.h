#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/bounding_box.h"
#include "core/geometry/configuration.h"

// The needle's path primitive (section II): under the unicycle model the tip moves along a
// circular arc of constant signed curvature kappa, dphi/ds = kappa, from a start
// configuration. kappa = 0 is a straight segment; positive kappa turns from +x towards +y.
namespace needlesteer {

struct Arc {
    Configuration start;
    double kappa = 0.0;   // signed curvature, 1/mm
    double length = 0.0;  // arc length, mm (>= 0)

    // The exact tip configuration after `s` mm along the arc (s may exceed `length`).
    // Uses the chord form p(s) = p0 + s sinc(kappa s / 2) (cos, sin)(phi0 + kappa s / 2), which
    // is exact for every kappa and stays accurate as kappa -> 0, where 1/kappa would not.
    Configuration pointAt(double s) const;
    Configuration end() const { return pointAt(length); }

    // Signed turning angle kappa * length (radians).
    double sweep() const { return kappa * length; }

    // Tight axis-aligned box around the arc (end points plus the circle's extreme points the
    // arc passes through).
    BoundingBox boundingBox() const;
};

// Circle form of an arc with kappa != 0: centre, radius and the polar angle (seen from the
// centre) of the start point; the polar angle of the point at s is start_angle + kappa * s.
struct ArcCircle {
    Eigen::Vector2d center{0.0, 0.0};
    double radius = 0.0;
    double start_angle = 0.0;
    double sweep = 0.0;  // signed, radians

    // Whether the polar angle `angle` lies on the swept part of the circle.
    bool spans(double angle) const;
};
ArcCircle arcCircle(const Arc& arc);

// Deviation of an arc from its chord (sagitta) below which it is treated as the chord in the
// distance computations, made conservative by subtracting this bound (1e-7 mm).
bool isNearlyStraight(const Arc& arc, double* sagitta_bound = nullptr);

// The Arc-based RRT extension (the paper's reference [3]): the unique arc tangent to `from`'s
// heading that passes through `point`. With d the distance to the point and theta the signed
// angle from the heading to the point, kappa = 2 sin(theta) / d and length = d theta / sin(theta).
// nullopt when the point is not strictly in front (|theta| >= pi/2) or coincides with `from`.
std::optional<Arc> arcThrough(const Configuration& from, const Eigen::Vector2d& point);

// Curvature and length of arcThrough without building the arc: cheap enough for the RRT's
// nearest-node scan. Returns false when the point is not strictly in front.
bool arcThroughShape(const Configuration& from, const Eigen::Vector2d& point, double* kappa,
                     double* length);

// A path is a chain of arcs, each starting where the previous one ends.
double pathLength(const std::vector<Arc>& arcs);

}  // namespace needlesteer
