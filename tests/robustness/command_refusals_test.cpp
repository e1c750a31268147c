// The commands on the inputs a hostile user tried, each through the error boundary of
// `needlesteer COMMAND` (cli::runCommand): every one ends in a refusal that names what was
// wrong and what was expected (exit status 2), or in a failure said on one line (1), within
// the time bound; never a crash, an abort or a run that does not end.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "tests/robustness/robustness_support.h"

namespace needlesteer::robustness {
namespace {

struct Row {
    std::string command;
    std::vector<std::string> args;
    int status;
    std::string expected;
};

void expectRows(const std::vector<Row>& rows) {
    for (const Row& row : rows) {
        const CommandRun r = run(row.command, row.args);
        expectRefusal(r, row.status, row.expected, describe(row.command, row.args));
    }
}

TEST(CommandRefusals, ANumberBeyondADoubleInAToolFile) {
    Scratch dir;
    const std::string tool = dir.write("tool.json", R"({"translation_mm": [0, 0, 1e999]})");
    expectRows({{"kinematics",
                 {"--joints", "0,0,0,0,0,0", "--tool", tool},
                 2,
                 "translation_mm[2]: expected a finite number"}});
}

TEST(CommandRefusals, ImageHeadersClaimingHugeSizesAreRefusedBeforeDecoding) {
    Scratch dir;
    const std::string png = dir.write("huge.png", lyingPng(100000, 100000));
    const std::string jpeg = dir.write("huge.jpg", lyingJpeg(65000, 65000));
    dir.write("frames/000.png", lyingPng(60000, 60000));
    const std::string calibration = dir.write("cal.json", goodCalibration());
    expectRows({
        {"calibrate",
         {png, "--board", "9x6", "--square-mm", "10"},
         2,
         "the PNG header claims 100000x100000 pixels; expected 1 to 16384 a side"},
        {"calibrate",
         {jpeg, "--board", "9x6", "--square-mm", "10"},
         2,
         "the JPEG header claims 65000x65000 pixels"},
        // A 20000x20000 view: over the calibration's own 16-megapixel limit too.
        {"calibrate",
         {dir.write("big.png", lyingPng(20000, 20000)), "--board", "9x6", "--square-mm", "10"},
         2,
         "claims 20000x20000"},
        {"calibrate",
         {dir.write("large.png", lyingPng(8000, 8000)), "--board", "9x6", "--square-mm", "10"},
         2,
         "at most 16 megapixels"},
        {"track",
         {dir / "frames", "--calibration", calibration, "--entry", "60,5,90"},
         2,
         "the PNG header claims 60000x60000 pixels"},
    });
}

TEST(CommandRefusals, CalibrationsNoRectificationCanBeMadeFrom) {
    Scratch dir;
    const auto cal = [&](const std::string& name, const std::string& from, const std::string& to) {
        return dir.write(name, goodCalibration({{from, to}}));
    };
    dir.write("frames/000.png", [] {
        cv::Mat image(480, 640, CV_8UC3, cv::Scalar(200, 200, 200));
        std::vector<unsigned char> bytes;
        cv::imencode(".png", image, bytes);
        return std::string(bytes.begin(), bytes.end());
    }());
    const std::string frames = dir / "frames";
    const std::vector<std::string> entry = {"--entry", "60,5,90"};
    auto track = [&](const std::string& calibration) {
        std::vector<std::string> args = {frames, "--calibration", calibration};
        args.insert(args.end(), entry.begin(), entry.end());
        return args;
    };
    expectRows({
        {"track", track(cal("tiny.json", "\"px_per_mm\": 4.0", "\"px_per_mm\": 1e-300")), 2,
         "rectified.px_per_mm': expected a number in [0.01, 100], got 1e-300"},
        {"track", track(cal("vast.json", "[120.0, 90.0]", "[1e300, 90.0]")), 2,
         "rectified.size_mm': expected 2 numbers in (0, 10000]"},
        {"track", track(cal("int.json", "[120.0, 90.0]", "[9000.0, 9000.0]")), 2,
         "expected a rectified image of at most 16384 pixels a side"},
        {"track", track(cal("flat.json", "[120.0, 90.0]", "[120.0, 0.01]")), 2,
         "expected a rectified image of at least 1x1 pixels"},
        {"track", track(cal("horizon.json", "[0.0, 0.0, 1.0]]", "[0.001, 0.0, -0.32]]")), 2,
         "expected the plane's horizon outside the 640x480 image"},
        {"track", track(dir.write("calibration.json", goodCalibration())), 0, ""},
    });
}

TEST(CommandRefusals, CalibrateRefusesToWriteWhatTrackCouldNotRead) {
    Scratch dir;
    const std::string png = dir.write("board.png", lyingPng(64, 48));
    expectRows({{"calibrate",
                 {png, "--board", "9x6", "--square-mm", "10", "--px-per-mm", "1e-300", "--out",
                  dir / "out.json"},
                 2,
                 "option --px-per-mm: expected a number in [0.01, 100], got 1e-300"}});
    EXPECT_FALSE(fs::exists(dir / "out.json"));
    // The same image many times is refused at the second, before any search.
    expectRows({{"calibrate",
                 {png, png, "--board", "9x6", "--square-mm", "10"},
                 2,
                 "given twice; expected each chessboard image once"}});
    std::vector<std::string> many;
    for (int i = 0; i < 51; ++i) {
        many.push_back(dir.write("view" + std::to_string(i) + ".png", lyingPng(64, 48)));
    }
    many.insert(many.end(), {"--board", "9x6", "--square-mm", "10"});
    expectRows({{"calibrate", many, 2, "expected at most 50 chessboard images, got 51"}});
}

TEST(CommandRefusals, ASymbolicLinkLoopInASessionFolderIsNotASession) {
    Scratch dir;
    dir.symlinkLoop("loop.nsession.sqlite");
    const CommandRun r = run("sessions", {dir.path().string()});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("0 session(s)"), std::string::npos) << r.out;
    expectRows({{"sessions", {dir / "loop.nsession.sqlite"}, 2, "not a folder"}});
}

TEST(CommandRefusals, DevicesAndFifosAreNeverRead) {
    Scratch dir;
    const std::string fifo = dir.fifo("pipe");
    expectRows({
        {"plan", {"/dev/zero"}, 2, "/dev/zero: a character device; expected a regular scenario"},
        {"plan", {fifo}, 2, "a FIFO (named pipe); expected a regular scenario file"},
        {"simulate", {"/dev/zero", "--feedback", "none"}, 2, "a character device"},
        {"scenario", {"check", "/dev/zero"}, 2, "/dev/zero: a character device"},
        {"scenario", {"check", fifo}, 2, "a FIFO (named pipe); expected a regular scenario file"},
        {"scenario",
         {"generate", "--count", "1", "--seed", "1", "--out", "/dev/null"},
         2,
         "option --out: /dev/null is a character device; expected a directory"},
        {"scenario",
         {"generate", "--count", "1", "--seed", "1", "--out", dir.symlinkLoop("loop")},
         2,
         "option --out: "},
        {"identify-curvature",
         {"/dev/zero"},
         2,
         "/dev/zero: a character device; expected a regular trajectory CSV file"},
        {"identify-curvature", {dir.path().string()}, 2, "a directory; expected a regular"},
        {"align-bevel",
         {"--run", "0:/dev/zero"},
         2,
         "/dev/zero: a character device; expected a regular trajectory CSV file"},
        {"align-bevel", {"--run", "0:" + fifo}, 2, "a FIFO (named pipe); expected a regular"},
        {"align-bevel", {"--simulate", "/dev/zero"}, 2, "a character device"},
        {"align-bevel",
         {"--config", "/dev/zero", "--simulate", "x.json"},
         2,
         "option --config: /dev/zero: a character device"},
        {"kinematics",
         {"--joints", "0,0,0,0,0,0", "--tool", "/dev/zero"},
         2,
         "a character device; expected a regular tool file"},
        {"track",
         {dir.path().string(), "--calibration", "/dev/zero", "--entry", "1,1,90"},
         2,
         "a character device; expected a regular calibration file"},
        {"track",
         {"/dev/zero", "--calibration", dir.write("c.json", goodCalibration()), "--entry",
          "1,1,90"},
         2,
         "a character device; expected a regular video file"},
        {"export", {"/dev/zero", "--mcap", dir / "out.mcap"}, 2, "a character device"},
        {"calibrate",
         {"/dev/zero", "--board", "9x6", "--square-mm", "10"},
         2,
         "a character device; expected a regular image file"},
    });
}

TEST(CommandRefusals, ScenariosThatWouldRunForeverAreRefusedAtLoad) {
    Scratch dir;
    const auto scenario = [&](const std::string& name, const std::string& from,
                              const std::string& to) {
        return dir.write(name, shortScenario({{from, to}}));
    };
    const std::string deep =
        scenario("deep.json", "\"max_depth_mm\": 60", "\"max_depth_mm\": 1e308");
    const std::string slow =
        scenario("slow.json", "\"time_limit_s\": 1.0", "\"time_limit_s\": 1e308");
    const std::string good = dir.write("good.json", shortScenario());
    expectRows({
        {"simulate",
         {deep, "--feedback", "none"},
         2,
         "needle.max_depth_mm: expected a number in (0, 1000], got 1e+308"},
        {"plan", {deep}, 2, "needle.max_depth_mm: expected a number in (0, 1000]"},
        {"plan", {slow}, 2, "planner.time_limit_s: expected a number in (0, 600], got 1e+308"},
        {"simulate", {slow, "--feedback", "none"}, 2, "planner.time_limit_s"},
        {"plan",
         {good, "--time-limit", "1e308"},
         2,
         "option --time-limit: expected a number in (0, 600], got 1e+308"},
        {"plan", {good, "--time-limit", "inf"}, 2, "'inf' is not a finite number"},
    });
}

TEST(CommandRefusals, HugeCountsOfEventsObstaclesAndVerticesAreRefused) {
    Scratch dir;
    std::string events;
    for (int i = 0; i < 1000; ++i) {
        events += std::string(i ? "," : "") + "{\"at_depth_mm\": " + std::to_string(i * 0.05) +
                  ", \"move_target_to\": [51, 35]}";
    }
    const std::string many_events = dir.write(
        "events.json", shortScenario({{"[{\"at_depth_mm\": 10, \"move_target_to\": [51.5, 35]}]",
                                       "[" + events + "]"}}));
    std::string obstacles;
    for (int i = 0; i < 1001; ++i) {
        obstacles += std::string(i ? "," : "") + "{\"id\": \"o" + std::to_string(i) +
                     "\", \"circle\": {\"center\": [90, 90], \"radius\": 1}}";
    }
    const std::string many_obstacles = dir.write(
        "obstacles.json",
        shortScenario({{"[{\"id\": \"cyst\", \"circle\": {\"center\": [20, 60], \"radius\": 5}}]",
                        "[" + obstacles + "]"}}));
    expectRows({
        {"simulate",
         {many_events, "--feedback", "none"},
         2,
         "simulation.events: expected at most 100 items, got 1000"},
        {"plan", {many_obstacles}, 2, "obstacles: expected at most 1000 items, got 1001"},
    });
}

// The most events a scenario may hold, each at its own depth (each a replan): the run ends,
// within the time bound, on the insertion's own end.
TEST(CommandRefusals, TheMostEventsAScenarioMayHoldStillEndInTime) {
    Scratch dir;
    std::string events;
    for (int i = 0; i < 100; ++i) {
        events += std::string(i ? "," : "") + "{\"at_depth_mm\": " + std::to_string(1.0 + i * 0.2) +
                  ", \"move_target_to\": [" + (i % 2 ? "51" : "51.5") + ", 35]}";
    }
    const std::string file = dir.write(
        "events.json", shortScenario({{"[{\"at_depth_mm\": 10, \"move_target_to\": [51.5, 35]}]",
                                       "[" + events + "]"}}));
    const CommandRun r = run("simulate", {file, "--feedback", "none", "--json"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_LT(r.seconds, kAnswerWithinS);
    EXPECT_NE(r.out.find("\"end_reason\""), std::string::npos) << r.out;
}

TEST(CommandRefusals, MisleadingMessagesNowSayWhatIsWrong) {
    Scratch dir;
    const std::string huge =
        dir.write("huge.json", shortScenario({{"[0, 0, 100, 100]", "[0, 0, 1e200, 1e200]"}}));
    const std::string inside = dir.write(
        "inside.json", shortScenario({{"\"position\": [51, 35]", "\"position\": [50.5, 5.5]"}}));
    const std::string good = dir.write("good.json", shortScenario());
    expectRows({
        {"plan", {huge}, 2, "workspace.rect[2]: expected a number in [-10000, 10000], got 1e+200"},
        {"plan", {inside}, 2, "the entry [50.0,5.0] is within its radius_mm"},
        {"plan",
         {good, "--from", "51,35,90"},
         2,
         "option --from: the start is within the target's radius_mm"},
        {"identify-curvature", {dir.path().string()}, 2, "a directory"},
        {"plan",
         {good, "--from", "50,5,1e308"},
         2,
         "option --from: DEG: expected a number in [-360, 360], got 1e+308"},
    });
}

TEST(CommandRefusals, TrackOptionsOutOfRange) {
    Scratch dir;
    const std::string calibration = dir.write("cal.json", goodCalibration());
    fs::create_directories(dir.path() / "frames");
    const auto track = [&](const std::string& option, const std::string& value) {
        return Row{
            "track",
            {dir / "frames", "--calibration", calibration, "--entry", "60,5,90", option, value},
            2,
            "option " + option + ": expected a number in"};
    };
    expectRows({
        track("--speed-mm-s", "1e308"),
        track("--speed-mm-s", "-1"),
        track("--fps", "1e-300"),
        track("--fps", "0"),
        track("--kappa", "1e308"),
        {"track",
         {dir / "frames", "--calibration", calibration, "--entry", "60,5,1e308"},
         2,
         "option --entry: DEG: expected a number in [-360, 360]"},
    });
}

TEST(CommandRefusals, ToolFilesWithDuplicateKeysAreRefused) {
    Scratch dir;
    const std::string tool =
        dir.write("tool.json", R"({"translation_mm": [0, 0, 50], "translation_mm": [0, 0, 500]})");
    expectRows({{"kinematics",
                 {"--joints", "0,0,0,0,0,0", "--tool", tool},
                 2,
                 "translation_mm: duplicate key; each key may appear only once"}});
}

}  // namespace
}  // namespace needlesteer::robustness
