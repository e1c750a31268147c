#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/sim/closed_loop_simulation.h"
#include "app/sim/fault_injection.h"
#include "app/sim/simulated_operator.h"
#include "app/sim/simulated_vision.h"
#include "app/sim/simulation_recording.h"
#include "core/control/steering_cycle.h"
#include "core/needle/click_heading_fusion.h"
#include "core/needle/curvature_ratio_estimator.h"
#include "core/planning/adaptive_replanner.h"
#include "core/planning/planning_problem.h"
#include "core/planning/reference_selector.h"
#include "core/planning/replan_trigger.h"
#include "core/planning/termination_condition.h"
#include "core/planning/validity_checker.h"
#include "hw/robot/robot.h"
#include "hw/robot/simulated_rig.h"
#include "hw/robot/steering_loop.h"

// The closed loop of one `needlesteer simulate` run, internal to simulateInsertion
// (closed_loop_simulation.h). closed_loop_simulation.cpp steps it and plays the feedback;
// closed_loop_checks.cpp holds what watches it: the watchdogs, the end of the insertion, the
// hold after it and the score.
namespace needlesteer::sim {

inline constexpr double kStopLookaheadMm = 3.0;
// The console's watchdogs (app/console/procedure_controller.h), in simulated time: a camera
// silent for kCameraStallMs, a planner busy for twice its limit plus kPlannerGraceMs.
inline constexpr double kCameraStallS = 1.0;
inline constexpr double kPlannerGraceS = 1.0;

double obstacleClearance(const Eigen::Vector2d& p, const std::vector<Obstacle>& obstacles);

// Owns the rig, the steering loop and the planner side, and steps them all in simulated time.
class ClosedLoop {
  public:
    ClosedLoop(const Scenario& scenario, const SimulationOptions& options);
    SimulationResult run();

  private:
    void cycle(double dt);
    void hold(double dt);
    void reportFault(const std::string& kind, const std::string& message);
    void checkCameraStall();
    double plannerLimitS() const;
    void checkPlanner(const TelemetrySample& sample);
    OperatorPolicy operatorPolicy() const;
    ClickHeadingFusionSettings clickFusionSettings() const;
    TerminationCondition termination() const;
    void adopt(const ReplanResult& r, const std::string& reason);
    void checkStalePlan(double depth, const TelemetrySample& sample);
    ArcMotionValidator zeroMarginValidator();
    void record(const SessionEvent& e);
    bool replanFrom(const Configuration& tip, double depth, const std::string& reason);
    static Configuration modelTip(const TelemetrySample& s);
    void applyEventsUpTo(double depth, const TelemetrySample& sample);
    bool frameShowsNews(double depth);
    void feedback(double depth, const TelemetrySample& sample);
    bool learnCurvature(double heading_rad);
    void watchTruth(double depth);
    void checkEnd(double depth);
    void score();
    SimulationResult finish(std::chrono::steady_clock::time_point wall_start);

    Scenario scenario_;
    SimulationOptions options_;
    SimulatedRig rig_;
    Robot robot_;
    SteeringCycle cycle_;
    std::unique_ptr<SteeringChannels> channels_;  // large: 4 s of telemetry
    SteeringLoop loop_;
    PlanningProblem problem_;
    AdaptiveReplanner replanner_;
    ReferenceSelector selector_;
    SimulatedOperator operator_;
    ReplanTrigger trigger_;
    CurvatureRatioEstimator curvature_fit_;
    ClickHeadingFusion click_fusion_;
    double kappa_identified_ = 0.0;
    double last_depth_ = 0.0;
    std::unique_ptr<SimulatedVision> vision_;
    std::unique_ptr<SimulationRecording> recording_;
    std::unique_ptr<StateValidityChecker> zero_margin_checker_;
    InjectionSchedule injections_;
    double last_delivered_frame_t_ = 0.0;
    bool stall_reported_ = false;
    std::optional<double> unanswered_since_;
    bool planner_warned_ = false;
    bool stale_plan_ = false;
    std::string stale_message_;
    double next_stale_check_mm_ = 0.0;

    std::vector<ScenarioEvent> events_;
    std::size_t next_event_ = 0;
    Plan plan_;
    double t_ = 0.0;
    double next_trace_depth_ = 0.0;
    std::optional<double> last_frame_t_;
    double last_frame_depth_ = 0.0;
    SimulationResult result_;
};

}  // namespace needlesteer::sim
