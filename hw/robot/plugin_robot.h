#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/kinematics/serial_manipulator.h"
#include "hw/robot/robot_hardware.h"
#include "hw/robot/robot_plugin_loader.h"

// A robot driver plugin as an owned RobotHardware, what a rig assembly (RigHardware, local_rig.h)
// holds: it owns the arm model the plugin is created with (a plugin may keep a reference to
// it), then the loaded plugin, and forwards every call to the plugin's hardware -- the
// positions and faults copied after read(), the commands before write(), on the control
// thread and without allocating. Its name is the loader's "robot plugin 'NAME' (PATH)", so
// that a lifecycle step that fails is reported as the loader reports it.
namespace needlesteer {

class PluginRobot : public RobotHardware {
  public:
    // Loads the plugin (loadRobotPlugin) with `arm` and, for a simulated arm, the joints it
    // starts at. Throws RobotPluginError with the loader's reason.
    PluginRobot(const SerialManipulator& arm, const std::string& path, const std::string& options,
                std::optional<JointVector> initial_joints);

    const LoadedRobotPlugin& plugin() const { return *plugin_; }
    const SerialManipulator& arm() const { return *arm_; }

    const char* name() const override { return name_.c_str(); }
    bool onInit() override { return driver().onInit(); }
    bool onConfigure() override;
    bool onActivate() override { return driver().onActivate(); }
    bool onDeactivate() override { return driver().onDeactivate(); }
    bool onError() override { return driver().onError(); }
    const char* errorMessage() const noexcept override {
        return plugin_->hardware().errorMessage();
    }
    bool read(double t, double dt) override;
    bool write(double t, double dt) override;
    void emergencyStop() noexcept override;
    void releaseEmergencyStop() override;

  private:
    RobotHardware& driver() { return plugin_->hardware(); }

    // Declared in this order: the plugin's hardware is destroyed (its destroy()) before the
    // arm model it was given, whose address stays fixed however the PluginRobot is moved.
    std::unique_ptr<const SerialManipulator> arm_;
    std::unique_ptr<LoadedRobotPlugin> plugin_;
    std::string name_;
};

}  // namespace needlesteer
