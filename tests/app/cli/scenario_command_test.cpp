#include <gtest/gtest.h>

#include "tests/support/command_run.h"
#include "tests/support/scratch_dir.h"

#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

// `needlesteer scenario generate` and `needlesteer scenario check` through the command
// table, as main() runs them. Development seeds only (1 to 999): seeds from 1000 up are the
// held-out evaluation's and are never generated here.
namespace needlesteer {
namespace {

namespace fs = std::filesystem;
using test::CommandRun;

CommandRun scenario(const std::vector<std::string>& args) {
    return test::runCommand("scenario", args);
}

// Paths as strings: the commands take their arguments as text.
class Scratch : public test::ScratchDir {
  public:
    Scratch() : test::ScratchDir("needlesteer-gen") {}
    std::string operator/(const std::string& name) const {
        return (test::ScratchDir::operator/(name)).string();
    }
};

std::string readFile(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// File name -> contents, of every file in `dir`.
std::map<std::string, std::string> filesIn(const std::string& dir) {
    std::map<std::string, std::string> files;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        files[e.path().filename().string()] = readFile(e.path());
    }
    return files;
}

void expectRefusal(const CommandRun& r, const std::vector<std::string>& mentions) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const std::string& m : mentions) {
        EXPECT_NE(r.err.find(m), std::string::npos) << "expected '" << m << "' in: " << r.err;
    }
}

// Scenario files kept beside the others: at most two obstacles, so that planning each
// candidate is quick.
std::vector<std::string> generate(const std::string& dir, const std::string& count,
                                  const std::string& seed, std::vector<std::string> more = {}) {
    std::vector<std::string> args = {"generate", "--count",         count, "--seed", seed, "--out",
                                     dir,        "--max-obstacles", "2"};
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

TEST(ScenarioCommand, GenerateWritesCountFilesThatPlanSolves) {
    Scratch scratch;
    const std::string dir = scratch / "set";  // created by the command
    const CommandRun r = scenario(generate(dir, "3", "17"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 3) << r.out;
    const auto files = filesIn(dir);
    ASSERT_EQ(files.size(), 3u);
    for (const char* name : {"gen-17-0000.json", "gen-17-0001.json", "gen-17-0002.json"}) {
        ASSERT_EQ(files.count(name), 1u) << name;
    }
    // `plan` solves them, with the scenario's own planner settings (time limit included).
    for (const char* name : {"gen-17-0000.json", "gen-17-0002.json"}) {
        const CommandRun plan = test::runCommand("plan", {scratch / ("set/" + std::string(name))});
        EXPECT_EQ(plan.status, 0) << name << "\n" << plan.out << plan.err;
        EXPECT_NE(plan.out.find(", valid"), std::string::npos) << plan.out;
    }
    const CommandRun check =
        scenario({"check", dir + "/gen-17-0000.json", dir + "/gen-17-0001.json"});
    EXPECT_EQ(check.status, 0) << check.out << check.err;
    EXPECT_EQ(std::count(check.out.begin(), check.out.end(), '\n'), 2) << check.out;
    EXPECT_NE(check.out.find("gen-17-0001.json: solvable, "), std::string::npos) << check.out;
}

TEST(ScenarioCommand, JsonSummaryCountsTheScenariosAndTheirAttempts) {
    Scratch scratch;
    const CommandRun r = scenario(generate(scratch / "set", "2", "18", {"--json"}));
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["seed"], 18);
    EXPECT_EQ(j["count"], 2);
    ASSERT_EQ(j["scenarios"].size(), 2u);
    EXPECT_EQ(j["scenarios"][1]["name"], "gen-18-0001");
    long attempts = 0;
    for (const auto& s : j["scenarios"]) {
        EXPECT_GE(s["attempts"].get<int>(), 1);
        EXPECT_LE(s["obstacles"].get<int>(), 2);
        attempts += s["attempts"].get<long>();
    }
    EXPECT_EQ(j["candidates"].get<long>(), attempts);
    EXPECT_EQ(j["rejected"].get<long>(), attempts - 2);
}

TEST(ScenarioCommand, TheShardsTogetherAreTheUnshardedSetFileForFile) {
    Scratch scratch;
    ASSERT_EQ(scenario(generate(scratch / "all", "5", "19")).status, 0);
    for (const char* shard : {"1/3", "2/3", "3/3"}) {
        const CommandRun r = scenario(generate(scratch / "shards", "5", "19", {"--shard", shard}));
        ASSERT_EQ(r.status, 0) << shard << ": " << r.err;
    }
    const auto all = filesIn(scratch / "all");
    EXPECT_EQ(all.size(), 5u);
    EXPECT_EQ(filesIn(scratch / "shards"), all);  // same names, byte for byte
    // Shard 2/3 of five is indices 1 and 4.
    ASSERT_EQ(scenario(generate(scratch / "two", "5", "19", {"--shard", "2/3"})).status, 0);
    const auto two = filesIn(scratch / "two");
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(two.count("gen-19-0001.json"), 1u);
    EXPECT_EQ(two.count("gen-19-0004.json"), 1u);
}

TEST(ScenarioCommand, ExistingFilesAreRefusedWithoutForceNamingTheFile) {
    Scratch scratch;
    const std::string dir = scratch / "set";
    ASSERT_EQ(scenario(generate(dir, "2", "20")).status, 0);
    const std::string before = readFile(dir + "/gen-20-0001.json");
    std::ofstream(dir + "/gen-20-0000.json") << "kept";
    const CommandRun again = scenario(generate(dir, "2", "20"));
    expectRefusal(again, {dir + "/gen-20-0000.json exists", "--force"});
    EXPECT_EQ(readFile(dir + "/gen-20-0000.json"), "kept");  // nothing written
    const CommandRun forced = scenario(generate(dir, "2", "20", {"--force"}));
    ASSERT_EQ(forced.status, 0) << forced.err;
    EXPECT_NE(readFile(dir + "/gen-20-0000.json"), "kept");
    EXPECT_EQ(readFile(dir + "/gen-20-0001.json"), before);  // the same bytes again
    EXPECT_FALSE(fs::exists(dir + "/gen-20-0000.json.partial"));
}

TEST(ScenarioCommand, AnOutputThatIsARegularFileIsRefused) {
    Scratch scratch;
    const std::string file = scratch / "not-a-dir";
    std::ofstream(file) << "x";
    expectRefusal(scenario(generate(file, "1", "21")),
                  {"option --out: " + file + " is a regular file", "expected a directory"});
}

TEST(ScenarioCommand, BadCountsSeedsAndShardsNameTheOptionAndTheRange) {
    Scratch scratch;
    const std::string dir = scratch / "set";
    const std::string count_range = "option --count: expected a whole number from 1 to 10000";
    const std::string seed_range =
        "option --seed: expected a whole number from 1 to 9223372036854775807";
    const std::string shard_range =
        "scenario generate: --shard expects K/N with whole numbers 1 <= K <= N <= 100000";
    const struct {
        std::vector<std::string> args;
        std::string expected;
    } cases[] = {
        {{"--count", "0", "--seed", "1"}, count_range + ", got '0'"},
        {{"--count", "10001", "--seed", "1"}, count_range + ", got '10001'"},
        {{"--count", "-3", "--seed", "1"}, count_range + ", got '-3'"},
        {{"--count", "NaN", "--seed", "1"}, count_range + ", got 'NaN'"},
        {{"--count", "1e308", "--seed", "1"}, count_range + ", got '1e308'"},
        {{"--count", "2.5", "--seed", "1"}, count_range + ", got '2.5'"},
        {{"--count", "1", "--seed", "-1"}, seed_range + ", got '-1'"},
        {{"--count", "1", "--seed", "0"}, seed_range + ", got '0'"},
        {{"--count", "1", "--seed", "NaN"}, seed_range + ", got 'NaN'"},
        {{"--count", "1", "--seed", "1e308"}, seed_range + ", got '1e308'"},
        {{"--count", "1", "--seed", "99999999999999999999"},
         seed_range + ", got '99999999999999999999'"},
        {{"--count", "3", "--seed", "1", "--shard", "0/3"}, shard_range + ", got '0/3'"},
        {{"--count", "3", "--seed", "1", "--shard", "4/3"}, shard_range + ", got '4/3'"},
        {{"--count", "3", "--seed", "1", "--shard", "a/b"}, shard_range + ", got 'a/b'"},
        {{"--count", "3", "--seed", "1", "--shard", "-1/3"}, shard_range + ", got '-1/3'"},
        {{"--count", "3", "--seed", "1", "--shard", "1/1e308"}, shard_range + ", got '1/1e308'"},
        {{"--count", "3", "--seed", "1", "--shard", "2"}, shard_range + ", got '2'"},
        {{"--count", "3", "--seed", "1", "--max-obstacles", "51"},
         "option --max-obstacles: expected a whole number from 0 to 50, got '51'"},
        {{"--count", "3", "--seed", "1", "--min-obstacles", "4", "--max-obstacles", "2"},
         "option --min-obstacles: 4 is more than --max-obstacles 2; expected min <= max"},
        {{"--seed", "1"}, "option --count is required"},
        {{"--count", "1"}, "option --seed is required"},
    };
    for (const auto& c : cases) {
        std::vector<std::string> args = {"generate", "--out", dir};
        args.insert(args.end(), c.args.begin(), c.args.end());
        SCOPED_TRACE(c.expected);
        expectRefusal(scenario(args), {c.expected});
    }
    EXPECT_FALSE(fs::exists(dir + "/gen-1-0000.json"));
}

TEST(ScenarioCommand, CheckSaysWhichAreNotSolvableAndWhy) {
    Scratch scratch;
    ASSERT_EQ(scenario(generate(scratch / "set", "1", "22")).status, 0);
    const std::string good = scratch / "set/gen-22-0000.json";
    const std::string bad =
        std::string(NEEDLESTEER_TEST_RESOURCES) + "/scenarios/entry-in-obstacle.json";
    const CommandRun r = scenario({"check", good, bad});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.out.find(good + ": solvable, "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(bad + ": not solvable: entry_in_obstacle: "), std::string::npos) << r.out;

    const CommandRun json = scenario({"check", bad, "--json"});
    EXPECT_EQ(json.status, 1);
    const nlohmann::json j = nlohmann::json::parse(json.out);
    EXPECT_EQ(j["solvable"], false);
    EXPECT_EQ(j["reason"].get<std::string>().rfind("entry_in_obstacle: ", 0), 0u) << json.out;
}

TEST(ScenarioCommand, CheckRefusesAMissingOrBadFileBeforePlanningAny) {
    Scratch scratch;
    const std::string missing = scratch / "no-such-scenario.json";
    const std::string good =
        std::string(NEEDLESTEER_SOURCE_DIR) + "/resources/scenarios/obstacle-detour.json";
    expectRefusal(scenario({"check", good, missing}),
                  {missing + ": cannot open the scenario file"});
    const std::string bad =
        std::string(NEEDLESTEER_TEST_RESOURCES) + "/scenarios/bad-negative-radius.json";
    expectRefusal(scenario({"check", bad}), {"obstacles[2].circle.radius"});
    expectRefusal(scenario({"check"}), {"expected one or more scenario files"});
    expectRefusal(scenario({}), {"expected a subcommand", "generate or check"});
    expectRefusal(scenario({"frobnicate"}), {"unknown subcommand 'frobnicate'"});
}

}  // namespace
}  // namespace needlesteer
