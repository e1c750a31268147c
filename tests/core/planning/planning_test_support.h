#pragma once

#include <string>

#include "core/common/angles.h"
#include "core/planning/planning_problem.h"
#include "core/scenario/scenario_loader.h"

// Shared by the planning tests: the example scenarios as planning problems, and a small
// problem built by hand.
namespace needlesteer::testing_support {

inline PlanningProblem exampleProblem(const std::string& name) {
    return PlanningProblem::fromScenario(loadScenarioFile(
        std::string(NEEDLESTEER_SOURCE_DIR) + "/resources/scenarios/" + name + ".json"));
}

inline Configuration pose(double x, double y, double deg) {
    Configuration q;
    q.position = {x, y};
    q.angle_rad = degToRad(deg);
    return q;
}

// 100 x 150 workspace, entry at the top heading down, target 120 mm deep.
inline PlanningProblem openProblem() {
    PlanningProblem p;
    p.workspace = Workspace::rect(0, 0, 100, 150);
    p.safety_margin_mm = 1.0;
    p.target = {{60, 125}, 1.0};
    p.kappa_max_per_mm = 0.0125;
    p.max_depth_mm = 200;
    p.start = pose(40, 5, 90);
    p.settings.seed = 3;
    return p;
}

}  // namespace needlesteer::testing_support
