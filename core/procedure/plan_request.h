#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/control/duty_cycle_schedule.h"
#include "core/geometry/arc.h"
#include "core/planning/plan.h"
#include "core/scenario/scenario.h"

// What the insertion procedure asks of the planner and what it gets back: values, copied,
// never shared, each answer tagged with the request it answers (docs/architecture.md,
// "Threads"), so that a planner on another thread (the console's) and a planner called in
// simulated time (the simulator's) serve the procedure alike.
namespace needlesteer {

struct PlanRequest {
    enum class Kind {
        Initial,   // Arc-RRT from the entry configuration (Plan)
        Adaptive,  // adaptive replanning from the tip at `depth_mm` (section IV-A)
    };
    std::uint64_t id = 0;  // assigned by the procedure, increasing
    Kind kind = Kind::Initial;
    Scenario scenario;  // workspace, obstacles and target as they are now; never the truth
    Configuration tip;  // plan from here: the entry for Initial, the tip for Adaptive
    double depth_mm = 0.0;
    // Adaptive: the plan in force, which the replanning adjusts when it can. The request
    // carries it so that the planner holds no state of its own: an answer the procedure
    // dropped (superseded) leaves nothing behind.
    Plan plan_in_force;
    bool in_force_reaches_target = false;
};

struct TreeSegment {
    Eigen::Vector2d from{0.0, 0.0};
    Eigen::Vector2d to{0.0, 0.0};
};

struct PlanOutcome {
    std::uint64_t request_id = 0;
    PlanRequest::Kind kind = PlanRequest::Kind::Initial;
    bool success = false;         // a valid path exists (it may not reach the target)
    bool reaches_target = false;  // ... and it ends within the target radius
    bool adjusted = false;        // Adaptive: the old arcs were re-fitted, not replanned
    std::string reason;           // on failure: why, in the planner's words
    std::string failure;          // on failure: the planner's code (plan.h PlanFailure names)
    double planning_time_ms = 0.0;
    int iterations = 0;
    double request_depth_mm = 0.0;  // the depth of the tip the request planned from
    double start_depth_mm = 0.0;    // the insertion depth at path.front().start
    std::vector<Arc> path;
    DutyCycleSchedule schedule;  // section IV-C, by insertion depth from 0
    std::vector<TreeSegment> tree;
    double path_length_mm = 0.0;
    double min_clearance_mm = 0.0;
};

// The planning algorithm as a planner port runs it. `cancel` turns true when a newer
// request supersedes this one (or on shutdown): part of the planner's termination condition.
class PlanningBackend {
  public:
    virtual ~PlanningBackend() = default;
    virtual PlanOutcome plan(const PlanRequest& request, const std::atomic<bool>& cancel) = 0;
};

// Where the procedure's planning requests go: the console's planner thread or the
// simulator's planner in simulated time. The latest request wins: a request supersedes
// every earlier one, whose answer, if it comes, is not delivered.
class PlannerPort {
  public:
    virtual ~PlannerPort() = default;
    virtual void request(const PlanRequest& request) = 0;
    // Abandons whatever is running or queued; no answer will arrive for it.
    virtual void cancel() = 0;
    // Moves the answers delivered by time `t_s` (the procedure's clock) into `out`.
    virtual void takeAnswers(double t_s, std::vector<PlanOutcome>& out) = 0;
};

// Samples a path every `step_mm` for drawing.
std::vector<Eigen::Vector2d> samplePath(const std::vector<Arc>& path, double step_mm = 0.5);

}  // namespace needlesteer
