#include "core/needle/click_heading_fusion.h"

#include <cmath>

#include "core/common/angles.h"

namespace needlesteer {

Configuration ClickHeadingFusion::fuse(const Configuration& click) {
    Configuration fused = click;
    const Eigen::Vector2d chord = click.position - last_point_mm_;
    const double length = chord.norm();
    if (length >= settings_.min_chord_mm) {
        const double chord_heading = std::atan2(chord.y(), chord.x()) + 0.5 * turn_since_rad_;
        const double sigma_chord = std::sqrt(2.0) * settings_.click_position_sigma_mm / length;
        const double w_click =
            1.0 / (settings_.click_heading_sigma_rad * settings_.click_heading_sigma_rad);
        const double w_chord = 1.0 / (sigma_chord * sigma_chord);
        // Average on the circle: the chord's heading expressed on the click's branch.
        const double offset = wrapAngle(chord_heading - click.angle_rad);
        fused.angle_rad = click.angle_rad + offset * w_chord / (w_click + w_chord);
    }
    last_point_mm_ = click.position;
    turn_since_rad_ = 0.0;
    return fused;
}

}  // namespace needlesteer
