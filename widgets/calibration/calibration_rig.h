#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <QString>

#include "core/vision/camera_calibration.h"
#include "core/vision/chessboard.h"

// What the calibration wizard asks of the rig it calibrates. widgets/ has no hardware: the
// console (app/) implements this over its camera thread and, on the simulated rig, its
// simulated tissue. Raw frames reach the wizard through CalibrationWizard::setLiveFrame.
namespace needlesteer::widgets {

// The board the operator lays in the phantom plane, and where: the plane position of its
// first inner corner fixes the plane frame the scenario uses (section VI-A).
struct BoardSetup {
    vision::ChessboardSpec spec;
    Eigen::Vector2d origin_mm{10.0, 10.0};
};

class CalibrationRig {
  public:
    virtual ~CalibrationRig() = default;

    // What the calibration file records as the camera ("sim", "/dev/video0"...).
    virtual QString cameraId() const = 0;
    virtual BoardSetup suggestedBoard() const = 0;
    // The rectified area [0, w] x [0, h] mm the console shows.
    virtual Eigen::Vector2d rectifiedAreaMm() const = 0;

    // Raw frames to the wizard, while wanted.
    virtual void setLiveFramesWanted(bool wanted) = 0;
    // The simulated camera can show a chessboard lying in the plane; a real one cannot.
    virtual bool canShowChessboard() const = 0;
    virtual void showChessboard(bool shown) = 0;

    // Pure insertions (DC = 0, the needle's natural curvature) filmed and tracked with
    // `calibration`, for the curvature identification. Empty `why` when the rig can run them.
    virtual QString pureInsertionsUnavailable() const = 0;
    using TrajectoriesDone = std::function<void(
        const std::vector<std::vector<Eigen::Vector2d>>& trajectories, const QString& error)>;
    // Runs `count` insertions of `depth_mm` off the GUI thread; `done` is called on the GUI
    // thread with one tip trajectory (plane mm) per insertion, or an error.
    virtual void runPureInsertions(int count, double depth_mm,
                                   const vision::CameraCalibration& calibration,
                                   TrajectoriesDone done) = 0;
    // The same with the needle holder turned by a roll offset for each insertion (deg, one
    // trajectory per offset, in order), for the bevel alignment (core/vision/bevel_alignment.h).
    // The rig turns joint 6 by each offset on top of its configured needle.bevel_roll_deg.
    virtual void runRolledPureInsertions(const std::vector<double>& roll_offsets_deg,
                                         double depth_mm,
                                         const vision::CameraCalibration& calibration,
                                         TrajectoriesDone done) = 0;
};

}  // namespace needlesteer::widgets
