#include "app/console/console_options.h"

#include "app/args/arguments.h"
#include "hw/link/endpoint.h"

namespace needlesteer::console {

ConsoleOptions parseConsoleOptions(const std::vector<std::string>& args) {
    cli::Arguments parser;
    parser.option("config", true, "rig configuration file (needlesteer.rig/1)")
        .option("screenshot", true, "perform a simulated insertion, save a PNG, quit")
        .option("screenshot-depth", true, "insertion depth of the picture, mm (default 40)")
        .option("controller", true, "ADDR:PORT of a needlesteer-controller to drive")
        .option("slicer", true,
                "ADDR:PORT to serve 3D Slicer's OpenIGTLinkIF on (e.g. 127.0.0.1:18945)");
    parser.parse(args);
    ConsoleOptions options;
    options.config_file = parser.value("config");
    if (options.config_file && options.config_file->empty()) {
        throw cli::UsageError("--config: expected a file name");
    }
    if (const auto file = parser.value("screenshot")) {
        if (file->empty()) {
            throw cli::UsageError("--screenshot: expected a .png file name");
        }
        options.screenshot_file = *file;
    }
    options.screenshot_depth_mm = parser.number("screenshot-depth", options.screenshot_depth_mm);
    if (!(options.screenshot_depth_mm > 0.0)) {
        throw cli::UsageError("--screenshot-depth: expected a depth in mm > 0");
    }
    if (const auto address = parser.value("controller")) {
        std::string error;
        const auto endpoint = link::parseEndpoint(*address, error);
        if (!endpoint) {
            throw cli::UsageError("--controller: " + error);
        }
        options.controller_address = endpoint->toString();  // with the default port if none
    }
    if (const auto listen = parser.value("slicer")) {
        std::string error;
        const auto endpoint = link::parseEndpoint(*listen, error);
        if (!endpoint) {
            throw cli::UsageError("--slicer: " + error);
        }
        options.slicer_listen = endpoint->toString();
    }
    const auto& positional = parser.positional();
    if (positional.size() > 1) {
        throw cli::UsageError("expected at most one scenario file, got " +
                              std::to_string(positional.size()) + " (" + positional[0] + ", " +
                              positional[1] + ", ...)");
    }
    if (!positional.empty()) {
        options.scenario_file = positional[0];
    }
    return options;
}

}  // namespace needlesteer::console
