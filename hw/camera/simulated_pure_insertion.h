#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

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
//
// The bevel may be rolled off the phantom plane -- by the tissue's misalignment in the holder
// and by the roll offset the holder is turned by (the bevel alignment's insertions, core/vision/
// bevel_alignment.h) -- and the needle then bends in a plane tilted by m = misalignment + roll
// offset about its entry heading h: with n the in-plane normal towards positive curvature and z
// out of the plane, the tip at arc length s is
//   p(s) = p0 + sin(kappa s) / kappa h + (1 - cos(kappa s)) / kappa (cos m n + sin m z),
// the exact arc of the bevel-tip model (core/needle/bevel_tip_needle.h) spun by m before the
// insertion, as the simulated tissue does (hw/simulated/needle_tissue_model.cpp). The camera
// sees the x, y projection; the out-of-plane part is truth.
namespace needlesteer::camera {

struct PureInsertionTruth {
    Configuration entry;          // true q_init
    double kappa_per_mm = 0.004;  // true natural curvature, signed
    double depth_mm = 120.0;      // final insertion depth
    double speed_mm_s = 15.0;
    double misalignment_rad = 0.0;  // the bevel's roll in the holder (the tissue's truth)
    double roll_offset_rad = 0.0;   // the holder's roll offset (what the robot turned it by)
};

class SimulatedPureInsertion {
  public:
    struct Step {
        vision::CameraFrame frame;
        double depth_mm = 0.0;            // inserted depth at the frame's capture
        double depth_increment_mm = 0.0;  // since the previous frame: what the robot reports
        Configuration true_tip;           // truth, for tests only
        double out_of_plane_mm = 0.0;     // truth, for tests only
    };

    // `scene` is the phantom without needle; the camera renders it with the growing needle.
    SimulatedPureInsertion(SimulatedCamera& camera, const PhantomScene& scene,
                           const PureInsertionTruth& truth);

    bool done() const { return depth_mm_ >= truth_.depth_mm; }
    // Advances one frame period (1 / fps) and renders the frame.
    Step next();

    const PureInsertionTruth& truth() const { return truth_; }
    // True tip at a given depth: the in-plane projection of the tilted arc (the arc of the
    // unicycle model when untilted), and its distance from the plane.
    Configuration tipAt(double depth_mm) const;
    double outOfPlaneAt(double depth_mm) const;
    // The projected needle from the entry to `depth_mm`, every `step_mm`.
    std::vector<Eigen::Vector2d> needleAt(double depth_mm, double step_mm = 0.5) const;

  private:
    SimulatedCamera& camera_;
    PhantomScene scene_;
    PureInsertionTruth truth_;
    double depth_mm_ = 0.0;
    std::int64_t index_ = 0;
};

}  // namespace needlesteer::camera
