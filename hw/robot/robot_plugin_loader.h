#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "hw/robot/robot.h"
#include "hw/robot/robot_plugin.h"

// Loads a robot driver plugin (robot_plugin.h) and hands back its RobotHardware, to be driven
// through Robot like any built-in backend. Every refusal is a RobotPluginError naming the
// file and the reason: missing or not a regular file, not loadable (the dynamic loader's
// message), not a needlesteer robot plugin (no entry point, or a null descriptor), built for
// another ABI version (both versions named), or refused by the plugin's own create().
namespace needlesteer {

class RobotPluginError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct RobotPluginRequest {
    std::string path;
    std::string options;                        // passed to create() as context.options
    const SerialManipulator* arm = nullptr;     // must outlive the plugin
    std::optional<JointVector> initial_joints;  // for a simulated arm's start
};

// A loaded plugin: the library and the hardware it created. Destroying it destroys the
// hardware (through the plugin's destroy) and then unloads the library.
class LoadedRobotPlugin {
  public:
    ~LoadedRobotPlugin();
    LoadedRobotPlugin(const LoadedRobotPlugin&) = delete;
    LoadedRobotPlugin& operator=(const LoadedRobotPlugin&) = delete;

    RobotHardware& hardware() { return *hardware_; }
    const RobotHardware& hardware() const { return *hardware_; }
    const std::string& name() const { return name_; }
    const std::string& path() const { return path_; }
    // "robot plugin 'NAME' (PATH)", the prefix of every message about it.
    std::string describe() const;

  private:
    friend std::unique_ptr<LoadedRobotPlugin> loadRobotPlugin(const RobotPluginRequest&);
    LoadedRobotPlugin() = default;
    void* library_ = nullptr;
    const RobotPluginDescriptor* descriptor_ = nullptr;
    RobotHardware* hardware_ = nullptr;
    std::string name_;
    std::string path_;
    JointVector initial_joints_ = JointVector::Zero();
};

// What a plugin file declares, read without creating anything: for validating a
// configuration or a command line before the rig is built.
struct RobotPluginInfo {
    std::string path;  // absolute
    std::string name;
    std::uint32_t abi_version = 0;
};
RobotPluginInfo probeRobotPlugin(const std::string& path);

std::unique_ptr<LoadedRobotPlugin> loadRobotPlugin(const RobotPluginRequest& request);

// Configures and activates the plugin's hardware through `robot`; false with `error` saying
// which step failed and the plugin's errorMessage(), e.g.
//   robot plugin 'test arm' (/path/libx.so) did not activate: the brakes did not release
bool bringUpRobotPlugin(LoadedRobotPlugin& plugin, Robot& robot, std::string& error);

}  // namespace needlesteer
