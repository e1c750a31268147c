#pragma once

#include <memory>

#include "app/console/camera_pipeline.h"
#include "core/scenario/scenario.h"
#include "hw/config/rig_config.h"
#include "widgets/calibration/calibration_rig.h"

namespace needlesteer::console {

// The calibration wizard's view of the console's rig: raw frames and the chessboard from the
// camera thread; pure insertions on the simulated rig. The simulated pure insertions are
// filmed by a simulated camera placed exactly as the console's (same scenario, same seed),
// in the scenario's simulated tissue, and tracked with the calibration being made, so the
// identified curvature carries the tracker's and the calibration's errors like a real one.
// On a real rig the robot's pure insertions are not driven from the wizard yet: it says so.
class ConsoleCalibrationRig : public widgets::CalibrationRig {
  public:
    ConsoleCalibrationRig(CameraPipeline& camera, const RigConfig& config,
                          const Scenario& scenario);

    QString cameraId() const override;
    widgets::BoardSetup suggestedBoard() const override;
    Eigen::Vector2d rectifiedAreaMm() const override;
    void setLiveFramesWanted(bool wanted) override { camera_.setRawFramesWanted(wanted); }
    bool canShowChessboard() const override { return simulated(); }
    void showChessboard(bool shown) override { camera_.showChessboard(shown); }
    QString pureInsertionsUnavailable() const override;
    void runPureInsertions(int count, double depth_mm, const vision::CameraCalibration& calibration,
                           TrajectoriesDone done) override;
    void runRolledPureInsertions(const std::vector<double>& roll_offsets_deg, double depth_mm,
                                 const vision::CameraCalibration& calibration,
                                 TrajectoriesDone done) override;

  private:
    bool simulated() const { return config_.camera.source == CameraSource::Simulated; }

    CameraPipeline& camera_;
    RigConfig config_;
    Scenario scenario_;
};

// The tip trajectories of simulated pure insertions of `depth_mm`, one per roll offset (deg,
// on top of the rig's needle.bevel_roll_deg), entries spread across the top of the workspace,
// each curving towards the middle (camera::filmPureInsertions; blocking, run it off the GUI
// thread).
std::vector<std::vector<Eigen::Vector2d>> simulatedPureInsertions(
    const Scenario& scenario, double fps, const std::vector<double>& roll_offsets_deg,
    double depth_mm, const vision::CameraCalibration& calibration);

}  // namespace needlesteer::console
