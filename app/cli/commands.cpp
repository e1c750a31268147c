#include "app/cli/commands.h"

#include <algorithm>

#include "core/common/version.h"

namespace needlesteer::cli {

// Add a command: declare its function here and add one row to the table below.

const std::vector<Command>& commands() {
    static const std::vector<Command> table = {};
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

std::string versionLine() { return std::string(kProjectName) + " " + kVersion; }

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
        "  --version    show the version and exit\n";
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
