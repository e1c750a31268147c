#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/control/telemetry.h"

// The telemetry stream of the link: one SENSOR "Telemetry" message per decimated sample,
// its values in a fixed order (docs/controller-protocol.md, "Telemetry"), led by a layout
// version so that a console refuses a layout it does not know.
namespace needlesteer::link {

inline constexpr double kTelemetryLayoutVersion = 1.0;
inline constexpr std::size_t kTelemetryValueCount = 38;

std::vector<double> encodeTelemetry(const TelemetrySample& sample);
// Nullopt (and `error`) when the values are not a version-1 sample with valid enums.
std::optional<TelemetrySample> decodeTelemetry(const std::vector<double>& values,
                                               std::string& error);

}  // namespace needlesteer::link
