#pragma once

#include <cstdint>

#include "core/geometry/configuration.h"
#include "core/vision/camera_frame.h"
#include "hw/camera/phantom_scene.h"
#include "hw/camera/simulated_camera.h"

// A pure insertion (duty cycle 0: the needle follows its natural curvature, section VI-A's
// identification procedure) as the simulated camera films it: the needle advances at a
// constant speed along the arc of the tissue's true curvature from the true entry, and
// every frame is rendered at its capture time. It stands in for the simulated rig where
// only the camera is needed (curvature identification in the calibration wizard, the
// accuracy tests, the benchmark); the rig itself drives a SimulatedCamera through
// setNeedle(). The truth stays here: a tracker gets only the frames and the depth
// increments, which the robot would report.
namespace needlesteer::camera {

struct PureInsertionTruth {
    Configuration entry;          // true q_init
    double kappa_per_mm = 0.004;  // true natural curvature, signed
    double depth_mm = 120.0;      // final insertion depth
    double speed_mm_s = 15.0;
};

class SimulatedPureInsertion {
  public:
    struct Step {
        vision::CameraFrame frame;
        double depth_mm = 0.0;            // inserted depth at the frame's capture
        double depth_increment_mm = 0.0;  // since the previous frame: what the robot reports
        Configuration true_tip;           // truth, for tests only
    };

    // `scene` is the phantom without needle; the camera renders it with the growing needle.
    SimulatedPureInsertion(SimulatedCamera& camera, const PhantomScene& scene,
                           const PureInsertionTruth& truth);

    bool done() const { return depth_mm_ >= truth_.depth_mm; }
    // Advances one frame period (1 / fps) and renders the frame.
    Step next();

    const PureInsertionTruth& truth() const { return truth_; }
    // True tip at a given depth (the arc of the unicycle model).
    Configuration tipAt(double depth_mm) const;

  private:
    SimulatedCamera& camera_;
    PhantomScene scene_;
    PureInsertionTruth truth_;
    double depth_mm_ = 0.0;
    std::int64_t index_ = 0;
};

}  // namespace needlesteer::camera
