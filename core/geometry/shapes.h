#pragma once

#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace needlesteer {

// Plane-frame shapes, millimetres. Polygons are simple (non self-intersecting), either
// winding, without a repeated closing vertex.
struct Circle {
    Eigen::Vector2d center{0.0, 0.0};
    double radius = 0.0;
};

struct Polygon {
    std::vector<Eigen::Vector2d> vertices;
};

struct Obstacle {
    std::string id;
    std::variant<Circle, Polygon> shape;
};

// The region the tip must stay inside. A rectangle is kept as such so that a scenario
// written back keeps the operator's form; `polygon` is always filled (the rectangle's four
// corners for a rect), so algorithms only ever read `polygon`.
struct Workspace {
    bool is_rect = false;
    Polygon polygon;

    static Workspace rect(double x_min, double y_min, double x_max, double y_max) {
        Workspace w;
        w.is_rect = true;
        w.polygon.vertices = {{x_min, y_min}, {x_max, y_min}, {x_max, y_max}, {x_min, y_max}};
        return w;
    }
};

// Exact equality, for the scenario round trip and the console's "changed?" checks.
inline bool operator==(const Circle& a, const Circle& b) {
    return a.center == b.center && a.radius == b.radius;
}
inline bool operator==(const Polygon& a, const Polygon& b) {
    return a.vertices == b.vertices;
}
inline bool operator==(const Obstacle& a, const Obstacle& b) {
    return a.id == b.id && a.shape == b.shape;
}
inline bool operator==(const Workspace& a, const Workspace& b) {
    return a.is_rect == b.is_rect && a.polygon == b.polygon;
}
inline bool operator!=(const Circle& a, const Circle& b) {
    return !(a == b);
}
inline bool operator!=(const Polygon& a, const Polygon& b) {
    return !(a == b);
}
inline bool operator!=(const Obstacle& a, const Obstacle& b) {
    return !(a == b);
}
inline bool operator!=(const Workspace& a, const Workspace& b) {
    return !(a == b);
}

}  // namespace needlesteer
