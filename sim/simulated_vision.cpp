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
    : camera_(std::make_unique<camera::SimulatedCamera>(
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
}

SimulatedVision::~SimulatedVision() = default;

void SimulatedVision::setObstacles(const std::vector<Obstacle>& obstacles) {
    scene_->obstacles = obstacles;
}

FrameObservation SimulatedVision::observe(const std::vector<Eigen::Vector2d>& needle_mm, double t_s,
                                          double depth_mm, const TelemetrySample& sample) {
    scene_->needle_mm = needle_mm;
    const vision::CameraFrame frame = camera_->render(*scene_, t_s, frame_index_++);
    rectifier_->rectify(frame.image, rectified_);
    vision::InsertionPrior prior;
    prior.depth_increment_mm = depth_mm - last_depth_mm_;
    // (2): the mean curvature the duty cycle in force aims at, signed by the bevel side.
    prior.curvature_per_mm = kappa_max_per_mm_ * (1.0 - sample.dc_reference) * sample.direction;
    last_depth_mm_ = depth_mm;
    const vision::TipEstimate estimate = tracker_->update(rectified_, prior);
    FrameObservation seen;
    seen.tracked = true;
    seen.tip_found = estimate.found;
    seen.tip = estimate.tip;
    seen.depth_mm = depth_mm;
    seen.track_state = vision::toString(estimate.state);
    seen.reason = estimate.reason;
    return seen;
}

}  // namespace needlesteer::sim
