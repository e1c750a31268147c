#include "core/scenario/scenario_events.h"

#include <algorithm>

namespace needlesteer {

bool applyScenarioEvent(const ScenarioEvent& event, Target& target,
                        std::vector<Obstacle>& obstacles) {
    if (const auto* to = std::get_if<Eigen::Vector2d>(&event.action)) {
        target.position = *to;
        return true;
    }
    if (const auto* added = std::get_if<Obstacle>(&event.action)) {
        obstacles.push_back(*added);
        return true;
    }
    const auto& id = std::get<std::string>(event.action);
    const auto it = std::find_if(obstacles.begin(), obstacles.end(),
                                 [&id](const Obstacle& o) { return o.id == id; });
    if (it == obstacles.end()) {
        return false;
    }
    obstacles.erase(it);
    return true;
}

}  // namespace needlesteer
