#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/args/arguments.h"
#include "core/session/session_error.h"
#include "core/session/session_files.h"
#include "core/session/session_reader.h"

// `needlesteer sessions DIR [--json]`: the recorded sessions of a folder with their summary.
namespace needlesteer::cli {

namespace {

std::string fixed(double v, int digits) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", digits, v);
    return text;
}

nlohmann::json summaryJson(const std::filesystem::path& file, const SessionInfo& info,
                           const SessionSummary& s) {
    nlohmann::json j = {{"file", file.filename().string()},
                        {"state", toString(s.state)},
                        {"scenario", info.scenario_name},
                        {"source", info.source},
                        {"created_utc", info.created_utc},
                        {"software_version", info.software_version},
                        {"duration_s", s.duration_s},
                        {"telemetry_samples", s.telemetry_samples},
                        {"frames", s.frames},
                        {"events", s.events},
                        {"plans", s.plans},
                        {"replans", s.replans},
                        {"updates", s.updates},
                        {"operator_updates", s.operator_updates},
                        {"faults", s.faults},
                        {"telemetry_dropped", s.telemetry_dropped},
                        {"frames_dropped", s.frames_dropped},
                        {"events_dropped", s.events_dropped}};
    j["final_error_mm"] = s.final_error_mm ? nlohmann::json(*s.final_error_mm) : nullptr;
    j["final_depth_mm"] = s.final_depth_mm ? nlohmann::json(*s.final_depth_mm) : nullptr;
    return j;
}

}  // namespace

// Declared in commands.cpp, the table of commands.
int runSessions(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

int runSessions(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    Arguments a;
    a.option("json", false, "one JSON object per session and per line")
        .option("help", false, "show this help");
    try {
        a.parse(args);
        if (a.has("help")) {
            out << "Usage: needlesteer sessions DIR [--json]\n"
                   "Lists the recorded sessions (*.nsession.sqlite) in DIR with their summary.\n\n"
                << a.help();
            return 0;
        }
        if (a.positional().size() != 1) {
            throw UsageError("sessions: expected one folder DIR, got " +
                             std::to_string(a.positional().size()) + " arguments");
        }
    } catch (const UsageError& e) {
        err << "needlesteer " << e.what() << "\n";
        return 2;
    }
    std::vector<std::filesystem::path> files;
    try {
        files = listSessionFiles(a.positional()[0]);
    } catch (const SessionError& e) {
        err << "needlesteer sessions: " << e.what() << "\n";
        return 2;
    }
    const bool json = a.has("json");
    if (!json) {
        out << "session                                             state        duration  "
               "samples  frames  updates  replans  faults  final error\n";
    }
    int unreadable = 0;
    for (const auto& file : files) {
        try {
            SessionReader reader(file);
            const SessionSummary s = reader.summary();
            if (json) {
                out << summaryJson(file, reader.info(), s).dump() << "\n";
                continue;
            }
            std::string name = file.filename().string();
            name.resize(std::max<std::size_t>(name.size() + 1, 52), ' ');
            std::string state = toString(s.state);
            state.resize(12, ' ');
            char row[160];
            std::snprintf(
                row, sizeof row, "%s%s %7ss %8llu %7llu %8d %8d %7d  %s\n", name.c_str(),
                state.c_str(), fixed(s.duration_s, 1).c_str(),
                static_cast<unsigned long long>(s.telemetry_samples),
                static_cast<unsigned long long>(s.frames), s.updates, s.replans, s.faults,
                s.final_error_mm ? (fixed(*s.final_error_mm, 2) + " mm").c_str() : "not recorded");
            out << row;
        } catch (const SessionError& e) {
            ++unreadable;
            if (json) {
                out << nlohmann::json{{"file", file.filename().string()},
                                      {"state", "unreadable"},
                                      {"error", e.what()}}
                           .dump()
                    << "\n";
            } else {
                out << file.filename().string() << "  unreadable: " << e.what() << "\n";
            }
        }
    }
    if (!json) {
        out << files.size() << " session(s)";
        if (unreadable > 0) {
            out << ", " << unreadable << " unreadable";
        }
        out << "\n";
    }
    return 0;
}

}  // namespace needlesteer::cli
