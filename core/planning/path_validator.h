#pragma once

#include <string>
#include <vector>

#include "core/planning/plan.h"
#include "core/planning/planning_problem.h"

// An independent check of a plan, used by the tests and by `needlesteer plan` ("valid"). It
// shares no code with the planner's collision model: its own pose formula (circle centre, or
// a series for small turns), its own winding-number point-in-polygon test and point-segment
// distance, and clearance sampled every 0.1 mm instead of computed exactly. So a planner bug
// shows up here rather than being checked by itself.
namespace needlesteer {

struct PathValidatorSettings {
    double sample_step_mm = 0.1;
    double position_tolerance_mm = 1e-6;  // pose continuity between arcs
    double angle_tolerance_rad = 1e-6;
    double clearance_tolerance_mm = 1e-6;  // rounding allowance below the margin
};

struct PathValidation {
    bool valid = false;
    std::vector<std::string> problems;  // one line each; empty when valid
    double min_clearance_mm = 0.0;      // smallest sampled clearance (obstacles and border)
    double end_distance_to_target_mm = 0.0;
    double length_mm = 0.0;
    int samples = 0;
};

// Checks `plan` against `problem`: it starts at problem.start, its arcs join with continuous
// pose, |kappa| <= kappa_max, lengths are positive and the total fits the depth left, every
// sample keeps `margin_mm` from obstacles and border (inside the workspace), and the end lies
// within the target radius.
PathValidation validatePath(const PlanningProblem& problem, const Plan& plan, double margin_mm,
                            const PathValidatorSettings& settings = {});

}  // namespace needlesteer
