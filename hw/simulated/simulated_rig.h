#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/control/steering_cycle.h"
#include "core/kinematics/serial_manipulator.h"
#include "core/scenario/scenario.h"
#include "hw/robot/robot_hardware.h"
#include "hw/simulated/needle_tissue_model.h"
#include "hw/simulated/plane_frame.h"
#include "hw/simulated/simulated_viper.h"

// The default rig: the simulated Viper with its needle holder, and the needle in the
// simulated tissue of a scenario. To the controller it is just a RobotHardware (joint
// positions in, joint commands out); the truth -- the tip configuration, the needle polyline
// for the simulated camera, the true joints -- is exposed separately, for the camera and for
// scoring only. read(t, dt) advances the arm's servos and then the needle to time t, so the rig
// runs in whatever time its caller steps it: real time under the real-time loop, simulated
// time (faster than real time, deterministic) in tests and in `needlesteer simulate`.
//
// Home pose: the needle vertical (pointing down) with its tip on the phantom's entry point,
// joints 1-5 found by the kinematics (findVerticalPose), joint 6 at the calibrated bevel
// angle -- -90 deg by default, where the Viper's +-360 deg joint 6 can make a full turn either
// way from both bevel sides.
//
// The arm is the built-in Viper s650 unless SimulatedRigOptions::arm names another (a URDF
// arm, core/arm/shipped_arms.h): its servos then move within that arm's limits and speeds.
namespace needlesteer {

struct SimulatedRigOptions {
    // The arm, base frame to needle holder (armWithNeedleHolder in core/arm/shipped_arms.h).
    // Unset: the built-in Viper s650 DH model with the holder tool_length_m along its
    // tool-changer z axis. The base frame is the one entry_base_m and image_x_base are in.
    std::optional<SerialManipulator> arm;
    std::string arm_name = "Viper s650";            // for name() and messages
    SimulatedViperOptions viper;                    // initial_position is replaced by the home pose
    Eigen::Vector3d entry_base_m{0.45, 0.0, 0.05};  // the entry point in the base frame
    Eigen::Vector3d image_x_base{0.0, 1.0, 0.0};    // see plane_frame.h
    double tool_length_m = 0.05;                    // the Viper's tool changer -> needle holder
    double needle_length_m = 0.20;                  // needle holder -> needle tip
    double home_joint6_rad = -1.5707963267948966;
    TissueOptions tissue;  // dc_window_mm <= 0: the scenario's delta_s_mm
};

// The steering configuration a scenario implies for an arm (what SimulatedRig::steeringConfig
// returns for its own): the duty-cycle parameters, the identified kappa_max and the entry for
// the model tip, the max depth, joint 6's range, and the spin speed capped at 90 % of joint 6's
// speed limit. For any robot backend, a plugin's as well.
SteeringConfig steeringConfigFor(const Scenario& scenario, const SerialManipulator& arm);

// The simulated rig's home pose for `arm` (the needle vertical, its holder the needle's free
// length above the entry point, joint 6 at home_joint6_rad): where SimulatedRig starts, and
// where a plugin's simulated arm is created. Throws std::runtime_error naming the point when
// no pose reaches it.
JointVector simulatedHomePose(const SerialManipulator& arm, const SimulatedRigOptions& options);

// The tissue options SimulatedRig gives its NeedleTissueModel for `scenario`.
TissueOptions simulatedTissueOptions(const Scenario& scenario, const SimulatedRigOptions& options);

class SimulatedRig : public RobotHardware {
  public:
    // Throws std::runtime_error (naming the point) when no home pose reaches the entry.
    explicit SimulatedRig(const Scenario& scenario, const SimulatedRigOptions& options = {});

    // The kinematic model with the needle-holder tool frame: what the controller uses.
    const SerialManipulator& arm() const { return arm_; }
    const JointVector& homePose() const { return home_; }
    // The steering configuration the scenario implies (duty-cycle parameters, the identified
    // kappa_max and entry for the model tip, max depth, joint 6 range). The spin speed is the
    // scenario's omega_ref, capped at 90 % of the arm's joint 6 speed limit (a UR5e's wrist
    // turns at 180 deg/s, the Viper's at 600): the cycle is then longer, its DC the same.
    SteeringConfig steeringConfig() const;
    const PlaneFrame& planeFrame() const { return plane_; }

    // Truth: for the simulated camera and for scoring, never for the controller.
    const NeedleTruth& truth() const { return tissue_.truth(); }
    const std::vector<Eigen::Vector2d>& needlePolyline() const { return tissue_.polyline(); }
    const NeedleTissueModel& tissue() const { return tissue_; }
    Eigen::Isometry3d trueHolderPose() const;
    // Fault injection and the true joints.
    SimulatedViper& viper() { return viper_; }
    const SimulatedViper& viper() const { return viper_; }

    const char* name() const override { return name_.c_str(); }
    bool onConfigure() override { return viper_.onConfigure(); }
    bool onActivate() override { return viper_.onActivate(); }
    bool onDeactivate() override { return viper_.onDeactivate(); }
    bool onError() override { return viper_.onError(); }
    bool read(double t, double dt) override;
    bool write(double t, double dt) override;
    void emergencyStop() noexcept override;
    void releaseEmergencyStop() override;

  private:
    Scenario scenario_;
    std::string name_;
    SerialManipulator arm_;
    PlaneFrame plane_;
    JointVector home_;
    SimulatedViper viper_;
    NeedleTissueModel tissue_;
    double last_t_ = 0.0;
    bool started_ = false;
};

}  // namespace needlesteer
