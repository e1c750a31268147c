#include <gtest/gtest.h>

#include "tests/support/command_run.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/commands.h"
#include "core/session/event_payloads.h"
#include "core/session/frame_codec.h"
#include "core/session/mcap_reader.h"
#include "core/session/session_writer.h"
#include "tests/core/session/session_test_support.h"

// `needlesteer sessions` and `needlesteer export` through the command table, as main()
// runs them: exit status, stdout, stderr, and the files written.
namespace needlesteer {
namespace {

using test::makeFrame;
using test::makeSample;
using test::ScratchDir;

using test::CommandRun;
CommandRun run(const std::string& command, const std::vector<std::string>& args) {
    return test::runCommand(command, args);
}

std::size_t lines(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

std::size_t fileLines(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return lines(text.str());
}

void writeSession(const std::filesystem::path& file, int samples, bool finish) {
    SessionSetup setup;
    setup.scenario_name = "cli";
    SessionWriter writer(file, setup);
    for (int i = 0; i < samples; ++i) {
        writer.writeTelemetry(makeSample(i));
    }
    for (int f = 0; f < 4; ++f) {
        writer.writeFrame(encodeFrame(makeFrame(f), f * 0.1, f, 80));
    }
    writer.writeEvent(tipUpdateEvent(0.2, Configuration{{1.0, 2.0}, 0.5}, "operator"));
    writer.writeEvent(runEvent(0.3, EventKind::Stop, "operator", 1.75));
    if (finish) {
        writer.finish(SessionOutcome{"operator", 1.75},
                      RecordingCounts{static_cast<std::uint64_t>(samples), 4, 2, 0, 0, 0});
    }
}

TEST(SessionsCommand, ListsEverySessionWithItsSummaryAndState) {
    ScratchDir dir;
    writeSession(dir / "20240101-100000-a.nsession.sqlite", 300, true);
    writeSession(dir / "20240101-110000-b.nsession.sqlite", 50, false);  // left "running"
    { std::ofstream(dir / "20240101-120000-c.nsession.sqlite") << "not a database at all"; }

    const CommandRun text = run("sessions", {dir.path().string()});
    EXPECT_EQ(text.status, 0) << text.err;
    EXPECT_NE(text.out.find("20240101-100000-a.nsession.sqlite"), std::string::npos);
    EXPECT_NE(text.out.find("complete"), std::string::npos);
    EXPECT_NE(text.out.find("interrupted"), std::string::npos);
    EXPECT_NE(text.out.find("1.75 mm"), std::string::npos);
    EXPECT_NE(text.out.find("unreadable"), std::string::npos);
    EXPECT_NE(text.out.find("3 session(s), 1 unreadable"), std::string::npos) << text.out;

    const CommandRun json = run("sessions", {dir.path().string(), "--json"});
    ASSERT_EQ(json.status, 0);
    ASSERT_EQ(lines(json.out), 3U);
    std::istringstream rows(json.out);
    std::string row;
    std::getline(rows, row);
    const auto a = nlohmann::json::parse(row);
    EXPECT_EQ(a["state"], "complete");
    EXPECT_EQ(a["telemetry_samples"], 300);
    EXPECT_EQ(a["frames"], 4);
    EXPECT_EQ(a["operator_updates"], 1);
    EXPECT_DOUBLE_EQ(a["final_error_mm"].get<double>(), 1.75);
    std::getline(rows, row);
    EXPECT_EQ(nlohmann::json::parse(row)["state"], "interrupted");
    std::getline(rows, row);
    EXPECT_EQ(nlohmann::json::parse(row)["state"], "unreadable");
}

TEST(ExportCommand, WritesCsvWithTheRightRowCountsAndAReadableMcap) {
    ScratchDir dir;
    const auto session = dir / "s.nsession.sqlite";
    writeSession(session, 777, true);
    const CommandRun csv =
        run("export", {session.string(), "--csv", (dir / "out").string(), "--frames"});
    ASSERT_EQ(csv.status, 0) << csv.err;
    EXPECT_TRUE(csv.err.empty()) << csv.err;
    EXPECT_EQ(fileLines(dir / "out" / "telemetry.csv"), 778U);  // header + 777 samples
    EXPECT_EQ(fileLines(dir / "out" / "events.csv"), 3U);
    EXPECT_EQ(fileLines(dir / "out" / "frames.csv"), 5U);
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "frames" / "00000003.jpg"));

    const CommandRun mcap = run("export", {session.string(), "--mcap", (dir / "s.mcap").string()});
    ASSERT_EQ(mcap.status, 0) << mcap.err;
    EXPECT_EQ(readMcap(dir / "s.mcap").messages.size(), 777U + 4U + 2U);
}

TEST(ExportCommand, BadInputIsExitTwoWithOneLineOnStderrAndNothingOnStdout) {
    ScratchDir dir;
    const auto session = dir / "s.nsession.sqlite";
    writeSession(session, 10, true);
    { std::ofstream(dir / "junk.nsession.sqlite") << "junk"; }
    const std::vector<std::vector<std::string>> bad = {
        {},
        {session.string()},
        {session.string(), "--frames", "--mcap", (dir / "x.mcap").string()},
        {session.string(), "--csv"},
        {session.string(), "--zip", "x"},
        {(dir / "missing.nsession.sqlite").string(), "--csv", (dir / "o").string()},
        {(dir / "junk.nsession.sqlite").string(), "--csv", (dir / "o").string()},
    };
    for (const auto& args : bad) {
        const CommandRun r = run("export", args);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
        EXPECT_EQ(lines(r.err), 1U) << r.err;
    }
    const CommandRun junk = run("export", {(dir / "junk.nsession.sqlite").string(), "--csv", "o"});
    EXPECT_NE(junk.err.find("junk.nsession.sqlite"), std::string::npos) << junk.err;
    EXPECT_NE(junk.err.find("not an SQLite database"), std::string::npos) << junk.err;

    const CommandRun no_dir = run("sessions", {(dir / "nowhere").string()});
    EXPECT_EQ(no_dir.status, 2);
    EXPECT_TRUE(no_dir.out.empty());
    EXPECT_EQ(lines(no_dir.err), 1U);
}

TEST(ExportCommand, AnUnwritableDestinationIsAFailureNotBadInput) {
    ScratchDir dir;
    const auto session = dir / "s.nsession.sqlite";
    writeSession(session, 10, true);
    const CommandRun r =
        run("export", {session.string(), "--mcap", (dir / "no" / "such" / "x.mcap").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("cannot be written"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace needlesteer
