#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/arc.h"
#include "core/geometry/configuration.h"

// The planned path P of section IV-A as a value type: a chain of arcs from a tip
// configuration at a known insertion depth (0 at the entry; d for a plan made mid-insertion
// from the tip at depth d), plus why planning failed when it did.
namespace needlesteer {

struct Plan {
    std::uint64_t id = 0;  // tags results for the console; 0 = not assigned
    Configuration start;
    double start_depth_mm = 0.0;
    std::vector<Arc> arcs;  // arcs[0].start == start; each next arc starts at the previous end

    bool empty() const { return arcs.empty(); }
    double lengthMm() const { return pathLength(arcs); }
    double endDepthMm() const { return start_depth_mm + lengthMm(); }
    Configuration end() const { return arcs.empty() ? start : arcs.back().end(); }
    // The planned tip configuration at insertion depth `depth_mm`, clamped to the plan.
    Configuration at(double depth_mm) const;
};

// Why no path came out. The strings (toString) are part of `needlesteer plan --json`.
enum class PlanFailure {
    none,
    invalid_problem,          // kappa_max, depth, margin or workspace unusable
    entry_outside_workspace,  // start outside the workspace or within the margin of its border
    entry_in_obstacle,        // start inside an obstacle or within the margin of one
    target_outside_workspace,
    target_in_obstacle,       // target inside an obstacle or within the margin of one
    target_beyond_max_depth,  // farther than the insertion depth left
    timeout,                  // time limit reached without a path
    iteration_limit,          // max_iterations reached without a path
    cancelled,                // the termination condition's cancel flag was raised
};

const char* toString(PlanFailure reason);

}  // namespace needlesteer
