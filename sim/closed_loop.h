#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/planning/plan.h"
#include "core/procedure/supervisor_io.h"
#include "hw/robot/local_rig.h"
#include "hw/simulated/simulated_rig.h"
#include "sim/closed_loop_simulation.h"
#include "sim/fault_injection.h"
#include "sim/procedure_host.h"
#include "sim/simulated_operator.h"
#include "sim/simulated_vision.h"
#include "sim/simulation_session.h"
#include "sim/sync_planner.h"

// The closed loop of one `needlesteer simulate` run, internal to simulateInsertion
// (closed_loop_simulation.h). It plays the world around the procedure: every control cycle it
// steps the rig assembly, starts the injected faults, applies the scenario's events, films
// the needle and plays the operator; at every step of the procedure (the camera rate) it
// hands the host what happened. closed_loop.cpp runs it; closed_loop_world.cpp holds the
// world's side: the camera, the operator, the events, the truth, the end, the hold, the score.
namespace needlesteer::sim {

// The signed clearance of `p` to the nearest of `obstacles` (+infinity without any).
double obstacleClearance(const Eigen::Vector2d& p, const std::vector<Obstacle>& obstacles);

class ClosedLoop {
  public:
    ClosedLoop(const Scenario& scenario, const SimulationOptions& options, const HostFactory& host);
    SimulationResult run();

  private:
    // closed_loop.cpp
    void stepHost(std::vector<OperatorCommand> commands);
    void onAction(const SupervisorAction& action);
    bool planPhase();
    void noticePlanChange();

    // closed_loop_world.cpp
    void applyEventsUpTo(double depth);
    void captureFrame(double depth, const TelemetrySample& sample);
    bool frameShowsNews(double depth);
    void watchTruth(double depth);
    std::string endReason() const;
    void hold(double dt);
    void score();
    SimulationResult finish(std::chrono::steady_clock::time_point wall_start);

    std::vector<DrawnValue> drawn_;  // the laws' draws of this run (before scenario_)
    Scenario scenario_;              // the world: with its simulation truth, events applied
    SimulationOptions options_;
    LocalRig* rig_ = nullptr;  // the run's rig assembly, stepped here; owned by the procedure
    std::unique_ptr<LocalRig> rig_owned_;  // until the procedure takes it at Start
    SimulatedRig* world_ = nullptr;        // its hardware: the truth and the fault hooks
    SyncPlanner planner_;
    std::unique_ptr<SimulationSession> session_;
    std::unique_ptr<ProcedureHost> host_;
    SimulatedOperator operator_;
    std::unique_ptr<SimulatedVision> vision_;
    InjectionSchedule injections_;

    std::vector<ScenarioEvent> events_;
    std::size_t next_event_ = 0;
    std::optional<ScenarioEdit> pending_edit_;
    std::vector<OperatorCommand> pending_commands_;
    std::vector<FrameObservation> pending_frames_;
    bool stop_requested_ = false;
    bool interrupted_ = false;  // the stop came from SimulationOptions::interrupt
    std::uint64_t shown_plan_ = 0;

    double t_ = 0.0;
    double next_trace_depth_ = 0.0;
    std::optional<double> last_frame_t_;
    double last_frame_depth_ = 0.0;
    std::string initial_failure_;
    SimulationResult result_;
};

}  // namespace needlesteer::sim
