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

// Runs `command` behind the error boundary every entry point has: an exception that escapes
// the command becomes one line on `err` naming the command and its inputs, exit status 2 for
// bad input (an InputError, core/common/input_error.h) and 1 for anything else, with
// "internal error" for what no one anticipated. Output that could not be written (a full
// disk, a closed pipe) is a failure too, exit status 1. Never an abort.
int runCommand(const Command& command, const std::vector<std::string>& args, std::ostream& out,
               std::ostream& err);

// "a.json, b.json": the positional arguments of `args`, for the last-resort messages.
std::string inputNames(const std::vector<std::string>& args);

// The commands themselves (each in its own <name>_command.cpp); commands() lists them all.
int runExport(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runSessions(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runReview(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runSimulate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runSoak(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runResults(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runKinematics(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runPlan(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runScenario(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runCalibrate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runTrack(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runIdentifyCurvature(const std::vector<std::string>& args, std::ostream& out,
                         std::ostream& err);
int runAlignBevel(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// Every command, in the order `--help` lists them (commands.cpp is the one table).
const std::vector<Command>& commands();
const Command* findCommand(const std::string& name);

// `needlesteer --help` text and `--version` line.
std::string usage();
std::string versionLine();

}  // namespace needlesteer::cli
