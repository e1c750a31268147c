#include "hw/camera/simulated_pure_insertion.h"

#include <algorithm>

namespace needlesteer::camera {

SimulatedPureInsertion::SimulatedPureInsertion(SimulatedCamera& camera, const PhantomScene& scene,
                                               const PureInsertionTruth& truth)
    : camera_(camera), scene_(scene), truth_(truth) {
    scene_.needle_mm.clear();
}

Configuration SimulatedPureInsertion::tipAt(double depth_mm) const {
    Configuration q;
    q.angle_rad = truth_.entry.angle_rad + truth_.kappa_per_mm * depth_mm;
    const std::vector<Eigen::Vector2d> arc =
        arcPolyline(truth_.entry, truth_.kappa_per_mm, depth_mm);
    q.position = arc.empty() ? truth_.entry.position : arc.back();
    return q;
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
    scene_.needle_mm = arcPolyline(truth_.entry, truth_.kappa_per_mm, depth_mm_);
    step.frame = camera_.render(scene_, static_cast<double>(index_) / fps, index_);
    ++index_;
    return step;
}

}  // namespace needlesteer::camera
