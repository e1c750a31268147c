#include <QApplication>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/console/main_window.h"

// `needlesteer COMMAND ...` runs a command-line command without a display; `--help` and
// `--version` need no display either; anything else opens the operator console.
int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty()) {
        if (args[0] == "--help" || args[0] == "-h") {
            std::cout << needlesteer::cli::usage();
            return 0;
        }
        if (args[0] == "--version") {
            std::cout << needlesteer::cli::versionLine() << "\n";
            return 0;
        }
        if (const auto* command = needlesteer::cli::findCommand(args[0])) {
            return command->run({args.begin() + 1, args.end()}, std::cout, std::cerr);
        }
        if (args[0].rfind("--", 0) != 0 && args[0].find(".json") == std::string::npos) {
            std::cerr << "needlesteer: unknown command '" << args[0]
                      << "'; run `needlesteer --help` for the list of commands\n";
            return 2;
        }
    }

    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("needlesteer"));
    QApplication::setOrganizationName(QStringLiteral("needlesteer"));
    needlesteer::console::MainWindow window;
    window.show();
    return QApplication::exec();
}
