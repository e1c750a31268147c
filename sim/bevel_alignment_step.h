#pragma once

#include "core/scenario/scenario.h"
#include "core/vision/bevel_alignment.h"

// The calibration's bevel alignment (core/vision/bevel_alignment.h) as `simulate
// --align-bevel` runs it before an insertion, the way an operator runs the wizard's page: pure
// insertions at the roll offsets -30, -15, 0, 15, 30 deg filmed by this run's simulated camera
// (calibrated from a chessboard view), tracked, and fitted. Only what the camera saw reaches
// the fit; the world's misalignment stays in the world.
namespace needlesteer::sim {

// `scenario` is the run's world (its laws drawn); `rig_roll_deg` the roll already configured.
// Throws std::runtime_error when the camera cannot be calibrated or the scenario has no
// simulation block, and the fit's own exceptions for unusable trajectories.
vision::BevelAlignment alignBevelOnSimulatedCamera(const Scenario& scenario, double camera_fps,
                                                   double rig_roll_deg);

}  // namespace needlesteer::sim
