#pragma once

#include <memory>
#include <optional>

#include "core/kinematics/serial_manipulator.h"
#include "core/scenario/scenario.h"
#include "hw/robot/local_rig.h"
#include "hw/simulated/needle_tissue_model.h"
#include "hw/simulated/plane_frame.h"
#include "hw/simulated/simulated_rig.h"
#include "hw/simulated/simulated_world.h"
#include "hw/simulated/world_tap.h"

// The needle in the simulated tissue for an arm the simulated rig does not simulate itself:
// a robot plugin's, the simulated arm built as a plugin (libneedlesteer-robot-simulated.so).
// Only the arm is the plugin's; the tissue and the camera's feed are the simulated rig's
// (NeedleTissueModel, WorldTap), set up as SimulatedRig sets them up (the same plane frame
// and home pose, SimulatedRigOptions).
//
// A plugin exposes no truth, only what a driver exposes: so after every control cycle the
// tissue moves with the holder pose that the arm's *measured* joints give through the
// controller's own kinematics (the arm model the plugin was created with). The encoders'
// noise and quantisation therefore reach the needle (2e-6 rad of noise moves the holder by
// about a micrometre), where SimulatedRig drives it from the true joints. The controller
// never reads anything back from here: the camera alone sees the needle.
namespace needlesteer {

class SimulatedTissue : public CycleObserver {
  public:
    // `home`: the joints the arm starts at, with the needle's tip on the entry point.
    SimulatedTissue(const Scenario& scenario, const SerialManipulator& arm, const JointVector& home,
                    const SimulatedRigOptions& options, std::shared_ptr<SimulatedWorldFeed> feed);
    SimulatedTissue(const SimulatedTissue&) = delete;  // the tap refers to the tissue
    SimulatedTissue& operator=(const SimulatedTissue&) = delete;

    void afterCycle(const TelemetrySample& sample) noexcept override;

    // Truth: for the camera, the simulator's scoring and tests.
    const NeedleTissueModel& tissue() const { return tissue_; }

  private:
    SerialManipulator arm_;
    PlaneFrame plane_;
    NeedleTissueModel tissue_;
    std::optional<WorldTap> tap_;
    double last_t_ = 0.0;
    bool started_ = false;
};

}  // namespace needlesteer
