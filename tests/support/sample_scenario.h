#pragma once

#include "core/common/angles.h"
#include "core/scenario/scenario.h"

namespace needlesteer::test {

// A small scenario built in code (the GUI tests must not depend on the file loader to set
// up their state): 100 x 150 mm workspace, entry at the top pointing down, one round
// obstacle, target 120 mm deep.
inline Scenario sampleScenario() {
    Scenario s;
    s.name = "sample";
    s.workspace = Workspace::rect(0, 0, 100, 150);
    s.obstacles.push_back({"vessel", Circle{{50.0, 70.0}, 8.0}});
    s.safety_margin_mm = 1.0;
    s.entry.position = {40.0, 5.0};
    s.entry.angle_rad = degToRad(90.0);
    s.target.position = {60.0, 125.0};
    s.target.radius_mm = 1.0;
    s.needle.kappa_max_per_mm = 0.004;
    s.needle.max_depth_mm = 160.0;
    return s;
}

// Every field, so an undo that loses any of them is caught (core/scenario's operator==).
inline bool sameScenario(const Scenario& a, const Scenario& b) {
    return a == b;
}

}  // namespace needlesteer::test
