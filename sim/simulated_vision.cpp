#include "sim/simulated_vision.h"

#include <stdexcept>
#include <string>

#include "core/vision/plane_rectification.h"
#include "core/vision/tip_tracker.h"
#include "hw/camera/phantom_scene.h"
#include "hw/camera/simulated_calibration.h"
#include "hw/camera/simulated_camera.h"

namespace needlesteer::sim {

SimulatedVision::SimulatedVision(const Scenario& scenario, const SimulationOptions& options)
    : whole_frames_(options.whole_frames || !options.record_file.empty()),
      camera_(std::make_unique<camera::SimulatedCamera>(
          camera::simulatedCameraFor(scenario, options.seed, options.camera_fps))),
      scene_(std::make_unique<camera::PhantomScene>(camera::phantomSceneFor(scenario))),
      kappa_max_per_mm_(scenario.needle.kappa_max_per_mm) {
    camera::SimulatedCalibrationRequest request;
    request.board = camera::boardFor(scenario.workspace);
    request.rectified_size_mm = camera::rectifiedAreaFor(scenario.workspace);
    const vision::CameraCalibration calibration =
        camera::calibrateSimulatedCamera(*camera_, *scene_, request);
    rms_mm_ = calibration.rms_error_mm;
    px_per_mm_ = calibration.px_per_mm;
    rectifier_ = std::make_unique<vision::Rectifier>(calibration.rectification());
    tracker_ = std::make_unique<vision::TipTracker>(vision::TipTrackerConfig{},
                                                    calibration.px_per_mm, scenario.entry);
    // The empty phantom, filmed before the needle enters: the tracker's reference.
    scene_->needle_mm.clear();
    for (int k = 0; k < 4; ++k) {
        const double t = -0.5 + k / options.camera_fps;
        rectifier_->rectify(camera_->render(*scene_, t, frame_index_++).image, rectified_);
        tracker_->addReferenceFrame(rectified_);
    }
}

SimulatedVision::~SimulatedVision() = default;

void SimulatedVision::setObstacles(const std::vector<Obstacle>& obstacles) {
    scene_->obstacles = obstacles;
}

FrameObservation SimulatedVision::observe(const std::vector<Eigen::Vector2d>& needle_mm, double t_s,
                                          double depth_mm, const TelemetrySample& sample) {
    history_.record({t_s, depth_mm, sample.dc_reference, static_cast<double>(sample.direction)});
    const std::int64_t index = frame_index_++;
    in_flight_.push_back({t_s, t_s + camera_->latencyOf(index), index, needle_mm});
    FrameObservation seen;  // untracked until a frame arrives
    while (!in_flight_.empty() && in_flight_.front().delivery_t_s <= t_s + 1e-9) {
        const Exposure exposure = std::move(in_flight_.front());
        in_flight_.pop_front();
        const std::optional<TelemetryPoint> then = history_.at(exposure.capture_t_s);
        const double depth_then = then ? then->depth_mm : depth_mm;
        vision::InsertionPrior prior;
        prior.depth_increment_mm = depth_then - last_depth_mm_;
        // (2): the mean curvature the duty cycle in force aims at, signed by the bevel side.
        prior.curvature_per_mm =
            then ? kappa_max_per_mm_ * (1.0 - then->duty_cycle) * then->direction : 0.0;
        last_depth_mm_ = depth_then;
        scene_->needle_mm = exposure.needle_mm;
        if (whole_frames_) {
            const vision::CameraFrame frame =
                camera_->render(*scene_, exposure.capture_t_s, exposure.index);
            rectifier_->rectify(frame.image, rectified_);
        } else {
            // Only what the tracker will read: its region of the rectified frame, from the
            // camera pixels that region is made of. Those pixels are the whole frame's.
            const cv::Rect region =
                tracker_->regionOfInterest(prior, rectifier_->rectification().rectifiedSize());
            camera_->render(*scene_, exposure.capture_t_s, exposure.index,
                            rectifier_->sourceRegion(region), frame_);
            rectifier_->rectify(frame_, rectified_, region);
        }
        const vision::TipEstimate estimate = tracker_->update(rectified_, prior);
        seen.tracked = true;
        seen.tip_found = estimate.found;
        seen.tip = estimate.tip;
        // The tip belongs where the frame was exposed: the supervisor carries it forward
        // from this depth to the robot's depth at the frame's arrival.
        seen.depth_mm = depth_then;
        seen.track_state = vision::toString(estimate.state);
        seen.reason = estimate.reason;
    }
    return seen;
}

}  // namespace needlesteer::sim
