#pragma once

#include <cstdint>

#include "core/scenario/scenario.h"

// One console session mounts one needle. Its roll in the holder (the bevel misalignment,
// tissue.misalignment.bevel_deg) is the needle's, not the tissue's: every insertion of the
// session has the same, while the tissue it meets (curvature ratio, friction, slip, entry
// errors, the camera's latency) is drawn anew for each insertion. The calibration wizard's
// bevel alignment measures that same misalignment, so the roll it stores corrects the
// insertions that follow. `needlesteer simulate` runs are independent experiments (a needle
// mounted anew for each) and draw every key per run (docs/simulation.md, "Console sessions").
namespace needlesteer {

// Insertion `k` (0, 1, ...) of a session on `scenario`: drawSimulation(scenario, seed + k),
// seed the scenario's simulation.seed, with the bevel misalignment of insertion 0. A
// scenario without a simulation block is returned as it is.
Scenario drawSessionInsertion(const Scenario& scenario, std::uint64_t k);

// The scenario at its laws' central values but for the session's bevel misalignment
// (insertion 0's, its law removed): the world of the wizard's simulated pure insertions.
Scenario sessionMounting(const Scenario& scenario);

}  // namespace needlesteer
