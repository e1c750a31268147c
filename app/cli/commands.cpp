#include "app/cli/commands.h"

#include <algorithm>

#include "core/common/version.h"

namespace needlesteer::cli {

// Add a command: declare its function in commands.h and add one row to the table below.

const std::vector<Command>& commands() {
    static const std::vector<Command> table = {
        {"plan", "plan a path of circular arcs with the Arc-based RRT (JSON, SVG)", runPlan},
        {"scenario", "generate random solvable scenarios (held-out evaluation), or check files",
         runScenario},
        {"simulate", "run simulated closed-loop insertions (none, operator or tracking feedback)",
         runSimulate},
        {"soak", "repeated simulated insertions with random faults, checking the safe stop",
         runSoak},
        {"results", "merge the shards of a simulated study (simulate --json --shard K/N)",
         runResults},
        {"sessions", "list the recorded sessions of a folder with their summary", runSessions},
        {"export", "export a recorded session as CSV files or an MCAP file", runExport},
        {"review", "replay a recorded session: video, overlays, plots, events", runReview},
        {"kinematics", "Viper s650 forward kinematics and Jacobians at one joint configuration",
         runKinematics},
        {"calibrate", "calibrate the camera to the phantom plane from chessboard images",
         runCalibrate},
        {"track", "track the needle tip in a recorded video or image directory", runTrack},
        {"identify-curvature", "identify kappa_max from pure-insertion tip trajectories (CSV)",
         runIdentifyCurvature},
        {"align-bevel", "find the bevel's roll in the holder from pure insertions at roll offsets",
         runAlignBevel},
    };
    return table;
}

const Command* findCommand(const std::string& name) {
    for (const Command& c : commands()) {
        if (name == c.name) {
            return &c;
        }
    }
    return nullptr;
}

std::string versionLine() {
    return std::string(kProjectName) + " " + kVersion;
}

std::string usage() {
    std::string text =
        "Usage: needlesteer [--config FILE] [SCENARIO.json]   open the operator console\n"
        "       needlesteer COMMAND [ARGS...]               run a command without a display\n"
        "\n"
        "needlesteer is the operator console for robot-assisted needle steering by\n"
        "duty-cycling. With no robot and no camera it runs on the simulated rig.\n"
        "\n"
        "Options:\n"
        "  --help       show this help and exit\n"
        "  --version    show the version and exit\n"
        "  --config FILE            rig configuration (docs/rig-configuration.md)\n"
        "  --screenshot FILE.png    perform a simulated insertion, save the window, quit\n"
        "  --screenshot-depth MM    depth of that picture (default 40)\n"
        "\n"
        "Every insertion is recorded to $NEEDLESTEER_SESSION_DIR, else\n"
        "~/.local/share/needlesteer/sessions.\n";
    if (!commands().empty()) {
        text += "\nCommands:\n";
        for (const Command& c : commands()) {
            std::string name = c.name;
            name.resize(std::max<std::size_t>(name.size() + 2, 20), ' ');
            text += "  " + name + c.summary + "\n";
        }
        text += "\nRun `needlesteer COMMAND --help` for a command's options.\n";
    }
    return text;
}

}  // namespace needlesteer::cli
