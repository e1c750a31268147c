#include "hw/robot/plugin_robot.h"

namespace needlesteer {

namespace {

std::unique_ptr<LoadedRobotPlugin> load(const SerialManipulator& arm, const std::string& path,
                                        const std::string& options,
                                        std::optional<JointVector> initial_joints) {
    RobotPluginRequest request;
    request.path = path;
    request.options = options;
    request.arm = &arm;
    request.initial_joints = std::move(initial_joints);
    return loadRobotPlugin(request);
}

}  // namespace

PluginRobot::PluginRobot(const SerialManipulator& arm, const std::string& path,
                         const std::string& options, std::optional<JointVector> initial_joints)
    : arm_(std::make_unique<const SerialManipulator>(arm)),
      plugin_(load(*arm_, path, options, std::move(initial_joints))),
      name_(plugin_->describe()) {}

bool PluginRobot::onConfigure() {
    const bool ok = driver().onConfigure();
    positions_ = driver().positions();
    faults_.store(driver().faults(), std::memory_order_release);
    return ok;
}

bool PluginRobot::read(double t, double dt) {
    RobotHardware& d = driver();
    const bool ok = d.read(t, dt);
    positions_ = d.positions();
    faults_.store(d.faults(), std::memory_order_release);
    return ok;
}

bool PluginRobot::write(double t, double dt) {
    RobotHardware& d = driver();
    d.commands() = commands_;
    return d.write(t, dt);
}

void PluginRobot::emergencyStop() noexcept {
    driver().emergencyStop();
    faults_.fetch_or(robotFaultBit(RobotFault::EmergencyStop), std::memory_order_acq_rel);
}

void PluginRobot::releaseEmergencyStop() {
    driver().releaseEmergencyStop();
    faults_.store(driver().faults(), std::memory_order_release);
}

}  // namespace needlesteer
