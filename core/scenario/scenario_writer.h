#pragma once

#include <string>

#include "core/scenario/scenario.h"

namespace needlesteer {

// The scenario as a `needlesteer.scenario/1` document, in the key order of the format, every
// value written explicitly (defaults included, so a saved experiment does not depend on the
// defaults of a later version). Round-trips exactly: parseScenario(writeScenario(s)) == s,
// angles included (the degrees written are chosen to convert back to the same radians), for
// every scenario parseScenario accepts.
std::string writeScenario(const Scenario& scenario);

}  // namespace needlesteer
