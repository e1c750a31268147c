#pragma once

#include <array>
#include <optional>

#include "core/geometry/arc.h"
#include "core/geometry/configuration.h"

namespace needlesteer {

// The biarc with equal tangent lengths from `from` to `to`: two arcs, the first tangent to
// `from`'s heading, the second ending at `to`'s position with `to`'s heading -- the simplest
// curve of piecewise-constant curvature that joins two tip configurations, which is how the
// adaptive replanner merges a displaced tip back onto its plan. With t0, t1 the unit headings
// and v = p1 - p0, the common tangent length d solves |v - d (t0 + t1)| = 2 d; the junction is
// the midpoint of p0 + d t0 and p1 - d t1. nullopt when no such biarc exists with both arcs
// turning by less than a half turn.
std::optional<std::array<Arc, 2>> biarc(const Configuration& from, const Configuration& to);

}  // namespace needlesteer
