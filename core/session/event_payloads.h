#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/control/duty_cycle_schedule.h"
#include "core/geometry/configuration.h"
#include "core/geometry/shapes.h"
#include "core/planning/plan.h"
#include "core/scenario/scenario.h"
#include "core/session/session_event.h"

// Builders and readers for the payloads of the common events, so that the console, the
// simulator and the review all agree on one JSON form (docs/session-format.md "Events").
// Payload units follow the scenario format: millimetres, degrees, 1/mm.
namespace needlesteer {

// One circular arc of a planned path (section IV-A): it leaves `start` with signed
// curvature kappa (dphi/ds = kappa, positive turning from +x towards +y) for `length_mm`.
struct RecordedArc {
    Configuration start;
    double kappa_per_mm = 0.0;
    double length_mm = 0.0;
};

// A plan or replan: the arcs and the duty-cycle schedule the reference selector made of
// them (section IV-C).
struct RecordedPlan {
    std::uint64_t plan_id = 0;
    std::vector<RecordedArc> arcs;
    DutyCycleSchedule schedule;
    std::string reason;             // "initial", "tip update", "workspace change", ...
    double planning_time_ms = 0.0;  // how long the planner took
};

// The planner's Plan (core/planning/plan.h) and the schedule made of it, as recorded.
RecordedPlan recordedPlan(const Plan& plan, const DutyCycleSchedule& schedule,
                          const std::string& reason, double planning_time_ms = 0.0);

SessionEvent planEvent(double t_s, const RecordedPlan& plan, bool is_replan);
// Reads a plan or replan payload; nullopt (never a throw) when it is not one.
std::optional<RecordedPlan> parsePlanPayload(const std::string& payload_json);

// Points along the arcs, every `step_mm` and at each arc's end: the path to draw.
std::vector<Eigen::Vector2d> planPolyline(const RecordedPlan& plan, double step_mm);

// The tip configuration fed back to the replanning; `source` is "operator" (a click) or
// "tracking" (automatic tip tracking).
SessionEvent tipUpdateEvent(double t_s, const Configuration& tip, const std::string& source);
struct RecordedTipUpdate {
    Configuration tip;
    std::string source;
};
std::optional<RecordedTipUpdate> parseTipUpdatePayload(const std::string& payload_json);

// Start, Pause, Resume or Stop with a reason; a Stop may carry the final error.
SessionEvent runEvent(double t_s, EventKind kind, const std::string& reason,
                      std::optional<double> final_error_mm = std::nullopt);

SessionEvent faultEvent(double t_s, const std::string& code, const std::string& message);
SessionEvent logEvent(double t_s, const std::string& level, const std::string& message);

// A click or tool edit: which tool, what it did, and where (plane mm) if it was a click.
SessionEvent toolEvent(double t_s, EventKind kind, const std::string& tool,
                       const std::string& action,
                       std::optional<Eigen::Vector2d> at_mm = std::nullopt);

// `event` as it goes into a session that started `seconds_before_start` after it happened
// (the console's clicks and edits between insertions): at session time 0, with
// "before_start_s" in its payload. A payload that is not a JSON object is kept as it is.
SessionEvent beforeStart(SessionEvent event, double seconds_before_start);

// The workspace and obstacles now in force, in the scenario file's form.
SessionEvent workspaceChangeEvent(double t_s, const Workspace& workspace,
                                  const std::vector<Obstacle>& obstacles, double safety_margin_mm);
SessionEvent targetChangeEvent(double t_s, const Target& target);

// The scene an overlay draws: what the scenario file said, updated by the workspace and
// target change events up to an instant.
struct RecordedScene {
    Workspace workspace;
    std::vector<Obstacle> obstacles;
    double safety_margin_mm = 0.0;
    Configuration entry;
    Target target;
    bool valid = false;  // false when the scenario text could not be read
};

// The workspace, obstacles, entry and target of a needlesteer.scenario/1 text. Tolerant:
// what cannot be read is left out and `valid` says whether the basics were found.
RecordedScene sceneFromScenarioJson(const std::string& scenario_json);
// Applies one workspace_change or target_change payload; other kinds leave it as it is.
void applySceneEvent(RecordedScene& scene, const SessionEvent& event);

}  // namespace needlesteer
