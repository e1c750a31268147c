// `needlesteer scenario generate --count N --seed S --out DIR [...]`: random, solvable
// scenarios for held-out evaluation (core/scenario_generation); `needlesteer scenario check
// FILE...`: whether each scenario is solvable, as `plan` decides it.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/args/arguments.h"
#include "app/cli/shard.h"
#include "core/scenario/scenario_loader.h"
#include "core/scenario_generation/scenario_generator.h"
#include "core/scenario_generation/solvability.h"

namespace needlesteer::cli {

int runScenario(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr long long kMaxCount = 10000;
constexpr long long kMaxSeed = std::numeric_limits<long long>::max();
// Seeds from here up are the held-out evaluation's (docs/scenario-format.md, "Seed policy").
constexpr long long kFirstHeldOutSeed = 1000;

const char* const kUsage =
    "Usage: needlesteer scenario generate --count N --seed S --out DIR [options]\n"
    "       needlesteer scenario check SCENARIO.json...\n";

Arguments generateArguments() {
    Arguments a;
    a.option("count", true, "number of scenarios, 1 to 10000")
        .option("seed", true,
                "the generator's seed, a whole number >= 1 (1 to 999: development; 1000 and up: "
                "the held-out evaluation's)")
        .option("out", true, "directory of the files DIR/gen-S-0000.json ... (created if missing)")
        .option("min-obstacles", true, "fewest obstacles per scenario (default 0)")
        .option("max-obstacles", true, "most obstacles per scenario (default 6, at most 50)")
        .option("shard", true,
                "K/N: only the scenarios of indices i with i mod N = K - 1 (the union of the "
                "shards K = 1..N is the unsharded set, file for file)")
        .option("force", false, "overwrite existing files of the same names")
        .option("json", false, "print one JSON summary instead of a line per scenario")
        .option("help", false, "show this help");
    return a;
}

Arguments checkArguments() {
    Arguments a;
    a.option("json", false, "one JSON object per scenario").option("help", false, "show this help");
    return a;
}

const char* typeName(fs::file_type type) {
    switch (type) {
        case fs::file_type::regular:
            return "a regular file";
        case fs::file_type::directory:
            return "a directory";
        case fs::file_type::symlink:
            return "a symbolic link";
        case fs::file_type::block:
            return "a block device";
        case fs::file_type::character:
            return "a character device";
        case fs::file_type::fifo:
            return "a FIFO (named pipe)";
        case fs::file_type::socket:
            return "a socket";
        default:
            return "not a regular file";
    }
}

// The output directory, created when missing; a file, a device or a symlink loop is refused.
fs::path outputDirectory(const std::string& dir) {
    std::error_code ec;
    const fs::file_status status = fs::status(dir, ec);
    if (ec && status.type() != fs::file_type::not_found) {
        throw UsageError("option --out: " + dir + ": " + ec.message() +
                         "; expected a directory (or a path to create)");
    }
    if (status.type() == fs::file_type::not_found) {
        fs::create_directories(dir, ec);
        if (ec || !fs::is_directory(dir)) {
            throw UsageError("option --out: cannot create the directory " + dir + " (" +
                             ec.message() + "); expected a writable directory");
        }
    } else if (status.type() != fs::file_type::directory) {
        throw UsageError("option --out: " + dir + " is " + typeName(status.type()) +
                         "; expected a directory (or a path to create)");
    }
    return dir;
}

// Digits only, at most 19 of them, within [min, max]: "12"; not "-1", "1e3", "NaN" or "".
bool wholeNumber(const std::string& text, long long min, long long max, long long* value) {
    if (text.empty() || text.size() > 19 ||
        text.find_first_not_of("0123456789") != std::string::npos) {
        return false;
    }
    const unsigned long long v = std::stoull(text);  // 19 digits always fit
    if (v > static_cast<unsigned long long>(max) || static_cast<long long>(v) < min) {
        return false;
    }
    *value = static_cast<long long>(v);
    return true;
}

// The whole-number option `name` within [min, max]; a refusal names the option and the range
// whatever was wrong (not a number, negative, too large).
long long wholeOption(const Arguments& a, const std::string& name, long long fallback,
                      long long min, long long max) {
    const auto text = a.value(name);
    if (!text) {
        return fallback;
    }
    long long v = 0;
    if (!wholeNumber(*text, min, max, &v)) {
        throw UsageError("option --" + name + ": expected a whole number from " +
                         std::to_string(min) + " to " + std::to_string(max) + ", got '" + *text +
                         "'");
    }
    return v;
}

// Writes `text` to `file` through a temporary file beside it, renamed over it at the end:
// no half-written scenario is ever left under the final name.
void writeFile(const fs::path& file, const std::string& text) {
    const fs::path partial = file.string() + ".partial";
    {
        std::ofstream stream(partial, std::ios::binary | std::ios::trunc);
        stream << text;
        stream.close();
        if (!stream) {
            std::error_code ec;
            fs::remove(partial, ec);
            throw std::runtime_error("writing " + partial.string() +
                                     " failed (disk full, or not writable?)");
        }
    }
    std::error_code ec;
    fs::rename(partial, file, ec);
    if (ec) {
        fs::remove(partial, ec);
        throw std::runtime_error("cannot rename " + partial.string() + " to " + file.string() +
                                 ": " + ec.message());
    }
}

std::string fixed1(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", v);
    return text;
}

int runGenerate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    Arguments a = generateArguments();
    GeneratorSettings settings;
    fs::path dir;
    std::uint64_t seed = 0;
    std::vector<int> indices;
    std::vector<fs::path> files;
    try {
        a.parse(args);
        if (a.has("help")) {
            out << "Usage: needlesteer scenario generate --count N --seed S --out DIR [options]\n"
                << "Writes N random scenarios (docs/scenario-format.md, \"Generated "
                   "scenarios\"), each\n"
                << "checked solvable by the planner, as DIR/gen-S-0000.json ... Scenario i "
                   "depends only on\n"
                << "(S, i). Exit status: 0 all written, 1 a scenario had no solvable candidate "
                   "or a\nfile could not be written, 2 bad input.\n\nOptions:\n"
                << a.help();
            return 0;
        }
        if (!a.positional().empty()) {
            throw UsageError("scenario generate: unexpected argument '" + a.positional().front() +
                             "'; expected only options");
        }
        for (const char* required : {"count", "seed", "out"}) {
            if (!a.has(required)) {
                throw UsageError(std::string("scenario generate: option --") + required +
                                 " is required (see --help)");
            }
        }
        const auto count = static_cast<int>(wholeOption(a, "count", 0, 1, kMaxCount));
        seed = static_cast<std::uint64_t>(wholeOption(a, "seed", 0, 1, kMaxSeed));
        settings.min_obstacles =
            static_cast<int>(wholeOption(a, "min-obstacles", settings.min_obstacles, 0, 50));
        settings.max_obstacles =
            static_cast<int>(wholeOption(a, "max-obstacles", settings.max_obstacles, 0, 50));
        if (settings.min_obstacles > settings.max_obstacles) {
            throw UsageError("option --min-obstacles: " + std::to_string(settings.min_obstacles) +
                             " is more than --max-obstacles " +
                             std::to_string(settings.max_obstacles) + "; expected min <= max");
        }
        const Shard shard =
            a.value("shard") ? parseShard(*a.value("shard"), "scenario generate") : Shard{};
        dir = outputDirectory(*a.value("out"));
        indices = shardIndices(count, static_cast<int>(shard.k), static_cast<int>(shard.n));
        for (const int i : indices) {
            files.push_back(dir / (generatedScenarioName(seed, i) + ".json"));
        }
        // Every name is checked before anything is written: no file is lost, and no run
        // stops half-way on a name it could have refused at the start.
        for (const fs::path& file : files) {
            std::error_code ec;
            const fs::file_status status = fs::symlink_status(file, ec);
            if (status.type() == fs::file_type::not_found) {
                continue;
            }
            if (!a.has("force")) {
                throw UsageError(file.string() +
                                 " exists; expected a new file name (another "
                                 "--out, or --force to overwrite)");
            }
            if (status.type() != fs::file_type::regular) {
                throw UsageError(file.string() + " is " + typeName(status.type()) +
                                 "; --force overwrites only regular files");
            }
        }
    } catch (const UsageError& e) {
        err << "needlesteer scenario generate: " << e.what() << "\n";
        return 2;
    }
    if (seed >= static_cast<std::uint64_t>(kFirstHeldOutSeed)) {
        err << "needlesteer scenario generate: note: seed " << seed
            << " is a held-out evaluation seed (>= " << kFirstHeldOutSeed
            << "); use seeds 1 to 999 while developing or tuning\n";
    }

    Json summary;
    summary["seed"] = seed;
    summary["count"] = indices.size();
    summary["out"] = dir.string();
    Json list = Json::array();
    long candidates = 0;
    try {
        for (std::size_t k = 0; k < indices.size(); ++k) {
            const GeneratedScenario g = generateScenario(settings, seed, indices[k]);
            writeFile(files[k], g.text);
            candidates += g.attempts;
            const std::size_t n = g.scenario.obstacles.size();
            if (a.has("json")) {
                list.push_back({{"file", files[k].string()},
                                {"name", g.scenario.name},
                                {"obstacles", n},
                                {"obstacles_across", g.obstacles_across},
                                {"planned_length_mm", std::round(g.planned_length_mm * 10) / 10},
                                {"reach_ratio", std::round(g.reach_ratio * 100) / 100},
                                {"attempts", g.attempts}});
            } else {
                out << files[k].string() << ": " << n << (n == 1 ? " obstacle" : " obstacles")
                    << " (" << g.obstacles_across << " across the straight line), planned "
                    << fixed1(g.planned_length_mm) << " mm, attempt " << g.attempts << "\n";
            }
        }
    } catch (const std::exception& e) {
        err << "needlesteer scenario generate: " << e.what() << "\n";
        return 1;
    }
    if (a.has("json")) {
        summary["candidates"] = candidates;
        summary["rejected"] = candidates - static_cast<long>(indices.size());
        summary["scenarios"] = std::move(list);
        out << summary.dump() << "\n";
    }
    return 0;
}

int runCheck(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    Arguments a = checkArguments();
    std::vector<Scenario> scenarios;
    try {
        a.parse(args);
        if (a.has("help")) {
            out << "Usage: needlesteer scenario check SCENARIO.json... [--json]\n"
                << "Loads each scenario and plans it with its planner settings, as `needlesteer "
                   "plan`\ndoes. Exit status: 0 every scenario is solvable, 1 some is not, 2 bad "
                   "input.\n\nOptions:\n"
                << a.help();
            return 0;
        }
        if (a.positional().empty()) {
            throw UsageError("scenario check: expected one or more scenario files, got none");
        }
        // All are read before any is planned: a bad file is refused with nothing printed.
        for (const std::string& file : a.positional()) {
            scenarios.push_back(loadScenarioFile(file));
        }
    } catch (const InputError& e) {
        err << "needlesteer scenario check: " << e.what() << "\n";
        return 2;
    }
    bool all = true;
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
        const std::string& file = a.positional()[i];
        const Solvability s = checkSolvable(scenarios[i]);
        all = all && s.solvable;
        if (a.has("json")) {
            Json j;
            j["file"] = file;
            j["solvable"] = s.solvable;
            j["path_length_mm"] = s.solvable ? Json(s.path_length_mm) : Json(nullptr);
            j["arcs"] = s.arcs;
            j["iterations"] = s.iterations;
            j["planning_time_ms"] = std::round(s.planning_time_ms * 1e3) / 1e3;
            if (!s.solvable) {
                j["reason"] = s.reason;
            }
            out << j.dump() << "\n";
        } else if (s.solvable) {
            out << file << ": solvable, " << s.arcs << " arc(s), " << fixed1(s.path_length_mm)
                << " mm, " << s.iterations << " iterations\n";
        } else {
            out << file << ": not solvable: " << s.reason << "\n";
        }
    }
    return all ? 0 : 1;
}

}  // namespace

int runScenario(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    const std::string sub = args.empty() ? std::string() : args.front();
    const std::vector<std::string> rest(args.begin() + (args.empty() ? 0 : 1), args.end());
    if (sub == "generate") {
        return runGenerate(rest, out, err);
    }
    if (sub == "check") {
        return runCheck(rest, out, err);
    }
    if (sub == "--help" || sub == "-h") {
        out << kUsage
            << "\n  generate   write random, solvable scenarios for held-out evaluation\n"
               "  check      say whether scenario files are solvable by the planner\n"
               "\nRun `needlesteer scenario generate --help` for its options.\n";
        return 0;
    }
    err << "needlesteer scenario: "
        << (sub.empty() ? std::string("expected a subcommand") : "unknown subcommand '" + sub + "'")
        << "; expected generate or check\n";
    return 2;
}

}  // namespace needlesteer::cli
