#include "core/needle/bevel_tip_needle.h"

#include <cmath>

namespace needlesteer {

void BevelTipNeedle::spin(double angle_rad) {
    orientation_ =
        (orientation_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitX())))
            .normalized();
}

void BevelTipNeedle::insert(double ds, double kappa) {
    const double turn = kappa * ds;
    // The chord of the arc in the tip frame: (sin(turn)/kappa, (1 - cos(turn))/kappa, 0),
    // written with the half angle so that it stays exact as kappa -> 0.
    const double half = 0.5 * turn;
    const double sinc_half =
        std::abs(half) < 1e-6 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
    const double chord = ds * sinc_half;
    const Eigen::Vector3d step(chord * std::cos(half), chord * std::sin(half), 0.0);
    position_ += orientation_ * step;
    orientation_ =
        (orientation_ * Eigen::Quaterniond(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ())))
            .normalized();
}

}  // namespace needlesteer
