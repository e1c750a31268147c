#include <cmath>
#include <cstdio>
#include <memory>

#include "app/controller/controller_backend.h"
#include "core/common/angles.h"
#include "core/scenario/scenario_loader.h"
#include "hw/robot/local_rig.h"
#include "hw/simulated/plugin_rig_factory.h"
#include "hw/simulated/simulated_rig_factory.h"
#include "hw/simulated/simulated_world.h"

// The controller process's robot backends, both the one rig assembly of the project
// (hw/robot/local_rig.h) on the real-time loop thread: the simulated Viper s650 (or the arm of
// --arm) with the needle in the scenario's simulated tissue (hw/simulated), the default; or a
// robot driver plugin (--robot plugin:PATH, hw/simulated/plugin_rig_factory.h), with the needle
// in the simulated tissue when the plugin is the simulated arm and none with any other. The
// link thread talks to the control thread only through the rig's lock-free channels.
namespace needlesteer::controller {

namespace {

// Without --scenario: the paper's phantom (a 250 mm natural curvature radius, entry at the
// top, pointing down), with a simulated tissue that behaves as identified.
constexpr const char* kDefaultScenario = R"({
  "format": "needlesteer.scenario/1",
  "name": "controller-default",
  "description": "needlesteer-controller's simulated rig when no scenario is given",
  "workspace": {"rect": [0, 0, 100, 170]},
  "obstacles": [],
  "entry": {"position": [40, 5], "angle_deg": 90},
  "target": {"position": [60, 125], "radius_mm": 1.0},
  "needle": {"kappa_max_per_mm": 0.004, "max_depth_mm": 160},
  "duty_cycle": {"omega_ref_deg_s": 360, "delta_s_mm": 1.0, "turns_per_cycle": 1},
  "simulation": {"seed": 1}
})";

// The rig configuration the command line implies: no configuration file here, so the
// scenario's duty cycling holds, and the arm and the plugin are the options'.
RigConfig rigConfigOf(const Scenario& scenario, const ControllerOptions& options) {
    RigConfig config;
    config.control_loop.rate_hz = options.rate_hz;
    config.duty_cycle.omega_ref_deg_s = scenario.duty_cycle.omega_ref_deg_s;
    config.duty_cycle.delta_s_mm = scenario.duty_cycle.delta_s_mm;
    config.robot.arm = options.arm;
    config.needle_holder = needleHolderDefault(options.arm);
    config.needle.bevel_roll_deg = options.bevel_roll_deg;
    if (options.robot == "plugin") {
        config.robot.backend = RobotBackend::Plugin;
        config.robot.plugin = options.robot_plugin;
        config.robot.plugin_options = options.plugin_options;
    }
    return config;
}

class LocalBackend : public ControllerBackend {
  public:
    LocalBackend(Scenario scenario, const ControllerOptions& options, EventLog& log)
        : scenario_(std::move(scenario)), feed_(std::make_shared<SimulatedWorldFeed>()), log_(log) {
        const RigConfig config = rigConfigOf(scenario_, options);
        LocalRigOptions rig_options = localRigOptions(config, RigClock::RealTime);
        rig_options.loop.realtime_priority = options.realtime_priority;
        rig_options.loop.lock_memory = options.lock_memory;
        rig_options.loop.warn = [&log](const std::string& w) { log.write("control loop: " + w); };
        rig_options.limits.max_depth_mm = scenario_.needle.max_depth_mm;
        RigHardwareFactory factory = options.robot == "plugin"
                                         ? pluginRigFactory(scenario_, config, feed_)
                                         : simulatedRigFactory(scenario_, config, feed_);
        rig_ = std::make_unique<LocalRig>(std::move(factory), rig_options);
        // A plugin other than the simulated arm moves a real arm: no simulated needle, no
        // phantom to record.
        simulated_world_ =
            options.robot != "plugin" || options.robot_plugin_name == kSimulatedArmPluginName;
    }
    ~LocalBackend() override { shutdown(); }

    std::string description() const override {
        return rig_->description() + ", scenario '" + scenario_.name + "'";
    }
    std::optional<Scenario> scenario() const override {
        return simulated_world_ ? std::optional<Scenario>(scenario_) : std::nullopt;
    }
    double telemetryRateHz() const override { return rig_->telemetryRateHz(); }
    ControllerLimits limits() const override { return rig_->limits(); }
    bool loadSchedule(const DutyCycleSchedule& schedule, std::string& reason) override {
        finish_reported_ = false;
        return rig_->loadSchedule(schedule, reason);
    }
    bool startInsertion(std::string& reason) override { return rig_->startInsertion(reason); }
    bool resumeInsertion(std::string& reason) override { return rig_->resumeInsertion(reason); }
    void holdMotion() override { rig_->holdMotion(); }
    bool correctTip(const TipCorrection& c, std::string& reason) override {
        return rig_->correctTip(c, reason);
    }
    bool reset(std::string& reason) override {
        truth_seen_ = 0;
        finish_reported_ = false;
        return rig_->reset(reason);
    }
    RigStatus status() const override { return rig_->status(); }
    std::size_t drainTelemetry(std::vector<TelemetrySample>& out) override {
        const std::size_t n = rig_->drainTelemetry(out);
        if (!finish_reported_ && rig_->status().insertion_done) {
            finish_reported_ = true;
            reportTruth();
        }
        return n;
    }
    std::optional<Eigen::Matrix4d> endEffectorPose() const override {
        return rig_->endEffectorPose();
    }
    void shutdown() override { rig_->shutdown(); }

  private:
    // The simulated truth at the end of the schedule, in the log for scoring: the world's
    // part only; the controller and the console never read it. Nothing with a real arm.
    std::string truthAtEnd() {
        const auto truth = feed_->truth.readIfNew(truth_seen_);
        if (!truth) {
            return {};
        }
        const double error = std::hypot(truth->tip_x_mm - scenario_.target.position.x(),
                                        truth->tip_y_mm - scenario_.target.position.y());
        char text[200];
        std::snprintf(text, sizeof text,
                      "simulation truth at the end: tip (%.3f, %.3f) mm, %.2f deg, depth %.3f mm; "
                      "error to the target %.3f mm",
                      truth->tip_x_mm, truth->tip_y_mm, radToDeg(truth->tip_angle_rad),
                      truth->depth_mm, error);
        return text;
    }

    void reportTruth() {
        if (const std::string line = truthAtEnd(); !line.empty()) {
            log_.write(line);
        }
    }

    Scenario scenario_;
    std::shared_ptr<SimulatedWorldFeed> feed_;
    EventLog& log_;
    std::unique_ptr<LocalRig> rig_;
    bool simulated_world_ = true;
    unsigned truth_seen_ = 0;
    bool finish_reported_ = false;
};

}  // namespace

std::unique_ptr<ControllerBackend> makeBackend(const ControllerOptions& options, EventLog& log,
                                               std::string& error) {
    try {
        Scenario scenario = options.scenario ? *options.scenario
                                             : parseScenario(kDefaultScenario, "built-in scenario");
        return std::make_unique<LocalBackend>(std::move(scenario), options, log);
    } catch (const std::exception& e) {
        error = e.what();
        return nullptr;
    }
}

}  // namespace needlesteer::controller
