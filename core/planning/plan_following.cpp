#include "core/planning/plan_following.h"

#include <algorithm>

namespace needlesteer {

std::vector<Arc> remainingArcsFrom(const Plan& plan, const Configuration& tip, double depth_mm) {
    std::vector<Arc> out;
    Configuration at = tip;
    double arc_start = plan.start_depth_mm;
    for (const Arc& a : plan.arcs) {
        const double arc_end = arc_start + a.length;
        if (arc_end > depth_mm) {
            Arc piece;
            piece.start = at;
            piece.kappa = a.kappa;
            piece.length = arc_end - std::max(arc_start, depth_mm);
            out.push_back(piece);
            at = piece.end();
        }
        arc_start = arc_end;
    }
    return out;
}

bool followingIsSafe(const Plan& plan, const Configuration& tip, double depth_mm,
                     const ArcMotionValidator& validator, double lookahead_mm) {
    double left = lookahead_mm;
    for (Arc a : remainingArcsFrom(plan, tip, depth_mm)) {
        if (left <= 0.0) {
            break;
        }
        a.length = std::min(a.length, left);
        left -= a.length;
        if (!validator.checkMotion(a)) {
            return false;
        }
    }
    return true;
}

}  // namespace needlesteer
