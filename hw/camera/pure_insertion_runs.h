#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/scenario/scenario.h"
#include "core/vision/camera_calibration.h"

// Pure insertions (DC = 0) on the simulated rig's camera, as the calibration runs them: the
// natural curvature identification (section VI-A) and the bevel alignment (section VI,
// core/vision/bevel_alignment.h). Each insertion enters across the top of the workspace and
// bends towards its middle, with the holder turned by its roll offset; the needle is the
// scenario's simulated truth -- its natural curvature, the bevel's misalignment in the holder
// when the tissue has it on -- filmed by the simulated camera placed as the console's (the
// scenario's seed) and tracked with `calibration`, so what comes back carries the camera's,
// the tracker's and the calibration's errors like a real insertion. Blocking: run it off the
// GUI thread.
namespace needlesteer::camera {

struct FilmedInsertion {
    double roll_offset_deg = 0.0;
    std::vector<Eigen::Vector2d> tips_mm;  // what the tracker found, plane mm, entry first
    double true_out_of_plane_mm = 0.0;     // the true tip's at the end: for tests and reports
};

// The simulated camera of `scenario` (placed as the console's, at `fps`) calibrated as an operator
// would: a chessboard laid in the plane, detected and fitted (simulated_calibration.h). What the
// command-line alignment and the simulator track pure insertions with.
vision::CameraCalibration calibrateSimulatedCameraFor(const Scenario& scenario, double fps);

// One insertion per roll offset (all 0 for the curvature identification). Throws
// std::runtime_error when the scenario has no simulation block.
std::vector<FilmedInsertion> filmPureInsertions(const Scenario& scenario, double fps,
                                                const std::vector<double>& roll_offsets_deg,
                                                double depth_mm,
                                                const vision::CameraCalibration& calibration);

}  // namespace needlesteer::camera
