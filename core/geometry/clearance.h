#pragma once

#include <Eigen/Core>

#include "core/geometry/arc.h"
#include "core/geometry/shapes.h"

// Exact clearances between the needle path and the workspace (section IV-A: the path must
// avoid the obstacles and stay in the workspace). Every function is exact up to rounding, or
// conservative (never larger than the true value) where an almost straight arc is replaced
// by its chord, by at most 1e-7 mm, or ~1 um for radii over 1e7 mm.
//
// Signed clearance convention: > 0 free, by that distance; 0 touching or crossing a
// boundary; < 0 inside an obstacle (or outside the workspace), by the distance to the
// boundary for points and polygons, and by radius - distance to centre for circles.
namespace needlesteer {

// Exact minimum distance from the arc to a point.
double distanceArcToPoint(const Arc& arc, const Eigen::Vector2d& p);

// Exact minimum distance from the arc to the closed segment [a, b]; 0 when they meet. The
// closest pair is at an end point of one of them, or at the interior point of the arc whose
// radius is normal to the segment (the only place where both tangents are perpendicular to
// the connecting line), which is why a thin polygon corner cannot slip between samples.
double distanceArcToSegment(const Arc& arc, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

double clearance(const Eigen::Vector2d& p, const Obstacle& obstacle);
double clearance(const Arc& arc, const Obstacle& obstacle);

// Distance to the workspace border, positive inside the workspace and negative outside.
double borderClearance(const Eigen::Vector2d& p, const Workspace& workspace);
double borderClearance(const Arc& arc, const Workspace& workspace);

BoundingBox boundingBox(const Obstacle& obstacle);

}  // namespace needlesteer
