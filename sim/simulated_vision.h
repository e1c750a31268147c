#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/common/telemetry_history.h"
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
// truth to the tracker. Each frame reaches the tracker its latency after its exposure
// (the camera's); the tracker's prior is the depth at the capture time (from the
// telemetry history), and the tip it reports is tagged with that depth, from which the
// insertion supervisor carries it forward to the robot's depth on arrival. A frame is
// rendered and rectified only inside the tracker's region of interest, where its pixels are
// exactly those of the whole frame (options.whole_frames renders all of them: the same track,
// slower).
class SimulatedVision {
  public:
    // Calibrates the camera from a rendered chessboard view; throws std::runtime_error with
    // the reason when the calibration is refused.
    SimulatedVision(const Scenario& scenario, const SimulationOptions& options);
    ~SimulatedVision();

    void setObstacles(const std::vector<Obstacle>& obstacles);

    // One camera frame exposed at time t: the needle polyline (truth, as the camera sees
    // it) is filmed now and reaches the tracker its latency later (the camera's). The frames
    // whose delivery time has come are rendered, rectified and tracked with the insertion
    // model's prior at their capture time (depth and duty cycle then, from the telemetry
    // history). What the tracker made of the last of them, with the depth at its capture:
    // the supervisor carries the tip forward from there. Untracked when none arrived yet.
    FrameObservation observe(const std::vector<Eigen::Vector2d>& needle_mm, double t_s,
                             double depth_mm, const TelemetrySample& sample);

    double calibrationRmsMm() const { return rms_mm_; }

    // The last rectified frame (plane millimetres at the calibration's resolution), for the
    // session recording; empty before the first observe(). Whole when the run renders whole
    // frames (a recorded run does), else valid only in the tracker's region of interest.
    const cv::Mat& lastRectified() const { return rectified_; }
    double pixelsPerMm() const { return px_per_mm_; }

  private:
    bool whole_frames_;  // render every pixel, not only those the tracker reads
    std::unique_ptr<camera::SimulatedCamera> camera_;
    std::unique_ptr<camera::PhantomScene> scene_;
    std::unique_ptr<vision::Rectifier> rectifier_;
    std::unique_ptr<vision::TipTracker> tracker_;
    cv::Mat frame_;  // the camera's image, rendered where the tracker reads
    cv::Mat rectified_;
    double px_per_mm_ = 0.0;
    double kappa_max_per_mm_ = 0.0;
    double last_depth_mm_ = 0.0;
    std::int64_t frame_index_ = 1;  // frame 0 is the calibration view of the chessboard
    double rms_mm_ = 0.0;
    struct Exposure {
        double capture_t_s;
        double delivery_t_s;
        std::int64_t index;
        std::vector<Eigen::Vector2d> needle_mm;
    };
    std::deque<Exposure> in_flight_;
    TelemetryHistory history_{8192};
};

}  // namespace needlesteer::sim
