#pragma once

#include <iosfwd>
#include <string>
#include <vector>

// The command-line commands of `needlesteer COMMAND ...`. They run without a display and
// without a QApplication. Exit status: 0 success, 1 the work failed, 2 bad input or usage
// (then stdout stays empty and stderr has one line naming what was wrong).
namespace needlesteer::cli {

using CommandFunction = int (*)(const std::vector<std::string>& args, std::ostream& out,
                                std::ostream& err);

struct Command {
    const char* name;
    const char* summary;  // one line for `needlesteer --help`
    CommandFunction run;
};

// Every command, in the order `--help` lists them (commands.cpp is the one table).
const std::vector<Command>& commands();
const Command* findCommand(const std::string& name);

// `needlesteer --help` text and `--version` line.
std::string usage();
std::string versionLine();

}  // namespace needlesteer::cli
