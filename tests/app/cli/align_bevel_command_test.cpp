#include <gtest/gtest.h>

#include "tests/support/command_run.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/common/angles.h"
#include "core/scenario/scenario_loader.h"
#include "hw/config/rig_config.h"
#include "hw/simulated/simulated_rig_factory.h"
#include "tests/support/rig_harness.h"

// `needlesteer align-bevel` through the command table, as main() runs it: from trajectory
// files with their roll offsets, and on the simulated rig's camera.
namespace needlesteer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::CommandRun;

CommandRun run(const std::vector<std::string>& args) {
    return test::runCommand("align-bevel", args);
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(::testing::TempDir()) / ("needlesteer_align_bevel_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

constexpr double kKappa = 0.004;

// The tracked tip of a pure insertion with the bevel rolled by `roll_deg` off the plane: the
// in-plane projection of the tilted arc (heading +y from (50, 5)), 1 mm apart, with 0.02 mm of
// tracking noise.
fs::path writeInsertion(const fs::path& file, double roll_deg, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.02);
    std::ofstream out(file);
    out << "x_mm,y_mm\n";
    for (int i = 0; i <= 100; ++i) {
        const double s = i;
        const double across = (1.0 - std::cos(kKappa * s)) / kKappa * std::cos(degToRad(roll_deg));
        out << 50.0 - across + noise(rng) << "," << 5.0 + std::sin(kKappa * s) / kKappa + noise(rng)
            << "\n";
    }
    return file;
}

// --run arguments for insertions at the offsets with the bevel misaligned by `phi_deg`.
std::vector<std::string> runs(const fs::path& dir, double phi_deg,
                              const std::vector<double>& offsets = {-20, -10, 0, 10, 20}) {
    std::vector<std::string> args;
    unsigned seed = 1;
    for (double o : offsets) {
        std::ostringstream name;
        name << "run" << seed << ".csv";
        const fs::path f = writeInsertion(dir / name.str(), o + phi_deg, seed++);
        std::ostringstream arg;
        arg << o << ":" << f.string();
        args.push_back("--run");
        args.push_back(arg.str());
    }
    return args;
}

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

TEST(AlignBevelCommand, FindsTheMisalignmentFromTrajectoryFiles) {
    const fs::path dir = scratch("files");
    const CommandRun r = run(plus(runs(dir, 4.0), {"--json"}));
    ASSERT_EQ(r.status, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_TRUE(j["valid"].get<bool>());
    EXPECT_NEAR(j["misalignment_deg"].get<double>(), 4.0, 0.3);
    EXPECT_NEAR(j["correction_deg"].get<double>(), -4.0, 0.3);
    EXPECT_NEAR(j["kappa_per_mm"].get<double>(), kKappa, 0.02 * kKappa);
    EXPECT_EQ(j["configured_roll_deg"].get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(j["bevel_roll_deg"].get<double>(), j["correction_deg"].get<double>());
    ASSERT_EQ(j["insertions"].size(), 5U);
    EXPECT_EQ(j["insertions"][0]["roll_offset_deg"].get<double>(), -20.0);
    EXPECT_LT(std::abs(j["insertions"][0]["residual_per_mm"].get<double>()), 0.01 * kKappa);
    // The text form says the same.
    const CommandRun text = run(runs(dir, 4.0));
    ASSERT_EQ(text.status, 0) << text.err;
    char line[64];
    std::snprintf(line, sizeof line, "correction_deg: %.2f", j["correction_deg"].get<double>());
    EXPECT_NE(text.out.find(line), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("offset -20.0 deg: kappa "), std::string::npos) << text.out;
}

TEST(AlignBevelCommand, WritesTheConfiguredRollPlusTheCorrection) {
    const fs::path dir = scratch("write");
    const fs::path in = dir / "rig.json";
    RigConfig base;
    base.needle.bevel_roll_deg = 1.0;  // already turned by 1 deg when the insertions were made
    base.duty_cycle.omega_ref_deg_s = 300.0;
    std::ofstream(in) << writeRigConfig(base);
    const fs::path out = dir / "aligned" / ".." / "aligned.json";  // through ../
    fs::create_directories(dir / "aligned");
    const CommandRun r =
        run(plus(runs(dir, 3.0), {"--config", in.string(), "--write-rig", out.string(), "--json"}));
    ASSERT_EQ(r.status, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_NEAR(j["bevel_roll_deg"].get<double>(), 1.0 - 3.0, 0.3);
    const RigConfig written = loadRigConfigFile((dir / "aligned.json").string());
    EXPECT_DOUBLE_EQ(written.needle.bevel_roll_deg, j["bevel_roll_deg"].get<double>());
    EXPECT_EQ(written.duty_cycle.omega_ref_deg_s, 300.0);  // the rest kept
    EXPECT_FALSE(fs::exists(dir / "aligned.json.part"));
}

TEST(AlignBevelCommand, RefusesToOverwriteAnInputEvenThroughDotDot) {
    const fs::path dir = scratch("overwrite");
    const fs::path in = dir / "rig.json";
    std::ofstream(in) << writeRigConfig(RigConfig{});
    fs::create_directories(dir / "sub");
    const std::string before = writeRigConfig(RigConfig{});
    for (const fs::path& target : {in, dir / "sub" / ".." / "rig.json"}) {
        const CommandRun r =
            run(plus(runs(dir, 3.0), {"--config", in.string(), "--write-rig", target.string()}));
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find("would overwrite the input"), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty());
    }
    // A trajectory file is an input too.
    const std::vector<std::string> args = runs(dir, 3.0);
    const std::string first = args[1].substr(args[1].find(':') + 1);
    const CommandRun r = run(plus(args, {"--write-rig", first}));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("would overwrite the input"), std::string::npos) << r.err;
    std::ifstream f(in);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(f), {}), before);
}

TEST(AlignBevelCommand, BadInputIsStatusTwoWithTheReason) {
    const fs::path dir = scratch("bad");
    CommandRun r = run(runs(dir, 3.0, {-10, 10}));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("2 pure insertion(s), expected at least 3"), std::string::npos) << r.err;
    r = run(runs(dir, 3.0, {-3, 0, 3}));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("the roll offsets span 6 deg, expected at least 10 deg"),
              std::string::npos)
        << r.err;
    r = run({"--run", "ten:" + (dir / "run1.csv").string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("expected OFFSET_DEG:FILE.csv"), std::string::npos) << r.err;
    r = run({"--run", "0:" + (dir / "absent.csv").string(), "--run", "10:x", "--run", "20:y"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("absent.csv"), std::string::npos) << r.err;
    r = run({});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("expected either --run"), std::string::npos) << r.err;
    r = run(plus(runs(dir, 3.0), {"--simulate", "x.json"}));
    EXPECT_EQ(r.status, 2);
    r = run(plus(runs(dir, 3.0), {"--offsets", "-10,0,10"}));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("option --offsets is for --simulate"), std::string::npos) << r.err;
    r = run({"--simulate", NEEDLESTEER_SOURCE_DIR "/resources/scenarios/paper-single-arc.json",
             "--offsets", "-20,zero,20"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("'zero' is not a finite number"), std::string::npos) << r.err;
}

TEST(AlignBevelCommand, AMountingFarOffIsRefusedWithStatusOneAndNothingWritten) {
    const fs::path dir = scratch("mounted");
    const CommandRun r = run(plus(runs(dir, 60.0), {"--write-rig", (dir / "out.json").string()}));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("the needle is mounted wrong"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.json"));
}

TEST(AlignBevelCommand, OnTheSimulatedRigTheStoredRollPutsTheNeedleBackInThePlane) {
    // paper-single-arc with its bevel 5 deg off: found through the simulated camera and the
    // tracker within 1 deg, and the rig configured with the result inserts in the plane.
    const fs::path dir = scratch("simulate");
    json scenario;
    std::ifstream(NEEDLESTEER_SOURCE_DIR "/resources/scenarios/paper-single-arc.json") >> scenario;
    scenario["simulation"]["tissue"]["misalignment"]["bevel_deg"] = 5.0;
    const fs::path file = dir / "misaligned.json";
    std::ofstream(file) << scenario.dump(2);
    const fs::path rig = dir / "rig.json";
    const CommandRun r = run({"--simulate", file.string(), "--offsets", "-20,0,20", "--depth", "80",
                              "--write-rig", rig.string(), "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["true_misalignment_deg"].get<double>(), 5.0);
    EXPECT_NEAR(j["misalignment_deg"].get<double>(), 5.0, 1.0);
    ASSERT_EQ(j["insertions"].size(), 3U);

    // A pure insertion on the rig (every tissue effect but the curvature noise), before and
    // after storing the roll.
    Scenario s = loadScenarioFile(file.string());
    s.simulation->distributions.clear();
    s.simulation->curvature_noise = 0.0;
    const auto outOfPlane = [&](const RigConfig& config) {
        const SteeringConfig steering = steeringConfigFor(SimulatedRig(s), s, config);
        testing_support::RigHarness h(s, {}, nullptr, &steering);
        h.keep_samples = false;
        h.start(testing_support::makeSchedule({{0.0, 80.0, 0.0, 1}}));
        h.runToCompletion(200.0);
        return std::abs(h.rig.truth().out_of_plane_mm);
    };
    const double before = outOfPlane(RigConfig{});
    const double after = outOfPlane(loadRigConfigFile(rig.string()));
    std::printf("out of plane after 80 mm: %.3f mm misaligned, %.3f mm aligned\n", before, after);
    EXPECT_GT(before, 0.8);
    EXPECT_LT(after, before / 5.0);
}

}  // namespace
}  // namespace needlesteer
