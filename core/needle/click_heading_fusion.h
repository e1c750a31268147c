#pragma once

#include <Eigen/Core>

#include "core/geometry/configuration.h"

// The heading of an operator's tip correction, made better than the click alone. The seed
// blamed its remaining 2.8 mm on "imprecise manual orientation clicks" (section VI-B): a
// dragged orientation is a few degrees off, and over the 50 mm still to go one degree is almost
// a millimetre. A clicked position is much better (half a millimetre), and the needle's path
// between two known points fixes its heading: on an arc of total turn C from p0 to p1 the end
// heading is the chord's direction plus C / 2. So each correction fuses two estimates by
// their variances -- the dragged heading (sigma_click) and the chord from the previous known
// point (the entry, then each correction) with the commanded turn since, whose sigma is
// about sqrt(2) sigma_position / |p1 - p0| -- and the fused heading is what the replanner
// gets. The position is the click's.
namespace needlesteer {

struct ClickHeadingFusionSettings {
    double click_position_sigma_mm = 0.5;
    double click_heading_sigma_rad = 0.05235987755982988;  // 3 degrees
    double min_chord_mm = 5.0;  // a shorter chord says little about the heading
};

class ClickHeadingFusion {
  public:
    ClickHeadingFusion(const Eigen::Vector2d& entry_mm, ClickHeadingFusionSettings settings = {})
        : settings_(settings), last_point_mm_(entry_mm) {}

    // Every control cycle: the depth gained and the mean curvature commanded over it, (2).
    void addCommanded(double depth_increment_mm, double curvature_per_mm) {
        turn_since_rad_ += depth_increment_mm * curvature_per_mm;
    }

    // An operator's correction: returns it with the fused heading, and makes its position the
    // next chord's start.
    Configuration fuse(const Configuration& click);

  private:
    ClickHeadingFusionSettings settings_;
    Eigen::Vector2d last_point_mm_;
    double turn_since_rad_ = 0.0;
};

}  // namespace needlesteer
