#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

#include "app/controller/controller_backend.h"
#include "core/common/angles.h"
#include "core/control/faults.h"
#include "core/control/steering_cycle.h"
#include "core/scenario/scenario_loader.h"
#include "hw/robot/robot.h"
#include "hw/robot/simulated_rig.h"
#include "hw/robot/steering_loop.h"
#include "hw/rt/realtime_loop.h"
#include "hw/rt/spsc_channel.h"

// The default backend of the controller process: the simulated Viper s650 and the needle
// in the scenario's simulated tissue (hw/robot SimulatedRig), driven by the steering loop
// (hw/robot SteeringLoop: read -> duty-cycle FSM -> insertion PID -> write) under the
// real-time loop runner (hw/rt). The link thread talks to the control thread only through
// the loop's lock-free channels.
namespace needlesteer::controller {

namespace {

// Without --scenario: the seed's phantom (a 250 mm natural curvature radius, entry at the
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

// The simulated truth, copied out of the control thread after each cycle (trivially
// copyable for the lock-free LatestValue). It plays the world's part only: the backend
// reports it in the log for scoring; the controller and the console never read it.
struct TruthSnapshot {
    double x_mm = 0.0, y_mm = 0.0, angle_rad = 0.0, depth_mm = 0.0;
};

// The steering loop, plus the copy of the truth after every cycle.
class WorldTap : public RealtimeTask {
  public:
    WorldTap(SteeringLoop& loop, const SimulatedRig& rig, LatestValue<TruthSnapshot>& truth)
        : loop_(loop), rig_(rig), truth_(truth) {}
    void cycle(const CycleTiming& timing) noexcept override {
        loop_.cycle(timing);
        const NeedleTruth& t = rig_.truth();
        truth_.publish(
            TruthSnapshot{t.tip.position.x(), t.tip.position.y(), t.tip.angle_rad, t.depth_mm});
    }

  private:
    SteeringLoop& loop_;
    const SimulatedRig& rig_;
    LatestValue<TruthSnapshot>& truth_;
};

// One run of the rig, from its home pose: rebuilt by `reset`.
struct RigRun {
    RigRun(const Scenario& scenario, const LoopOptions& options)
        : rig(scenario),
          robot(rig),
          cycle(rig.arm(), rig.steeringConfig()),
          loop(robot, cycle, channels),
          tap(loop, rig, truth),
          runner(tap, options) {}
    SimulatedRig rig;
    Robot robot;
    SteeringCycle cycle;
    SteeringChannels channels;
    SteeringLoop loop;
    LatestValue<TruthSnapshot> truth;
    WorldTap tap;
    RealtimeLoop runner;
};

class SimulatedBackend : public ControllerBackend {
  public:
    SimulatedBackend(Scenario scenario, const ControllerOptions& options, EventLog& log)
        : scenario_(std::move(scenario)), log_(log) {
        loop_options_.rate_hz = options.rate_hz;
        if (std::getenv("NS_NO_LOCK"))
            loop_options_.lock_memory = false;
        if (std::getenv("NS_NO_FIFO"))
            loop_options_.realtime_priority = false;
        loop_options_.warn = [this](const std::string& w) { log_.write("control loop: " + w); };
        limits_.max_depth_mm = scenario_.needle.max_depth_mm;
        latest_.direction = 1;
    }
    ~SimulatedBackend() override { shutdown(); }

    bool open(std::string& error) {
        try {
            run_ = std::make_unique<RigRun>(scenario_, loop_options_);
        } catch (const std::exception& e) {
            error = e.what();
            return false;
        }
        if (!run_->robot.configure() || !run_->robot.activate()) {
            error = std::string("the simulated robot did not become active (") +
                    toString(run_->robot.state()) + ")";
            return false;
        }
        if (!run_->runner.start()) {
            error = "the control loop did not start";
            return false;
        }
        schedule_end_mm_ = 0.0;
        finish_reported_ = false;
        return true;
    }

    std::string description() const override {
        char text[160];
        std::snprintf(text, sizeof text, "%s, scenario '%s', control loop at %.0f Hz",
                      run_ ? run_->rig.name() : "simulated rig", scenario_.name.c_str(),
                      loop_options_.rate_hz);
        return text;
    }

    std::optional<Scenario> scenario() const override { return scenario_; }

    link::ControllerLimits limits() const override { return limits_; }

    bool loadSchedule(const DutyCycleSchedule& schedule, std::string&) override {
        run_->channels.schedule.publish(schedule);
        schedule_end_mm_ = schedule.endDepthMm();
        finish_reported_ = false;
        return true;
    }
    bool startInsertion(std::string& reason) override {
        return command(SteeringCommand::Start, reason);
    }
    bool resumeInsertion(std::string& reason) override {
        return command(SteeringCommand::Start, reason);
    }
    void holdMotion() override {
        if (run_ && !run_->channels.commands.tryPush(SteeringCommand::Stop)) {
            run_->robot.emergencyStop();  // cannot queue the stop: stop harder
        }
    }
    bool correctTip(const link::TipCorrection& c, std::string&) override {
        run_->channels.tip.publish(TipObservationMessage{c.x_mm, c.y_mm, c.angle_rad, c.depth_mm});
        return true;
    }
    bool reset(std::string& reason) override {
        log_.write("resetting the simulated rig to its home pose");
        run_->runner.stop();
        run_.reset();
        latest_ = TelemetrySample{};
        latest_.direction = 1;
        return open(reason);
    }

    link::BackendStatus status() const override {
        link::BackendStatus s;
        s.fault_flags = latest_.fault_flags;
        s.fault = faultNames(latest_.fault_flags);
        // The FSM stops at once when the schedule's end depth is reached (Fig. 5 STOP).
        s.insertion_done = schedule_end_mm_ > 0.0 &&
                           latest_.insertion_depth_mm >= schedule_end_mm_ - 1e-6 &&
                           latest_.fsm_state == DutyCycleState::Stop;
        return s;
    }

    std::size_t drainTelemetry(std::vector<TelemetrySample>& out) override {
        if (!run_) {
            return 0;
        }
        const std::size_t n =
            run_->channels.telemetry.drain([&](const TelemetrySample& s) { out.push_back(s); });
        if (n > 0) {
            latest_ = out.back();
        }
        if (!finish_reported_ && status().insertion_done) {
            finish_reported_ = true;
            reportTruth();
        }
        return n;
    }

    std::optional<Eigen::Matrix4d> endEffectorPose() const override {
        if (!run_) {
            return std::nullopt;
        }
        JointVector q;
        for (int i = 0; i < kArmJoints; ++i) {
            q(i) = latest_.joint_measured[static_cast<std::size_t>(i)];
        }
        if (std::getenv("NS_NO_FK"))
            return std::nullopt;
        return run_->rig.arm().fkm(q).toTransform().matrix();
    }

    void shutdown() override {
        if (!run_) {
            return;
        }
        holdMotion();
        std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a few held cycles
        run_->runner.stop();
        if (!std::getenv("NS_NO_DEACT"))
            run_->robot.deactivate();
        run_.reset();
    }

  private:
    bool command(SteeringCommand c, std::string& reason) {
        if (!run_->channels.commands.tryPush(c)) {
            reason = "the control thread's command queue is full";
            return false;
        }
        return true;
    }

    void reportTruth() {
        unsigned seen = 0;
        const auto truth = run_->truth.readIfNew(seen);
        if (!truth) {
            return;
        }
        const double error = std::hypot(truth->x_mm - scenario_.target.position.x(),
                                        truth->y_mm - scenario_.target.position.y());
        char text[200];
        std::snprintf(text, sizeof text,
                      "simulation truth at the end: tip (%.3f, %.3f) mm, %.2f deg, depth %.3f mm; "
                      "error to the target %.3f mm",
                      truth->x_mm, truth->y_mm, radToDeg(truth->angle_rad), truth->depth_mm, error);
        log_.write(text);
    }

    Scenario scenario_;
    EventLog& log_;
    LoopOptions loop_options_;
    link::ControllerLimits limits_;
    std::unique_ptr<RigRun> run_;
    TelemetrySample latest_;
    double schedule_end_mm_ = 0.0;
    bool finish_reported_ = false;
};

}  // namespace

std::unique_ptr<ControllerBackend> makeBackend(const ControllerOptions& options, EventLog& log,
                                               std::string& error) {
    Scenario scenario;
    try {
        scenario = options.scenario ? *options.scenario
                                    : parseScenario(kDefaultScenario, "built-in scenario");
    } catch (const std::exception& e) {
        error = e.what();
        return nullptr;
    }
    auto backend = std::make_unique<SimulatedBackend>(std::move(scenario), options, log);
    if (!backend->open(error)) {
        return nullptr;
    }
    return backend;
}

}  // namespace needlesteer::controller
