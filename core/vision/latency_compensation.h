#pragma once

#include <optional>

#include "core/common/telemetry_history.h"
#include "core/geometry/configuration.h"

// A tip the camera saw at a frame's capture time, carried forward to now along the
// insertion model (the unicycle of section II: the tip advances by the depth the robot
// inserted since, on an arc of the mean curvature kappa_max (1 - DC), (2)), so that the
// replanner gets where the needle is, not where it was when the frame was exposed.
namespace needlesteer::vision {

// Along one arc of signed curvature `curvature_per_mm` by `depth_increment_mm`.
Configuration carryForward(const Configuration& tip, double depth_increment_mm,
                           double curvature_per_mm);

// From `capture_t_s` to `now_t_s` through the telemetry history: piecewise, each stretch
// at the curvature of the duty cycle and direction in force. nullopt when the history does
// not reach back to the capture time (the frame is older than the history's capacity).
std::optional<Configuration> carryForward(const Configuration& tip_at_capture, double capture_t_s,
                                          double now_t_s, const TelemetryHistory& history,
                                          double kappa_max_per_mm);

}  // namespace needlesteer::vision
