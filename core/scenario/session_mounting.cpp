#include "core/scenario/session_mounting.h"

#include <algorithm>
#include <string>

#include "core/scenario/simulation_draw.h"

namespace needlesteer {
namespace {

constexpr const char* kMisalignmentKey = "tissue.misalignment.bevel_deg";

// Insertion 0's draw of the misalignment: the key has its own stream (drawSimulation), so
// this is the value insertion 0 itself meets.
double sessionMisalignmentDeg(const Scenario& scenario) {
    return drawSimulation(scenario, scenario.simulation->seed)
        .simulation->tissue.misalignment.bevel_deg;
}

}  // namespace

Scenario drawSessionInsertion(const Scenario& scenario, std::uint64_t k) {
    if (!scenario.simulation) {
        return scenario;
    }
    Scenario world = drawSimulation(scenario, scenario.simulation->seed + k);
    world.simulation->tissue.misalignment.bevel_deg = sessionMisalignmentDeg(scenario);
    return world;
}

Scenario sessionMounting(const Scenario& scenario) {
    if (!scenario.simulation) {
        return scenario;
    }
    Scenario s = scenario;
    s.simulation->tissue.misalignment.bevel_deg = sessionMisalignmentDeg(scenario);
    auto& laws = s.simulation->distributions;
    laws.erase(std::remove_if(laws.begin(), laws.end(),
                              [](const KeyDistribution& d) { return d.key == kMisalignmentKey; }),
               laws.end());
    return s;
}

}  // namespace needlesteer
