#include "hw/simulated/plugin_rig_factory.h"

#include <optional>
#include <stdexcept>

#include "hw/robot/plugin_robot.h"
#include "hw/simulated/simulated_rig_factory.h"
#include "hw/simulated/simulated_tissue.h"

namespace needlesteer {

RigHardwareFactory pluginRigFactory(Scenario scenario, RigConfig config,
                                    std::shared_ptr<SimulatedWorldFeed> feed,
                                    SimulatedRigOptions base) {
    if (config.robot.plugin.empty()) {
        throw std::runtime_error(
            "robot.plugin: expected the path of a robot plugin for backend \"plugin\"");
    }
    return [scenario = std::move(scenario), config = std::move(config), feed = std::move(feed),
            base]() {
        const SerialManipulator arm = rigArm(config);
        SimulatedRigOptions options = base;
        options.arm_name = config.robot.arm.arm;
        options.tissue.dc_window_mm = config.duty_cycle.delta_s_mm;
        // Where a simulated arm starts; an arm the home pose is out of reach for is a real
        // arm's business (its driver reads where it is), and the simulated arm says so below.
        std::optional<JointVector> home;
        std::string no_home;
        try {
            home = simulatedHomePose(arm, options);
        } catch (const std::runtime_error& e) {
            no_home = e.what();
        }
        auto robot = std::make_unique<PluginRobot>(arm, config.robot.plugin,
                                                   config.robot.plugin_options, home);
        const bool simulated_arm = robot->plugin().name() == kSimulatedArmPluginName;
        if (simulated_arm && !home) {
            throw std::runtime_error(no_home);
        }
        const SteeringConfig steering = steeringConfigFor(arm, scenario, config);
        std::string description =
            std::string(robot->name()) + ", arm " + config.robot.arm.arm +
            (simulated_arm ? ", the needle in simulated tissue" : ", no simulated needle");
        RigHardware hardware(std::move(robot), arm, steering, std::move(description));
        if (simulated_arm) {
            hardware.observer = std::make_unique<SimulatedTissue>(simulatedWorldOf(scenario), arm,
                                                                  *home, options, feed);
        }
        return hardware;
    };
}

}  // namespace needlesteer
