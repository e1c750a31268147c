#include "hw/simulated/world_tap.h"

#include <chrono>

namespace needlesteer {

void WorldTap::publish(const TelemetrySample& sample) noexcept {
    const NeedleTruth& truth = tissue_.truth();
    TruthSnapshot snapshot;
    snapshot.tip_x_mm = truth.tip.position.x();
    snapshot.tip_y_mm = truth.tip.position.y();
    snapshot.tip_angle_rad = truth.tip.angle_rad;
    snapshot.depth_mm = truth.depth_mm;
    snapshot.inserted = truth.inserted;
    feed_->truth.publish(snapshot);
    ControllerReport report;
    report.depth_mm = sample.insertion_depth_mm;
    report.dc_reference = sample.dc_reference;
    report.direction = sample.direction;
    report.inserting = true;
    feed_->controller.publish(report);
    // By time on steady_clock, the clock of the camera's capture instants: the tracker's prior
    // at a frame's exposure.
    const double now_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    feed_->history.record({now_s, sample.insertion_depth_mm, sample.dc_reference,
                           static_cast<double>(sample.direction)});
    // The polyline grows by a point every 0.25 mm; send what is new (or where it was pulled
    // back to).
    const std::vector<Eigen::Vector2d>& polyline = tissue_.polyline();
    if (polyline.size() < needle_sent_) {
        needle_sent_ = polyline.empty() ? 0 : polyline.size() - 1;
    }
    while (needle_sent_ < polyline.size()) {
        const Eigen::Vector2d& p = polyline[needle_sent_];
        if (!feed_->needle.tryPush({static_cast<std::int32_t>(needle_sent_), p.x(), p.y()})) {
            break;  // the camera is behind: send the rest next cycle
        }
        ++needle_sent_;
    }
    feed_->cycles.fetch_add(1, std::memory_order_release);
}

}  // namespace needlesteer
