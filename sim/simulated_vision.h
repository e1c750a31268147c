#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/control/telemetry.h"
#include "core/geometry/configuration.h"
#include "core/geometry/shapes.h"
#include "core/procedure/supervisor_io.h"
#include "sim/closed_loop_simulation.h"

namespace needlesteer::camera {
class SimulatedCamera;
struct PhantomScene;
}  // namespace needlesteer::camera
namespace needlesteer::vision {
class Rectifier;
class TipTracker;
}  // namespace needlesteer::vision

namespace needlesteer::sim {

// The `tracking` feedback of the simulator: the simulated webcam films the phantom with the
// needle as it really is, the frames are rectified with a calibration made the way an
// operator makes it (a chessboard in the plane, detected and fitted — not the camera's true
// homography), and the tip tracker finds the tip in them. Only the image crosses from the
// truth to the tracker.
class SimulatedVision {
  public:
    // Calibrates the camera from a rendered chessboard view; throws std::runtime_error with
    // the reason when the calibration is refused.
    SimulatedVision(const Scenario& scenario, const SimulationOptions& options);
    ~SimulatedVision();

    void setObstacles(const std::vector<Obstacle>& obstacles);

    // One camera frame at time t: renders the needle polyline (truth, as the camera sees
    // it), rectifies, tracks with the insertion model's prior (the controller's depth and duty
    // cycle at the capture, `sample`). What the tracker made of it.
    FrameObservation observe(const std::vector<Eigen::Vector2d>& needle_mm, double t_s,
                             double depth_mm, const TelemetrySample& sample);

    double calibrationRmsMm() const { return rms_mm_; }

    // The last rectified frame (plane millimetres at the calibration's resolution), for the
    // session recording; empty before the first observe().
    const cv::Mat& lastRectified() const { return rectified_; }
    double pixelsPerMm() const { return px_per_mm_; }

  private:
    std::unique_ptr<camera::SimulatedCamera> camera_;
    std::unique_ptr<camera::PhantomScene> scene_;
    std::unique_ptr<vision::Rectifier> rectifier_;
    std::unique_ptr<vision::TipTracker> tracker_;
    cv::Mat rectified_;
    double px_per_mm_ = 0.0;
    double kappa_max_per_mm_ = 0.0;
    double last_depth_mm_ = 0.0;
    std::int64_t frame_index_ = 1;  // frame 0 is the calibration view of the chessboard
    double rms_mm_ = 0.0;
};

}  // namespace needlesteer::sim
