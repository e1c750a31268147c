#include "core/planning/validity_checker.h"

#include <algorithm>
#include <limits>

#include "core/geometry/clearance.h"
#include "core/geometry/polygon.h"

namespace needlesteer {
namespace {

// Touching is never valid, even with a zero margin.
constexpr double kMinimumClearanceMm = 1e-9;

}  // namespace

StateValidityChecker::StateValidityChecker(Workspace workspace, std::vector<Obstacle> obstacles,
                                           double margin_mm)
    : workspace_(std::move(workspace)),
      obstacles_(std::move(obstacles)),
      margin_mm_(margin_mm),
      required_mm_(std::max(margin_mm, kMinimumClearanceMm)) {
    for (const Obstacle& o : obstacles_) {
        obstacle_boxes_.push_back(boundingBox(o));
    }
    const auto& v = workspace_.polygon.vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
        BoundingBox box;
        box.extend(v[i]);
        box.extend(v[(i + 1) % v.size()]);
        border_edge_boxes_.push_back(box);
    }
}

bool StateValidityChecker::isValid(const Eigen::Vector2d& p) const {
    return borderClearance(p) >= required_mm_ && obstacleClearance(p) >= required_mm_;
}

double StateValidityChecker::obstacleClearance(const Eigen::Vector2d& p, int* nearest) const {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < obstacles_.size(); ++i) {
        const double c = needlesteer::clearance(p, obstacles_[i]);
        if (c < best) {
            best = c;
            if (nearest != nullptr) {
                *nearest = static_cast<int>(i);
            }
        }
    }
    return best;
}

double StateValidityChecker::borderClearance(const Eigen::Vector2d& p) const {
    return needlesteer::borderClearance(p, workspace_);
}

double StateValidityChecker::clearance(const Arc& arc) const {
    double best = needlesteer::borderClearance(arc, workspace_);
    for (const Obstacle& o : obstacles_) {
        best = std::min(best, needlesteer::clearance(arc, o));
    }
    return best;
}

bool ArcMotionValidator::checkMotion(const Arc& arc) const {
    const StateValidityChecker& c = checker_;
    const double required = c.required_mm_;
    const BoundingBox reach = arc.boundingBox().inflated(required);
    for (std::size_t i = 0; i < c.obstacles_.size(); ++i) {
        // Boxes apart by more than the margin along an axis: the shapes are too.
        if (reach.overlaps(c.obstacle_boxes_[i]) && clearance(arc, c.obstacles_[i]) < required) {
            return false;
        }
    }
    // Inside the workspace: the start is inside and no border edge comes within the margin.
    if (needlesteer::borderClearance(arc.start.position, c.workspace_) < required) {
        return false;
    }
    const auto& v = c.workspace_.polygon.vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (reach.overlaps(c.border_edge_boxes_[i]) &&
            distanceArcToSegment(arc, v[i], v[(i + 1) % v.size()]) < required) {
            return false;
        }
    }
    return true;
}

double pathClearance(const StateValidityChecker& checker, const std::vector<Arc>& arcs) {
    double best = std::numeric_limits<double>::infinity();
    for (const Arc& a : arcs) {
        best = std::min(best, checker.clearance(a));
    }
    return best;
}

}  // namespace needlesteer
