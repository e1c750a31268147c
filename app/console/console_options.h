#pragma once

#include <optional>
#include <string>
#include <vector>

namespace needlesteer::console {

// `needlesteer [--config FILE] [SCENARIO.json]`: what the console opens with.
struct ConsoleOptions {
    std::optional<std::string> config_file;    // default: resources/config/rig.json (built in)
    std::optional<std::string> scenario_file;  // default: the paper-single-arc example
};

// Throws cli::UsageError (message names the option and what was expected).
ConsoleOptions parseConsoleOptions(const std::vector<std::string>& args);

}  // namespace needlesteer::console
