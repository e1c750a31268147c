#include "hw/simulated/simulated_rig.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "core/common/angles.h"
#include "core/kinematics/vertical_pose_solver.h"
#include "core/kinematics/viper_s650.h"

namespace needlesteer {
namespace {

SerialManipulator armOf(const SimulatedRigOptions& options) {
    if (options.arm) {
        return *options.arm;
    }
    SerialManipulator arm = viperS650();
    arm.setToolFrame(DualQuaternion::fromTranslation({0.0, 0.0, options.tool_length_m}));
    return arm;
}

}  // namespace

JointVector simulatedHomePose(const SerialManipulator& arm, const SimulatedRigOptions& options) {
    // The holder straight above the entry point by the needle's free length.
    const Eigen::Vector3d holder =
        options.entry_base_m + Eigen::Vector3d(0.0, 0.0, options.needle_length_m);
    const VerticalPoseSolution s = findVerticalPose(arm, holder, options.home_joint6_rad);
    if (!s.converged) {
        std::ostringstream m;
        m << "simulated rig (" << options.arm_name
          << "): no home pose puts the needle vertical above the entry point ("
          << options.entry_base_m.transpose() << ") m; residual " << s.residual
          << (s.joint_outside_limits >= 0
                  ? ", joint " + std::to_string(s.joint_outside_limits + 1) + " beyond its limits"
                  : std::string());
        throw std::runtime_error(m.str());
    }
    return s.q;
}

namespace {

SimulatedViperOptions viperAt(SimulatedViperOptions options, const JointVector& home,
                              const std::string& arm_name) {
    options.initial_position = home;
    options.name = "simulated " + arm_name;
    return options;
}

}  // namespace

TissueOptions simulatedTissueOptions(const Scenario& scenario, const SimulatedRigOptions& rig) {
    TissueOptions options = rig.tissue;
    if (!(options.dc_window_mm > 0.0)) {
        options.dc_window_mm = scenario.duty_cycle.delta_s_mm;
    }
    options.needle_length_mm = 1e3 * rig.needle_length_m;
    return options;
}

SimulatedRig::SimulatedRig(const Scenario& scenario, const SimulatedRigOptions& options)
    : scenario_(scenario),
      name_("simulated rig (" + options.arm_name + ", needle in tissue)"),
      arm_(armOf(options)),
      plane_(scenario.entry, options.entry_base_m, options.image_x_base),
      home_(simulatedHomePose(arm_, options)),
      viper_(arm_, viperAt(options.viper, home_, options.arm_name)),
      tissue_(scenario, plane_, simulatedTissueOptions(scenario, options)) {
    tissue_.reset(trueHolderPose());
    positions_ = viper_.positions();
}

Eigen::Isometry3d SimulatedRig::trueHolderPose() const {
    return arm_.fkm(viper_.truePositions()).toTransform();
}

SteeringConfig SimulatedRig::steeringConfig() const {
    return steeringConfigFor(scenario_, arm_);
}

SteeringConfig steeringConfigFor(const Scenario& scenario, const SerialManipulator& arm) {
    SteeringConfig c;
    c.duty_cycle.omega_ref_rad_s =
        std::min(degToRad(scenario.duty_cycle.omega_ref_deg_s), 0.9 * arm.joint(5).max_speed);
    c.duty_cycle.delta_s_mm = scenario.duty_cycle.delta_s_mm;
    c.duty_cycle.turns_per_cycle = scenario.duty_cycle.turns_per_cycle;
    c.duty_cycle.joint6_lower_rad = arm.joint(5).lower_limit;
    c.duty_cycle.joint6_upper_rad = arm.joint(5).upper_limit;
    c.max_depth_mm = scenario.needle.max_depth_mm;
    c.kappa_max_per_mm = scenario.needle.kappa_max_per_mm;
    c.entry = scenario.entry;
    return c;
}

bool SimulatedRig::read(double t, double dt) {
    const bool ok = viper_.read(t, dt);
    const double elapsed = started_ ? t - last_t_ : 0.0;
    last_t_ = t;
    started_ = true;
    tissue_.update(trueHolderPose(), elapsed);
    positions_ = viper_.positions();
    faults_.store(viper_.faults(), std::memory_order_release);
    return ok;
}

bool SimulatedRig::write(double t, double dt) {
    viper_.commands() = commands_;
    return viper_.write(t, dt);
}

void SimulatedRig::emergencyStop() noexcept {
    viper_.emergencyStop();
    faults_.fetch_or(robotFaultBit(RobotFault::EmergencyStop), std::memory_order_acq_rel);
}

void SimulatedRig::releaseEmergencyStop() {
    viper_.releaseEmergencyStop();
    faults_.store(viper_.faults(), std::memory_order_release);
}

}  // namespace needlesteer
