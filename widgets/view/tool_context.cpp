#include "widgets/view/tool_context.h"

#include <cmath>

#include "core/common/angles.h"

namespace needlesteer::widgets {

Eigen::Vector2d Snapping::point(const Eigen::Vector2d& mm) const {
    if (!on) {
        return mm;
    }
    return (mm / grid_step_mm).array().round().matrix() * grid_step_mm;
}

double Snapping::angle(double rad) const {
    if (!on) {
        return rad;
    }
    const double step = degToRad(5.0);
    return std::round(rad / step) * step;
}

}  // namespace needlesteer::widgets
