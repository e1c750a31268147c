#pragma once

#include <atomic>
#include <memory>
#include <thread>

#include "app/console/procedure_controller.h"
#include "app/console/rig_config.h"
#include "app/console/rig_session.h"
#include "app/console/simulated_world_feed.h"
#include "core/control/steering_cycle.h"
#include "hw/robot/robot.h"
#include "hw/robot/simulated_rig.h"
#include "hw/robot/steering_loop.h"
#include "hw/rt/realtime_loop.h"

namespace needlesteer::console {

// The in-process simulated rig (hw/robot: the simulated Viper, its servos and the needle in
// the scenario's simulated tissue) driven by the steering control of core/control, as one
// insertion. At simulation speed 1 the control cycle runs on the real-time loop thread at the
// configured rate; faster, the same cycle runs in simulated time on a plain thread, paced to
// `speed` times the wall clock. Either way the GUI talks to it only through lock-free
// channels: the schedule (latest value), commands (SPSC), telemetry (SPSC).
class SimulatedRigSession : public RigSession {
  public:
    // Throws std::runtime_error with what is wrong (e.g. the entry is out of the arm's reach,
    // or a needle holder transform the simulated rig cannot represent).
    SimulatedRigSession(const Scenario& scenario, const RigConfig& config,
                        std::shared_ptr<SimulatedWorldFeed> feed);
    ~SimulatedRigSession() override;  // stops the control thread (joins)

    std::string description() const override;
    double nominalRateHz() const override { return rate_hz_; }
    bool start(const DutyCycleSchedule& schedule, std::string& error) override;
    void updateSchedule(const DutyCycleSchedule& schedule) override;
    void pause() override { command(SteeringCommand::Stop); }
    void resume() override { command(SteeringCommand::Start); }
    void stop() override { command(SteeringCommand::Stop); }
    void correctTip(const Configuration& tip, double depth_mm) override;
    std::size_t drainTelemetry(std::vector<TelemetrySample>& out) override;
    bool insertionComplete() const override { return complete_.load(std::memory_order_acquire); }
    std::string faultDescription(std::uint32_t fault_flags) const override;
    std::optional<Configuration> observedTip() const override;

    // Control cycles run so far (the GUI's "within one cycle" checks), telemetry dropped.
    std::uint64_t cyclesRun() const { return feed_->cycles.load(std::memory_order_acquire); }
    std::size_t telemetryDropped() const { return channels_->telemetry.dropped(); }
    double simulationSpeed() const { return speed_; }

  private:
    // The loop's task: one steering cycle, then the truth the camera sees is published.
    class Task : public RealtimeTask {
      public:
        explicit Task(SimulatedRigSession& session) : session_(session) {}
        void cycle(const CycleTiming& timing) noexcept override;

      private:
        SimulatedRigSession& session_;
    };
    void afterCycle() noexcept;
    void command(SteeringCommand c);
    void runSimulatedTime();

    std::shared_ptr<SimulatedWorldFeed> feed_;
    SimulatedRig rig_;
    Robot robot_;
    SteeringCycle cycle_;
    std::unique_ptr<SteeringChannels> channels_;
    SteeringLoop loop_;
    Task task_;
    double rate_hz_ = 1000.0;
    double late_limit_s_ = 0.05;
    double speed_ = 1.0;
    std::unique_ptr<RealtimeLoop> realtime_;
    std::thread simulated_;
    std::atomic<bool> stop_thread_{false};
    std::atomic<bool> complete_{false};
    std::size_t needle_sent_ = 0;  // control thread only
    mutable unsigned truth_seen_ = 0;
    mutable TruthSnapshot last_truth_;
};

// The factory the console uses for the simulated backend.
// Each session publishes into a fresh feed of `hub`.
ProcedureController::RigFactory simulatedRigFactory(std::shared_ptr<const RigConfig> config,
                                                    std::shared_ptr<SimulatedWorldHub> hub);

}  // namespace needlesteer::console
