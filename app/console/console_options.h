#pragma once

#include <optional>
#include <string>
#include <vector>

namespace needlesteer::console {

// `needlesteer [--config FILE] [SCENARIO.json]`: what the console opens with.
struct ConsoleOptions {
    std::optional<std::string> config_file;    // default: resources/config/rig.json (built in)
    std::optional<std::string> scenario_file;  // default: the paper-single-arc example
    // --screenshot FILE [--screenshot-depth MM]: insert, save a picture, quit (screenshot_run.h)
    std::optional<std::string> screenshot_file;
    double screenshot_depth_mm = 40.0;
    // --controller ADDR:PORT: drive a needlesteer-controller there (robot.backend "remote"),
    // whatever the configuration says.
    std::optional<std::string> controller_address;
    // --slicer ADDR:PORT: serve 3D Slicer there (slicer.listen), whatever the configuration says.
    std::optional<std::string> slicer_listen;
};

// Throws cli::UsageError (message names the option and what was expected).
ConsoleOptions parseConsoleOptions(const std::vector<std::string>& args);

}  // namespace needlesteer::console
