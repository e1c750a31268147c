#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/scenario/scenario.h"
#include "core/vision/camera_calibration.h"
#include "hw/camera/phantom_scene.h"
#include "hw/camera/simulated_camera.h"

// Calibrating the simulated webcam the way an operator calibrates a real one (section
// VI-A): a chessboard laid in the phantom plane at a known place, filmed, detected and
// fitted. The result is a calibration like any other, never the renderer's true homography,
// so the rectification error of a real set-up is part of every simulated run. Shared by the
// headless simulator (app/sim) and the console's simulated camera.
namespace needlesteer::camera {

// The simulated webcam aimed at the centre of the scenario's workspace.
SimulatedCameraConfig simulatedCameraFor(const Scenario& scenario, std::uint64_t seed, double fps);

// The upper-right corner of the workspace's bounding box (its lower-left is the plane
// origin side): the rectified area [0, w] x [0, h] that shows the workspace, plus `margin_mm`.
Eigen::Vector2d rectifiedAreaFor(const Workspace& workspace, double margin_mm = 0.0);

struct SimulatedCalibrationRequest {
    BoardPlacement board;
    Eigen::Vector2d rectified_size_mm{0.0, 0.0};
    double px_per_mm = 0.0;  // 0: the camera's own resolution
};

// Renders one view of `phantom` with the board shown, detects it and calibrates; the camera
// films `phantom` (without the board) afterwards. Throws
// std::runtime_error with the reason when the board is not found or the fit is refused.
vision::CameraCalibration calibrateSimulatedCamera(SimulatedCamera& camera,
                                                   const PhantomScene& phantom,
                                                   const SimulatedCalibrationRequest& request);

}  // namespace needlesteer::camera
