#include "hw/simulated/simulated_rig_factory.h"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <stdexcept>

#include "core/common/angles.h"
#include "hw/simulated/world_tap.h"

namespace needlesteer {

namespace {

PidGains gains(const PidTriple& g) {
    return PidGains{g.kp, g.ki, g.kd};
}

// Publishes what the simulated rig's camera films after every control cycle.
class WorldObserver : public CycleObserver {
  public:
    WorldObserver(const SimulatedRig& rig, std::shared_ptr<SimulatedWorldFeed> feed)
        : tap_(rig.tissue(), std::move(feed)) {}
    void afterCycle(const TelemetrySample& sample) noexcept override { tap_.publish(sample); }

  private:
    WorldTap tap_;
};

}  // namespace

Scenario simulatedWorldOf(Scenario scenario) {
    if (!scenario.simulation) {
        SimulationTruth truth;
        truth.kappa_max_true_per_mm = scenario.needle.kappa_max_per_mm;
        truth.tissue = TissueEffects::ideal();
        scenario.simulation = truth;
    }
    return scenario;
}

SimulatedRigOptions simulatedRigOptions(const RigConfig& config, SimulatedRigOptions base) {
    // The tissue measures the spinning fraction over one duty cycle of the controller.
    base.tissue.dc_window_mm = config.duty_cycle.delta_s_mm;
    if (config.robot.arm.arm != "viper_s650") {
        // A URDF arm: its tip link is the needle holder (robot.arm, robot.urdf).
        base.arm = rigArm(config);
        base.arm_name = config.robot.arm.arm;
        return base;
    }
    const ToolTransform& tool = config.needle_holder;
    if (tool.translation_mm[0] != 0.0 || tool.translation_mm[1] != 0.0 ||
        tool.rotation_deg[0] != 0.0 || tool.rotation_deg[1] != 0.0 || tool.rotation_deg[2] != 0.0) {
        throw std::runtime_error(
            "the simulated rig models a needle holder along the flange's z axis only; set "
            "needle_holder.translation_mm to [0, 0, z] and rotation_deg to [0, 0, 0]");
    }
    if (!(tool.translation_mm[2] > 0.0)) {
        throw std::runtime_error(
            "needle_holder.translation_mm[2] must be above 0 mm for the simulated rig");
    }
    base.tool_length_m = tool.translation_mm[2] * 1e-3;
    return base;
}

SteeringConfig steeringConfigFor(const SimulatedRig& rig, const Scenario& scenario,
                                 const RigConfig& config) {
    return steeringConfigFor(rig.arm(), scenario, config);
}

SteeringConfig steeringConfigFor(const SerialManipulator& arm, const Scenario& scenario,
                                 const RigConfig& config) {
    SteeringConfig c = steeringConfigFor(scenario, arm);
    c.duty_cycle.omega_ref_rad_s = degToRad(config.duty_cycle.omega_ref_deg_s);
    const double spin_limit = 0.9 * arm.joint(5).max_speed;
    if (c.duty_cycle.omega_ref_rad_s > spin_limit) {
        std::ostringstream m;
        m << "duty_cycle.omega_ref_deg_s (" << config.duty_cycle.omega_ref_deg_s
          << ") is above 90 % of the arm's joint 6 speed limit (" << radToDeg(spin_limit)
          << " deg/s for " << config.robot.arm.arm << "); lower it";
        throw std::runtime_error(m.str());
    }
    c.duty_cycle.delta_s_mm = config.duty_cycle.delta_s_mm;
    // The bevel alignment's roll comes from the configuration only, never from the tissue.
    c.duty_cycle.bevel_roll_rad = degToRad(config.needle.bevel_roll_deg);
    c.insertion.tilt = gains(config.insertion_pid.tilt);
    c.insertion.lateral = gains(config.insertion_pid.lateral);
    c.insertion.depth = gains(config.insertion_pid.depth);
    c.max_depth_mm = std::min(scenario.needle.max_depth_mm, config.limits.max_depth_mm);
    for (int j = 0; j < 5; ++j) {
        c.following_error_limit(j) = degToRad(config.limits.following_error_deg);
    }
    // (3) at DC = 1: the fastest insertion the duty cycling will command.
    const double t_rot = 2.0 * kPi * c.duty_cycle.turns_per_cycle / c.duty_cycle.omega_ref_rad_s;
    const double nu_max = c.duty_cycle.delta_s_mm / t_rot;
    if (nu_max > config.limits.max_insertion_speed_mm_s) {
        std::ostringstream m;
        m << "delta_s / T_rot = " << nu_max << " mm/s is above limits.max_insertion_speed_mm_s ("
          << config.limits.max_insertion_speed_mm_s
          << "); lower duty_cycle.delta_s_mm or omega_ref_deg_s";
        throw std::runtime_error(m.str());
    }
    return c;
}

RigHardwareFactory simulatedRigFactory(Scenario scenario, RigConfig config,
                                       std::shared_ptr<SimulatedWorldFeed> feed,
                                       SimulatedRigOptions base) {
    return [scenario = simulatedWorldOf(std::move(scenario)), config = std::move(config),
            feed = std::move(feed), base]() {
        auto rig = std::make_unique<SimulatedRig>(scenario, simulatedRigOptions(config, base));
        SimulatedRig& simulated = *rig;
        RigHardware hardware(std::move(rig), simulated.arm(),
                             steeringConfigFor(simulated, scenario, config), simulated.name());
        if (feed) {
            hardware.observer = std::make_unique<WorldObserver>(simulated, feed);
        }
        return hardware;
    };
}

LocalRigOptions localRigOptions(const RigConfig& config, RigClock clock) {
    LocalRigOptions options;
    options.clock = clock;
    options.loop.rate_hz = config.control_loop.rate_hz;
    options.loop.late_wakeup_limit_s = config.control_loop.max_wake_latency_ms * 1e-3;
    options.loop.thread_name = "ns-control";
    options.speed = config.robot.simulation_speed;
    options.limits.max_depth_mm = config.limits.max_depth_mm;
    return options;
}

}  // namespace needlesteer
