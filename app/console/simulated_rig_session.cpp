#include "app/console/simulated_rig_session.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include <pthread.h>

#include "core/common/angles.h"
#include "core/control/faults.h"

namespace needlesteer::console {

namespace {

SimulatedRigOptions rigOptions(const RigConfig& config) {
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
    SimulatedRigOptions options;
    options.tool_length_m = tool.translation_mm[2] * 1e-3;
    return options;
}

PidGains gains(const PidTriple& g) {
    return PidGains{g.kp, g.ki, g.kd};
}

// The steering configuration: the scenario's (through the rig) with the rig configuration's
// duty cycling, gains and limits on top.
SteeringConfig steeringConfig(const SimulatedRig& rig, const Scenario& scenario,
                              const RigConfig& config) {
    SteeringConfig c = rig.steeringConfig();
    c.duty_cycle.omega_ref_rad_s = degToRad(config.duty_cycle.omega_ref_deg_s);
    c.duty_cycle.delta_s_mm = config.duty_cycle.delta_s_mm;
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

}  // namespace

SimulatedRigSession::SimulatedRigSession(const Scenario& scenario, const RigConfig& config,
                                         std::shared_ptr<SimulatedWorldFeed> feed)
    : feed_(std::move(feed)),
      rig_(scenario, rigOptions(config)),
      robot_(rig_),
      cycle_(rig_.arm(), steeringConfig(rig_, scenario, config)),
      channels_(std::make_unique<SteeringChannels>()),
      loop_(robot_, cycle_, *channels_),
      task_(*this),
      rate_hz_(config.control_loop.rate_hz),
      late_limit_s_(config.control_loop.max_wake_latency_ms * 1e-3),
      speed_(config.robot.simulation_speed) {
    if (!robot_.configure() || !robot_.activate()) {
        throw std::runtime_error("the simulated Viper did not activate");
    }
}

SimulatedRigSession::~SimulatedRigSession() {
    command(SteeringCommand::Stop);
    if (realtime_) {
        realtime_->stop();
    }
    stop_thread_.store(true);
    if (simulated_.joinable()) {
        simulated_.join();
    }
}

std::string SimulatedRigSession::description() const {
    std::ostringstream d;
    d << "the simulated rig (Viper s650, needle in tissue), " << rate_hz_ << " Hz";
    if (speed_ > 1.0) {
        d << ", simulated time x" << speed_;
    } else {
        d << ", real-time loop";
    }
    return d.str();
}

void SimulatedRigSession::Task::cycle(const CycleTiming& timing) noexcept {
    session_.loop_.cycle(timing);
    session_.afterCycle();
}

void SimulatedRigSession::afterCycle() noexcept {
    const NeedleTruth& truth = rig_.truth();
    TruthSnapshot snapshot;
    snapshot.tip_x_mm = truth.tip.position.x();
    snapshot.tip_y_mm = truth.tip.position.y();
    snapshot.tip_angle_rad = truth.tip.angle_rad;
    snapshot.depth_mm = truth.depth_mm;
    snapshot.inserted = truth.inserted;
    feed_->truth.publish(snapshot);
    const TelemetrySample& sample = cycle_.lastSample();
    ControllerReport report;
    report.depth_mm = cycle_.depthMm();
    report.dc_reference = sample.dc_reference;
    report.direction = sample.direction;
    report.inserting = true;
    feed_->controller.publish(report);
    // The polyline grows by a point every 0.25 mm; send what is new (or where it was
    // pulled back to).
    const auto& polyline = rig_.needlePolyline();
    if (polyline.size() < needle_sent_) {
        needle_sent_ = polyline.empty() ? 0 : polyline.size() - 1;
    }
    while (needle_sent_ < polyline.size()) {
        const Eigen::Vector2d& p = polyline[needle_sent_];
        if (!feed_->needle.tryPush({static_cast<std::int32_t>(needle_sent_), p.x(), p.y()})) {
            break;  // the camera is behind: send the rest next cycle
        }
        ++needle_sent_;
    }
    complete_.store(cycle_.insertionComplete(), std::memory_order_release);
    feed_->cycles.fetch_add(1, std::memory_order_release);
}

bool SimulatedRigSession::start(const DutyCycleSchedule& schedule, std::string& error) {
    if (realtime_ || simulated_.joinable()) {
        error = "the insertion has already started";
        return false;
    }
    channels_->schedule.publish(schedule);
    command(SteeringCommand::Start);
    if (speed_ <= 1.0) {
        LoopOptions options;
        options.rate_hz = rate_hz_;
        options.late_wakeup_limit_s = late_limit_s_;
        options.thread_name = "ns-control";
        options.warn = [](const std::string&) {};  // shown by the loop statistics instead
        realtime_ = std::make_unique<RealtimeLoop>(task_, options);
        if (!realtime_->start()) {
            error = "the real-time loop thread did not start";
            return false;
        }
        return true;
    }
    simulated_ = std::thread([this] { runSimulatedTime(); });
    return true;
}

void SimulatedRigSession::runSimulatedTime() {
    pthread_setname_np(pthread_self(), "ns-sim-control");
    using Clock = std::chrono::steady_clock;
    const double dt = 1.0 / rate_hz_;
    const Clock::time_point started = Clock::now();
    std::uint64_t done = 0;
    CycleTiming timing;
    timing.dt_s = dt;
    while (!stop_thread_.load(std::memory_order_acquire)) {
        const double wall = std::chrono::duration<double>(Clock::now() - started).count();
        const auto due = static_cast<std::uint64_t>(wall * rate_hz_ * speed_);
        // At most 50 ms of simulated time per batch, so Stop is seen promptly.
        for (int batch = 0;
             done < due && batch < 50 && !stop_thread_.load(std::memory_order_relaxed);
             ++batch, ++done) {
            timing.index = done;
            timing.t_s = static_cast<double>(done) * dt;
            task_.cycle(timing);
        }
        if (done >= due) {
            std::this_thread::sleep_for(std::chrono::microseconds(500));
        }
    }
}

void SimulatedRigSession::command(SteeringCommand c) {
    // 64 slots; the GUI sends a few commands per insertion. A full channel means the control
    // thread stopped cycling, and then nothing moves anyway.
    channels_->commands.tryPush(c);
}

void SimulatedRigSession::updateSchedule(const DutyCycleSchedule& schedule) {
    channels_->schedule.publish(schedule);
}

void SimulatedRigSession::correctTip(const Configuration& tip, double depth_mm) {
    channels_->tip.publish({tip.position.x(), tip.position.y(), tip.angle_rad, depth_mm});
}

std::size_t SimulatedRigSession::drainTelemetry(std::vector<TelemetrySample>& out) {
    return channels_->telemetry.drain([&out](const TelemetrySample& s) { out.push_back(s); });
}

std::string SimulatedRigSession::faultDescription(std::uint32_t fault_flags) const {
    const std::string text = faultNames(fault_flags);
    return text.empty() ? std::string("unknown fault")
                        : "The control loop stopped the motion: " + text + ".";
}

std::optional<Configuration> SimulatedRigSession::observedTip() const {
    if (auto fresh = feed_->truth.readIfNew(truth_seen_)) {
        last_truth_ = *fresh;
    }
    return Configuration{{last_truth_.tip_x_mm, last_truth_.tip_y_mm}, last_truth_.tip_angle_rad};
}

ProcedureController::RigFactory simulatedRigFactory(std::shared_ptr<const RigConfig> config,
                                                    std::shared_ptr<SimulatedWorldHub> hub) {
    return
        [config, hub](const Scenario& scenario, std::string& error) -> std::unique_ptr<RigSession> {
            if (!scenario.simulation) {
                error =
                    "the scenario has no \"simulation\" block, so the simulated rig has no tissue "
                    "to insert into";
                return nullptr;
            }
            try {
                return std::make_unique<SimulatedRigSession>(scenario, *config, hub->renew());
            } catch (const std::exception& e) {
                error = e.what();
                return nullptr;
            }
        };
}

}  // namespace needlesteer::console
