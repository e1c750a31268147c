#include "sim/bevel_alignment_step.h"

#include <vector>

#include "hw/camera/pure_insertion_runs.h"

namespace needlesteer::sim {
namespace {

// The wizard's and align-bevel's defaults (docs/vision.md "Bevel alignment").
const std::vector<double> kOffsetsDeg = {-30.0, -15.0, 0.0, 15.0, 30.0};
constexpr double kDepthMm = 100.0;

}  // namespace

vision::BevelAlignment alignBevelOnSimulatedCamera(const Scenario& scenario, double camera_fps,
                                                   double rig_roll_deg) {
    if (!scenario.simulation) {
        throw std::runtime_error("bevel alignment: the scenario has no simulation block");
    }
    const vision::CameraCalibration calibration =
        camera::calibrateSimulatedCameraFor(scenario, camera_fps);
    std::vector<double> holder = kOffsetsDeg;
    for (double& o : holder) {
        o += rig_roll_deg;
    }
    std::vector<std::vector<Eigen::Vector2d>> trajectories;
    for (camera::FilmedInsertion& f :
         camera::filmPureInsertions(scenario, camera_fps, holder, kDepthMm, calibration)) {
        trajectories.push_back(std::move(f.tips_mm));
    }
    return vision::alignBevelFromTrajectories(kOffsetsDeg, trajectories).alignment;
}

}  // namespace needlesteer::sim
