#include "hw/robot/local_rig.h"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <stdexcept>

#include <pthread.h>

#include "core/control/faults.h"

namespace needlesteer {

LocalRig::Run::Run(RigHardware built, LocalRig& rig)
    : hardware(std::move(built)),
      robot(*hardware.robot),
      steering(hardware.arm, hardware.steering),
      loop(robot, steering, channels),
      owner(rig) {}

void LocalRig::Run::cycle(const CycleTiming& timing) noexcept {
    loop.cycle(timing);
    owner.afterCycle(*this);
}

LocalRig::LocalRig(RigHardwareFactory factory, LocalRigOptions options)
    : factory_(std::move(factory)), options_(std::move(options)) {
    open();
}

LocalRig::~LocalRig() {
    shutdown();
}

void LocalRig::open() {
    RigHardware built = factory_();
    if (!built.robot) {
        throw std::runtime_error("the rig factory built no robot");
    }
    run_ = std::make_unique<Run>(std::move(built), *this);
    limits_ = options_.limits;
    limits_.max_depth_mm = std::min(limits_.max_depth_mm, run_->hardware.steering.max_depth_mm);
    complete_.store(false);
    faults_.store(0);
    have_measured_ = false;
    schedule_loaded_ = false;
    // A step that fails is named with the robot's own reason, as the plugin loader names it
    // (bringUpRobotPlugin): "<name> did not activate: <reason> (now error)".
    const auto failed = [this](const char* step) {
        const char* why = run_->hardware.robot->errorMessage();
        throw std::runtime_error(std::string(run_->hardware.robot->name()) + " did not " + step +
                                 ": " +
                                 (why != nullptr && why[0] != '\0' ? why : "it gave no reason") +
                                 " (now " + toString(run_->robot.state()) + ")");
    };
    if (!run_->robot.configure()) {
        failed("configure");
    }
    if (!run_->robot.activate()) {
        failed("activate");
    }
    switch (options_.clock) {
        case RigClock::RealTime:
            realtime_ = std::make_unique<RealtimeLoop>(*run_, options_.loop);
            if (!realtime_->start()) {
                throw std::runtime_error("the real-time control loop thread did not start");
            }
            break;
        case RigClock::Paced:
            stop_paced_.store(false);
            paced_ = std::thread([this] { runPaced(); });
            break;
        case RigClock::Stepped:
            break;
    }
    open_ = true;
}

void LocalRig::close() {
    if (!open_) {
        return;
    }
    open_ = false;
    if (realtime_) {
        realtime_->stop();
        realtime_.reset();
    }
    stop_paced_.store(true, std::memory_order_release);
    if (paced_.joinable()) {
        paced_.join();
    }
    run_->robot.deactivate();
}

void LocalRig::shutdown() {
    if (!open_) {
        return;
    }
    holdMotion();
    if (options_.clock != RigClock::Stepped) {
        // A few held cycles: the servos stop under control before the loop ends.
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    close();
}

std::string LocalRig::description() const {
    std::ostringstream d;
    d << run_->hardware.description << ", " << options_.loop.rate_hz << " Hz";
    switch (options_.clock) {
        case RigClock::RealTime:
            d << ", real-time loop";
            break;
        case RigClock::Paced:
            d << ", simulated time x" << options_.speed;
            break;
        case RigClock::Stepped:
            d << ", stepped in simulated time";
            break;
    }
    return d.str();
}

void LocalRig::afterCycle(Run& run) noexcept {
    if (run.hardware.observer) {
        run.hardware.observer->afterCycle(run.steering.lastSample());
    }
    complete_.store(run.steering.insertionComplete(), std::memory_order_release);
    faults_.store(run.steering.faults(), std::memory_order_release);
    cycles_.fetch_add(1, std::memory_order_acq_rel);
}

void LocalRig::step(double t, double dt) {
    if (options_.clock != RigClock::Stepped) {
        throw std::logic_error("LocalRig::step on a rig with its own control thread");
    }
    run_->loop.runCycle(t, dt);
    afterCycle(*run_);
}

void LocalRig::runPaced() {
    pthread_setname_np(pthread_self(), "ns-sim-control");
    using Clock = std::chrono::steady_clock;
    const double dt = 1.0 / options_.loop.rate_hz;
    const Clock::time_point started = Clock::now();
    std::uint64_t done = 0;
    CycleTiming timing;
    timing.dt_s = dt;
    while (!stop_paced_.load(std::memory_order_acquire)) {
        const double wall = std::chrono::duration<double>(Clock::now() - started).count();
        const auto due = static_cast<std::uint64_t>(wall * options_.loop.rate_hz * options_.speed);
        // At most 50 cycles per batch, so that a stop is seen promptly.
        for (int batch = 0;
             done < due && batch < 50 && !stop_paced_.load(std::memory_order_relaxed);
             ++batch, ++done) {
            timing.index = done;
            timing.t_s = static_cast<double>(done) * dt;
            run_->cycle(timing);
        }
        if (done >= due) {
            std::this_thread::sleep_for(std::chrono::microseconds(500));
        }
    }
}

bool LocalRig::command(SteeringCommand c, std::string& reason) {
    // 64 slots; a few commands per insertion. A full queue means the control thread stopped
    // cycling.
    if (!run_->channels.commands.tryPush(c)) {
        reason = "the control thread's command queue is full (is the control loop running?)";
        return false;
    }
    return true;
}

bool LocalRig::loadSchedule(const DutyCycleSchedule& schedule, std::string& reason) {
    if (schedule.empty()) {
        reason = "the schedule has no segment";
        return false;
    }
    run_->channels.schedule.publish(schedule);
    schedule_loaded_ = true;
    return true;
}

bool LocalRig::startInsertion(std::string& reason) {
    if (!schedule_loaded_) {
        reason = "no schedule has been loaded";
        return false;
    }
    return command(SteeringCommand::Start, reason);
}

void LocalRig::holdMotion() {
    std::string reason;
    if (!command(SteeringCommand::Stop, reason)) {
        run_->robot.emergencyStop();  // the stop cannot be queued: stop harder
    }
}

bool LocalRig::resumeInsertion(std::string& reason) {
    return command(SteeringCommand::Start, reason);
}

bool LocalRig::correctTip(const TipCorrection& correction, std::string&) {
    run_->channels.tip.publish(correction);
    return true;
}

bool LocalRig::reset(std::string& reason) {
    try {
        close();
        run_.reset();
        open();
    } catch (const std::exception& e) {
        reason = e.what();
        return false;
    }
    return true;
}

RigStatus LocalRig::status() const {
    RigStatus s;
    s.insertion_done = complete_.load(std::memory_order_acquire);
    s.fault_flags = faults_.load(std::memory_order_acquire);
    if (s.fault_flags != 0) {
        s.fault = faultNames(s.fault_flags);
    }
    return s;
}

std::size_t LocalRig::drainTelemetry(std::vector<TelemetrySample>& out) {
    const std::size_t n =
        run_->channels.telemetry.drain([&out](const TelemetrySample& s) { out.push_back(s); });
    if (n > 0) {
        const TelemetrySample& last = out.back();
        for (int i = 0; i < kArmJoints; ++i) {
            last_measured_(i) = last.joint_measured[static_cast<std::size_t>(i)];
        }
        have_measured_ = true;
    }
    return n;
}

std::optional<Eigen::Matrix4d> LocalRig::endEffectorPose() const {
    if (!have_measured_ || !last_measured_.allFinite()) {
        return std::nullopt;
    }
    return run_->hardware.arm.fkm(last_measured_).toTransform().matrix();
}

LoopStatistics LocalRig::loopStatistics() const {
    return realtime_ ? realtime_->statistics() : LoopStatistics{};
}

}  // namespace needlesteer
