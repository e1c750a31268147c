#include "core/procedure/plan_request.h"

#include <algorithm>
#include <cmath>

namespace needlesteer {

std::vector<Eigen::Vector2d> samplePath(const std::vector<Arc>& path, double step_mm) {
    std::vector<Eigen::Vector2d> points;
    if (path.empty()) {
        return points;
    }
    step_mm = std::max(step_mm, 0.01);
    points.push_back(path.front().start.position);
    for (const Arc& arc : path) {
        const int n = std::max(1, static_cast<int>(std::ceil(arc.length / step_mm)));
        for (int i = 1; i <= n; ++i) {
            points.push_back(arc.pointAt(arc.length * i / n).position);
        }
    }
    return points;
}

}  // namespace needlesteer
