#pragma once

#include <vector>

#include "core/scenario/scenario.h"

namespace needlesteer {

// A scenario event (section VI: the workspace or the target changing during the insertion)
// applied to a target and obstacles: move the target, add an obstacle, remove one by id.
// False when a removal names no present obstacle (nothing changes then).
bool applyScenarioEvent(const ScenarioEvent& event, Target& target,
                        std::vector<Obstacle>& obstacles);

}  // namespace needlesteer
