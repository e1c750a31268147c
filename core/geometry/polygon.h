#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/geometry/bounding_box.h"
#include "core/geometry/shapes.h"

// Simple polygons of the plane frame (obstacles and the workspace), either winding.
namespace needlesteer {

// Shoelace area, positive when the vertices turn from +x towards +y.
double signedArea(const Polygon& polygon);

// Crossing-number point-in-polygon test. Points exactly on an edge may go either way: callers
// that care (clearance) look at the distance to the edges as well.
bool containsPoint(const Polygon& polygon, const Eigen::Vector2d& p);

// Distance from p to the polygon's boundary (its edges).
double distanceToBoundary(const Polygon& polygon, const Eigen::Vector2d& p);

BoundingBox boundingBox(const Polygon& polygon);

// Why `polygon` is not a simple polygon with positive area, or nullopt when it is: fewer than
// three vertices, non-finite coordinates, coinciding consecutive vertices, zero area, or two
// edges that cross, touch or overlap. The message counts vertices and edges from 0; edge i
// joins vertex i to vertex i+1.
std::optional<std::string> simplePolygonProblem(const Polygon& polygon);

}  // namespace needlesteer
