#pragma once

#include <cstdio>
#include <string>

#include "core/procedure/plan_request.h"

// How the insertion supervisor words numbers in what it tells the operator.
namespace needlesteer::text {

// `value` with `digits` decimals ("12.3").
inline std::string fixed(double value, int digits) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
    return buffer;
}

// Millimetres to a tenth ("12.3").
inline std::string mm(double value) {
    return fixed(value, 1);
}

// Up to three significant digits ("0.00344", "1.5").
inline std::string general(double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
    return buffer;
}

// "2 arc(s), 121.9 mm, planned in 3.4 ms".
inline std::string planSummary(const PlanOutcome& p) {
    return std::to_string(p.path.size()) + " arc(s), " + mm(p.path_length_mm) + " mm, planned in " +
           fixed(p.planning_time_ms, 1) + " ms";
}

}  // namespace needlesteer::text
