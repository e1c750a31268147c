// libFuzzer target: the scenario loader (core/scenario/scenario_loader.h) on arbitrary text.
// Checks that parseScenario either returns a Scenario or throws ScenarioError: any other
// exception escaping, a crash, or an AddressSanitizer / UBSan report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/scenario/scenario_error.h"
#include "core/scenario/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        (void)needlesteer::parseScenario(text, "fuzz.json");
    } catch (const needlesteer::ScenarioError&) {
        // The documented refusal of a bad scenario.
    }
    return 0;
}
