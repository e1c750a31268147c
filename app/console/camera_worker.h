#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QObject>
#include <QString>
#include <QTimer>
#include <opencv2/core.hpp>

#include "core/common/telemetry_history.h"
#include "core/scenario/scenario.h"
#include "core/vision/camera_calibration.h"
#include "core/vision/camera_frame.h"
#include "hw/config/rig_config.h"
#include "hw/rt/spsc_channel.h"
#include "hw/simulated/simulated_world.h"

namespace needlesteer::camera {
class CameraSource;
class SimulatedCamera;
}  // namespace needlesteer::camera
namespace needlesteer::vision {
class Rectifier;
class TipTracker;
}  // namespace needlesteer::vision

namespace needlesteer::console {

// What the insertion model predicts, for the tracker's prior (tip_tracker.h): written by the
// GUI thread from the control loop's telemetry, read by the camera thread at every frame.
struct TrackingPrior {
    bool inserting = false;
    double depth_mm = 0.0;
    double curvature_per_mm = 0.0;  // kappa_max (1 - DC), signed by the bevel side, (2)
};

// One processed camera frame, as the camera thread hands it to the GUI thread.
struct ProcessedFrame {
    cv::Mat rectified;  // 8-bit BGR, plane mm at px_per_mm, top-left = plane origin
    double px_per_mm = 1.0;
    double capture_t_s = 0.0;  // the camera's clock
    qint64 index = 0;
    double processing_ms = 0.0;  // rectification + tracking
    // The insertion depth the robot had at the frame's capture (the tracker's prior, from the
    // telemetry history): where a tracked tip belongs on the insertion; the supervisor carries
    // it forward to the depth at the frame's arrival.
    double depth_mm = 0.0;
    // The tracker's answer for this frame (only during an insertion).
    bool tracked = false;
    bool tip_found = false;
    Configuration tip;
    double confidence = 0.0;
    QString track_state;  // "searching", "tracking", "lost"
    QString reason;       // why no tip
    // The part of the frame the tracker read (plane mm), while it follows the needle; empty
    // while it searches the whole frame.
    std::optional<Eigen::AlignedBox2d> tracker_region_mm;
};

// The camera thread of the console (docs/architecture.md, "Threads"): it grabs frames from the
// camera source the rig configuration names, rectifies them with the calibration in force and,
// during an insertion, runs the tip tracker on them. It lives in its own QThread; the GUI
// talks to it through queued slots and it answers through queued signals. Frames are
// offered to the GUI only while it keeps up (at most two in flight): a slow GUI skips frames
// and never makes the camera fall behind.
//
// The simulated camera films the simulated world the rig publishes (SimulatedWorldHub): the
// phantom of the scenario as it was opened, and the needle's true polyline. The tracker sees
// only the rendered image.
class CameraWorker : public QObject {
    Q_OBJECT

  public:
    // The rectified view shows the workspace and the phantom's rim around it.
    static constexpr double kViewMarginMm = 12.0;

    // `reported_depths`: the depths the GUI received from the rig, by arrival time on
    // steady_clock (written by the GUI thread only), for rigs without a simulated feed.
    CameraWorker(CameraSettings settings, std::shared_ptr<SimulatedWorldHub> world,
                 std::shared_ptr<LatestValue<TrackingPrior>> prior,
                 std::shared_ptr<const TelemetryHistory> reported_depths);
    ~CameraWorker() override;

    // GUI side: frames handed over and not yet taken by the GUI.
    std::shared_ptr<std::atomic<int>> framesInFlight() const { return in_flight_; }
    std::shared_ptr<std::atomic<int>> rawFramesInFlight() const { return raw_in_flight_; }

    // Called on the camera thread (the pipeline queues them there).
    // (Re)opens the camera for `scenario` (the simulated camera films its phantom) with the
    // configured calibration file, or for the simulated camera its own chessboard
    // calibration. Reports opened() or failed().
    void open(const Scenario& scenario);
    void close();
    // A new calibration (from the wizard): rectification from the next frame on.
    void useCalibration(const vision::CameraCalibration& calibration);
    // A new insertion from `entry` (the tracker restarts searching there), or its end.
    void beginInsertion(const Configuration& entry, double kappa_max_per_mm);
    void endInsertion();
    // The simulated camera shows the chessboard (the wizard's calibration views).
    void showChessboard(bool shown);
    // Raw (unrectified) frames for the calibration wizard, while wanted.
    void setRawFramesWanted(bool wanted);
    // Fault injection: a frozen camera grabs on but delivers nothing (a USB camera that
    // stalls), for the watchdog's tests.
    void setFrozen(bool frozen) { frozen_ = frozen; }

  signals:
    void opened(const QString& description,
                const needlesteer::vision::CameraCalibration& calibration);
    void failed(const QString& what, const QString& todo);
    void frameReady(const needlesteer::console::ProcessedFrame& frame);
    void rawFrameReady(const cv::Mat& raw);

  private:
    void grabNext();
    bool openSource(const Scenario& scenario, QString& what, QString& todo);
    void feedSimulatedNeedle();
    void process(const vision::CameraFrame& frame);
    // The tracker's prior at the frame's capture instant (the telemetry history), or the
    // latest when the frame's source has no capture instant.
    void priorAtCapture(double steady_s);

    CameraSettings settings_;
    std::shared_ptr<SimulatedWorldHub> world_;
    std::shared_ptr<LatestValue<TrackingPrior>> prior_;
    std::shared_ptr<const TelemetryHistory> reported_depths_;
    std::shared_ptr<std::atomic<int>> in_flight_ = std::make_shared<std::atomic<int>>(0);
    std::shared_ptr<std::atomic<int>> raw_in_flight_ = std::make_shared<std::atomic<int>>(0);
    std::unique_ptr<camera::CameraSource> source_;
    camera::SimulatedCamera* simulated_ = nullptr;  // source_ when it is the simulated camera
    std::optional<vision::CameraCalibration> calibration_;
    std::unique_ptr<vision::Rectifier> rectifier_;
    std::unique_ptr<vision::TipTracker> tracker_;
    cv::Mat empty_phantom_;  // the latest rectified frame outside an insertion
    std::optional<Configuration> insertion_entry_;
    QTimer timer_;
    bool raw_wanted_ = false;
    bool frozen_ = false;
    bool failed_reported_ = false;

    // The simulated needle as the camera thread has received it.
    std::shared_ptr<SimulatedWorldFeed> feed_;
    std::vector<Eigen::Vector2d> needle_;

    // Tracker prior bookkeeping.
    unsigned prior_seen_ = 0;
    TrackingPrior last_prior_;
    double depth_at_last_frame_ = 0.0;
    double kappa_max_per_mm_ = 0.0;
    unsigned report_seen_ = 0;
    ControllerReport last_report_;
};

}  // namespace needlesteer::console

Q_DECLARE_METATYPE(needlesteer::console::ProcessedFrame)
Q_DECLARE_METATYPE(needlesteer::vision::CameraCalibration)
Q_DECLARE_METATYPE(cv::Mat)
