#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <QMetaType>

#include "core/geometry/arc.h"
#include "core/planning/duty_cycle_schedule.h"
#include "core/scenario/scenario.h"

// The values that travel between the GUI and the planner worker thread: copied, never
// shared, each result tagged with the request it answers (DESIGN.md "Threads").
namespace needlesteer::console {

struct PlanRequest {
    enum class Kind {
        Initial,   // Arc-RRT from the entry configuration (the Plan button)
        Adaptive,  // adaptive replanning from the tip at `depth_mm` (section IV-A)
    };
    std::uint64_t id = 0;  // assigned by PlannerThread::request
    Kind kind = Kind::Initial;
    Scenario scenario;  // workspace, obstacles and target as they are now; never the truth
    Configuration tip;  // plan from here: the entry for Initial, the tip for Adaptive
    double depth_mm = 0.0;
    std::vector<Arc> previous_path;  // the plan in force (Adaptive): adjust it if possible
    double previous_start_depth_mm = 0.0;
    // Raised by the GUI when a newer request supersedes this one (or on shutdown).
    std::shared_ptr<std::atomic<bool>> cancel;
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
    double planning_time_ms = 0.0;
    int iterations = 0;
    double start_depth_mm = 0.0;  // the insertion depth at path.front().start
    std::vector<Arc> path;
    DutyCycleSchedule schedule;  // section IV-C, by insertion depth from 0
    std::vector<TreeSegment> tree;
    double path_length_mm = 0.0;
    double min_clearance_mm = 0.0;
};

// The planning algorithm as the worker sees it. `cancel` turns true when a newer request
// supersedes this one (or on shutdown): part of the planner's termination condition.
class PlanningBackend {
  public:
    virtual ~PlanningBackend() = default;
    virtual PlanOutcome plan(const PlanRequest& request, const std::atomic<bool>& cancel) = 0;
};

// Samples a path every `step_mm` for drawing.
std::vector<Eigen::Vector2d> samplePath(const std::vector<Arc>& path, double step_mm = 0.5);

}  // namespace needlesteer::console

Q_DECLARE_METATYPE(needlesteer::console::PlanRequest)
Q_DECLARE_METATYPE(needlesteer::console::PlanOutcome)
