#include "hw/camera/simulated_pure_insertion.h"

#include <algorithm>
#include <cmath>

namespace needlesteer::camera {
namespace {

// sin(k s) / k and (1 - cos(k s)) / k, exact as k -> 0 (written with the half angle).
void arcTerms(double kappa, double s, double* along, double* across) {
    const double half = 0.5 * kappa * s;
    const double sinc_half =
        std::abs(half) < 1e-6 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
    *along = s * sinc_half * std::cos(half);
    *across = s * sinc_half * std::sin(half);
}

}  // namespace

SimulatedPureInsertion::SimulatedPureInsertion(SimulatedCamera& camera, const PhantomScene& scene,
                                               const PureInsertionTruth& truth)
    : camera_(camera), scene_(scene), truth_(truth) {
    scene_.needle_mm.clear();
}

Configuration SimulatedPureInsertion::tipAt(double depth_mm) const {
    const double s = std::max(depth_mm, 0.0);
    const double m = truth_.misalignment_rad + truth_.roll_offset_rad;
    const double phi = truth_.entry.angle_rad;
    const Eigen::Vector2d h(std::cos(phi), std::sin(phi));
    const Eigen::Vector2d n(-std::sin(phi), std::cos(phi));
    double along = 0.0, across = 0.0;
    arcTerms(truth_.kappa_per_mm, s, &along, &across);
    Configuration q;
    q.position = truth_.entry.position + along * h + across * std::cos(m) * n;
    // The projected heading: cos(kappa s) h + sin(kappa s) cos m n.
    const double turn = truth_.kappa_per_mm * s;
    q.angle_rad = phi + std::atan2(std::sin(turn) * std::cos(m), std::cos(turn));
    return q;
}

double SimulatedPureInsertion::outOfPlaneAt(double depth_mm) const {
    double along = 0.0, across = 0.0;
    arcTerms(truth_.kappa_per_mm, std::max(depth_mm, 0.0), &along, &across);
    return across * std::sin(truth_.misalignment_rad + truth_.roll_offset_rad);
}

std::vector<Eigen::Vector2d> SimulatedPureInsertion::needleAt(double depth_mm,
                                                              double step_mm) const {
    std::vector<Eigen::Vector2d> points;
    if (!(depth_mm > 0.0) || !(step_mm > 0.0)) {
        return points;
    }
    const int steps = std::max(1, static_cast<int>(std::ceil(depth_mm / step_mm)));
    points.reserve(static_cast<std::size_t>(steps) + 1);
    for (int i = 0; i <= steps; ++i) {
        points.push_back(tipAt(depth_mm * i / steps).position);
    }
    return points;
}

SimulatedPureInsertion::Step SimulatedPureInsertion::next() {
    const double fps = camera_.framesPerSecond();
    Step step;
    const double previous = depth_mm_;
    if (index_ > 0) {
        depth_mm_ = std::min(truth_.depth_mm, depth_mm_ + truth_.speed_mm_s / fps);
    }
    step.depth_mm = depth_mm_;
    step.depth_increment_mm = depth_mm_ - previous;
    step.true_tip = tipAt(depth_mm_);
    step.out_of_plane_mm = outOfPlaneAt(depth_mm_);
    scene_.needle_mm = needleAt(depth_mm_);
    step.frame = camera_.render(scene_, static_cast<double>(index_) / fps, index_);
    ++index_;
    return step;
}

}  // namespace needlesteer::camera
