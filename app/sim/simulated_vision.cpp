#include "app/sim/simulated_vision.h"

#include <stdexcept>
#include <string>

#include "core/vision/chessboard.h"
#include "core/vision/plane_calibration.h"
#include "core/vision/plane_rectification.h"
#include "core/vision/tip_tracker.h"
#include "hw/camera/phantom_scene.h"
#include "hw/camera/simulated_camera.h"

namespace needlesteer::sim {

namespace {

camera::SimulatedCameraConfig cameraFor(const Scenario& scenario, std::uint64_t seed,
                                        double fps) {
    camera::SimulatedCameraConfig config;
    Eigen::Vector2d lo = scenario.workspace.polygon.vertices.front();
    Eigen::Vector2d hi = lo;
    for (const auto& v : scenario.workspace.polygon.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    config.camera.look_at_mm = 0.5 * (lo + hi);
    config.fps = fps;
    config.seed = seed;
    return config;
}

}  // namespace

SimulatedVision::SimulatedVision(const Scenario& scenario, const SimulationOptions& options)
    : camera_(std::make_unique<camera::SimulatedCamera>(
          cameraFor(scenario, options.seed, options.camera_fps))),
      scene_(std::make_unique<camera::PhantomScene>(camera::phantomSceneFor(scenario))),
      kappa_max_per_mm_(scenario.needle.kappa_max_per_mm) {
    // Calibrate as the operator does (section VI-A): a chessboard laid in the phantom plane
    // at a known place, one view, detected and fitted.
    camera::PhantomScene board_scene = *scene_;
    board_scene.show_chessboard = true;
    board_scene.chessboard = camera::boardFor(scenario.workspace);
    const vision::CameraFrame board_frame = camera_->render(board_scene, 0.0, frame_index_++);
    const vision::ChessboardDetection detection =
        vision::detectChessboard(board_frame.image, board_scene.chessboard.spec);
    if (!detection.found) {
        throw std::runtime_error("simulated camera calibration: chessboard not found: " +
                                 detection.reason);
    }
    vision::PlaneCalibrationOptions calibration_options;
    calibration_options.board_origin_mm = board_scene.chessboard.origin_mm;
    Eigen::Vector2d hi = scenario.workspace.polygon.vertices.front();
    for (const auto& v : scenario.workspace.polygon.vertices) {
        hi = hi.cwiseMax(v);
    }
    calibration_options.rectified_size_mm = hi;
    const vision::PlaneCalibration calibration =
        vision::calibratePlane({detection.corners}, board_scene.chessboard.spec,
                               board_frame.image.size(), calibration_options);
    if (!calibration.accepted()) {
        throw std::runtime_error("simulated camera calibration refused: " + calibration.reason);
    }
    rms_mm_ = calibration.rms_error_mm;
    px_per_mm_ = calibration.px_per_mm;
    const vision::PlaneRectification rectification(
        calibration.image_to_plane, board_frame.image.size(), calibration.px_per_mm,
        calibration.rectified_size_mm);
    rectifier_ = std::make_unique<vision::Rectifier>(rectification);
    tracker_ = std::make_unique<vision::TipTracker>(vision::TipTrackerConfig{},
                                                    calibration.px_per_mm, scenario.entry);
}

SimulatedVision::~SimulatedVision() = default;

void SimulatedVision::setObstacles(const std::vector<Obstacle>& obstacles) {
    scene_->obstacles = obstacles;
}

std::optional<Configuration> SimulatedVision::observe(const std::vector<Eigen::Vector2d>& needle_mm,
                                                      double t_s, double depth_mm,
                                                      const TelemetrySample& sample) {
    scene_->needle_mm = needle_mm;
    const vision::CameraFrame frame = camera_->render(*scene_, t_s, frame_index_++);
    rectifier_->rectify(frame.image, rectified_);
    vision::InsertionPrior prior;
    prior.depth_increment_mm = depth_mm - last_depth_mm_;
    // (2): the mean curvature the duty cycle in force aims at, signed by the bevel side.
    prior.curvature_per_mm = kappa_max_per_mm_ * (1.0 - sample.dc_reference) * sample.direction;
    last_depth_mm_ = depth_mm;
    const vision::TipEstimate estimate = tracker_->update(rectified_, prior);
    if (!estimate.found) {
        return std::nullopt;
    }
    return estimate.tip;
}

}  // namespace needlesteer::sim
