#include "core/needle/unicycle_model.h"

#include <algorithm>

#include "core/geometry/arc.h"

namespace needlesteer {

double effectiveCurvature(double kappa_max_per_mm, double duty_cycle, int direction) {
    const double dc = std::clamp(duty_cycle, 0.0, 1.0);
    return (direction < 0 ? -1.0 : 1.0) * kappa_max_per_mm * (1.0 - dc);
}

void PlanarUnicycle::reset(const Configuration& tip, double depth_mm) {
    tip_ = tip;
    depth_mm_ = depth_mm;
}

void PlanarUnicycle::advanceTo(double depth_mm, double kappa_per_mm) {
    if (!(depth_mm > depth_mm_)) {
        return;
    }
    // dx/ds = cos phi, dy/ds = sin phi, dphi/ds = kappa: an exact circular arc.
    const Arc arc{tip_, kappa_per_mm, depth_mm - depth_mm_};
    tip_ = arc.end();
    depth_mm_ = depth_mm;
}

}  // namespace needlesteer
