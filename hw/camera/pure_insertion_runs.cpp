#include "hw/camera/pure_insertion_runs.h"

#include <stdexcept>

#include <opencv2/core.hpp>

#include "core/common/angles.h"
#include "core/geometry/polygon.h"
#include "core/vision/plane_rectification.h"
#include "core/vision/tip_tracker.h"
#include "hw/camera/phantom_scene.h"
#include "hw/camera/simulated_calibration.h"
#include "hw/camera/simulated_camera.h"
#include "hw/camera/simulated_pure_insertion.h"

namespace needlesteer::camera {

vision::CameraCalibration calibrateSimulatedCameraFor(const Scenario& scenario, double fps) {
    if (!scenario.simulation) {
        throw std::runtime_error("the scenario has no simulation block: no simulated camera");
    }
    SimulatedCamera camera(simulatedCameraFor(scenario, scenario.simulation->seed, fps));
    SimulatedCalibrationRequest request;
    request.board = boardFor(scenario.workspace);
    request.rectified_size_mm = rectifiedAreaFor(scenario.workspace);
    return calibrateSimulatedCamera(camera, phantomSceneFor(scenario), request);
}

std::vector<FilmedInsertion> filmPureInsertions(const Scenario& scenario, double fps,
                                                const std::vector<double>& roll_offsets_deg,
                                                double depth_mm,
                                                const vision::CameraCalibration& calibration) {
    if (!scenario.simulation) {
        throw std::runtime_error("the scenario has no simulation block");
    }
    const SimulationTruth& sim = *scenario.simulation;
    SimulatedCamera camera(simulatedCameraFor(scenario, sim.seed, fps));
    const PhantomScene phantom = phantomSceneFor(scenario);
    const vision::Rectifier rectifier(calibration.rectification());
    const BoundingBox box = boundingBox(scenario.workspace.polygon);
    const Eigen::Vector2d lo = box.min, hi = box.max;
    const double kappa_true = std::abs(sim.kappa_max_true_per_mm);
    const double kappa_planned = std::abs(scenario.needle.kappa_max_per_mm);
    const double misalignment =
        sim.tissue.misalignment.on ? degToRad(sim.tissue.misalignment.bevel_deg) : 0.0;
    const int count = static_cast<int>(roll_offsets_deg.size());
    std::vector<FilmedInsertion> out;
    cv::Mat rectified;
    for (int i = 0; i < count; ++i) {
        // Entries across the top, 20% to 80% of the width; each bends towards the middle
        // (heading +y, a positive kappa turns towards -x): the bevel turned to side -1 on the
        // left half, which turns the misalignment and the roll offset with it.
        const double f = count == 1 ? 0.5 : 0.2 + 0.6 * i / (count - 1);
        PureInsertionTruth truth;
        truth.entry.position = {lo.x() + f * (hi.x() - lo.x()), scenario.entry.position.y()};
        truth.entry.angle_rad = scenario.entry.angle_rad;
        const double side = truth.entry.position.x() < 0.5 * (lo.x() + hi.x()) ? -1.0 : 1.0;
        truth.kappa_per_mm = side * kappa_true;
        truth.depth_mm = depth_mm;
        truth.misalignment_rad = misalignment;
        truth.roll_offset_rad = degToRad(roll_offsets_deg[static_cast<std::size_t>(i)]);
        SimulatedPureInsertion insertion(camera, phantom, truth);
        vision::TipTracker tracker({}, calibration.px_per_mm, truth.entry);
        FilmedInsertion filmed;
        filmed.roll_offset_deg = roll_offsets_deg[static_cast<std::size_t>(i)];
        while (!insertion.done()) {
            const SimulatedPureInsertion::Step step = insertion.next();
            rectifier.rectify(step.frame.image, rectified);
            const vision::TipEstimate e = tracker.update(
                rectified, vision::InsertionPrior{step.depth_increment_mm, side * kappa_planned});
            if (e.found) {
                filmed.tips_mm.push_back(e.tip.position);
            }
            filmed.true_out_of_plane_mm = step.out_of_plane_mm;
        }
        out.push_back(std::move(filmed));
    }
    return out;
}

}  // namespace needlesteer::camera
