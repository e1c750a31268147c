// The generator's contract: deterministic per (seed, index), every scenario loads with the
// project's loader and plans with the project's planner, and the draws cover the documented
// ranges. Development seeds only (1 to 999): seeds from 1000 up are the held-out evaluation's.
#include "core/scenario_generation/scenario_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/common/angles.h"
#include "core/geometry/clearance.h"
#include "core/planning/termination_condition.h"
#include "core/scenario/scenario_loader.h"
#include "core/scenario/scenario_writer.h"
#include "core/scenario_generation/candidate_drawing.h"
#include "core/scenario_generation/solvability.h"

namespace needlesteer {
namespace {

// Settings whose candidates are cheap to plan (at most two obstacles), for the tests of the
// determinism contract: it does not depend on the ranges.
GeneratorSettings fewObstacles() {
    GeneratorSettings settings;
    settings.max_obstacles = 2;
    return settings;
}

// 40 scenarios of one development seed, generated once for the tests that look at a sample.
const std::vector<GeneratedScenario>& sample() {
    static const std::vector<GeneratedScenario> scenarios = [] {
        std::vector<GeneratedScenario> out;
        generateScenarios(GeneratorSettings{}, 11, 0, 40,
                          [&](const GeneratedScenario& g) { out.push_back(g); });
        return out;
    }();
    return scenarios;
}

TEST(ScenarioGenerator, StreamsDependOnSeedAndIndexAlone) {
    EXPECT_EQ(scenarioStreamSeed(7, 3), scenarioStreamSeed(7, 3));
    std::set<std::uint64_t> seeds;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        for (std::uint64_t index = 0; index < 20; ++index) {
            seeds.insert(scenarioStreamSeed(seed, index));
        }
    }
    EXPECT_EQ(seeds.size(), 400u);  // no two (seed, index) pairs share a stream
    // Neither order nor swapping matters the way a plain sum would make it.
    EXPECT_NE(scenarioStreamSeed(1, 2), scenarioStreamSeed(2, 1));
}

TEST(ScenarioGenerator, TheSameSeedAndIndexGiveTheSameBytes) {
    const GeneratorSettings settings;
    const GeneratedScenario a = generateScenario(settings, 7, 2);
    const GeneratedScenario b = generateScenario(settings, 7, 2);
    EXPECT_EQ(a.text, b.text);
    EXPECT_EQ(a.scenario, b.scenario);
    EXPECT_NE(generateScenario(settings, 8, 2).text, a.text);
    EXPECT_NE(generateScenario(settings, 7, 3).text, a.text);
}

TEST(ScenarioGenerator, AScenarioIsTheSameWhateverTheCountOrTheFirstIndex) {
    const GeneratorSettings settings = fewObstacles();
    std::vector<std::string> three;
    generateScenarios(settings, 5, 0, 3,
                      [&](const GeneratedScenario& g) { three.push_back(g.text); });
    std::vector<std::string> from_two;
    generateScenarios(settings, 5, 2, 1,
                      [&](const GeneratedScenario& g) { from_two.push_back(g.text); });
    ASSERT_EQ(three.size(), 3u);
    ASSERT_EQ(from_two.size(), 1u);
    EXPECT_EQ(three[2], from_two[0]);
    EXPECT_EQ(three[0], generateScenario(settings, 5, 0).text);
}

TEST(ScenarioGenerator, AScenarioIsTheSameWhateverTheOrderOfGeneration) {
    const GeneratorSettings settings = fewObstacles();
    std::vector<std::string> forward;
    generateScenarios(settings, 9, 0, 4,
                      [&](const GeneratedScenario& g) { forward.push_back(g.text); });
    ASSERT_EQ(forward.size(), 4u);
    for (int index = 3; index >= 0; --index) {  // backwards, one at a time
        EXPECT_EQ(generateScenario(settings, 9, index).text,
                  forward[static_cast<std::size_t>(index)])
            << "index " << index;
    }
}

TEST(ScenarioGenerator, TheShardsTogetherAreTheUnshardedSetFileForFile) {
    // 0..9 in three shards: {0, 3, 6, 9}, {1, 4, 7}, {2, 5, 8}.
    EXPECT_EQ(shardIndices(10, 1, 3), (std::vector<int>{0, 3, 6, 9}));
    EXPECT_EQ(shardIndices(10, 2, 3), (std::vector<int>{1, 4, 7}));
    EXPECT_EQ(shardIndices(10, 3, 3), (std::vector<int>{2, 5, 8}));
    EXPECT_EQ(shardIndices(10, 1, 1).size(), 10u);
    EXPECT_TRUE(shardIndices(2, 3, 3).empty());  // more shards than scenarios: an empty one
    EXPECT_TRUE(shardIndices(10, 0, 3).empty());
    EXPECT_TRUE(shardIndices(10, 4, 3).empty());

    const GeneratorSettings settings = fewObstacles();
    std::map<int, std::string> unsharded;
    generateScenarios(settings, 4, 0, 6,
                      [&](const GeneratedScenario& g) { unsharded[g.index] = g.text; });
    std::map<int, std::string> sharded;
    for (int shard = 1; shard <= 4; ++shard) {
        for (int index : shardIndices(6, shard, 4)) {
            ASSERT_EQ(sharded.count(index), 0u) << "index " << index << " in two shards";
            sharded[index] = generateScenario(settings, 4, index).text;
        }
    }
    EXPECT_EQ(sharded, unsharded);
}

TEST(ScenarioGenerator, DifferentSeedsGiveDifferentScenarios) {
    const GeneratorSettings settings = fewObstacles();
    std::set<std::string> texts;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const GeneratedScenario g = generateScenario(settings, seed, 0);
        // Not only the name: the body after the description differs too.
        texts.insert(g.text.substr(g.text.find("\"workspace\"")));
    }
    EXPECT_EQ(texts.size(), 5u);
}

TEST(ScenarioGenerator, EveryScenarioLoadsAndPlans) {
    for (const GeneratedScenario& g : sample()) {
        SCOPED_TRACE(g.scenario.name);
        const Scenario loaded = parseScenario(g.text, g.scenario.name + ".json");
        EXPECT_EQ(loaded, g.scenario);
        EXPECT_EQ(writeScenario(loaded), g.text);  // written by the project's writer
        EXPECT_EQ(loaded.name, generatedScenarioName(11, g.index));
        // Bounded by iterations, as the generator checks: the verdict and the path length
        // are the same on any machine, whatever its load.
        const Solvability s = checkSolvable(
            loaded, TerminationCondition::iterationsOnly(loaded.planner.max_iterations));
        EXPECT_TRUE(s.solvable) << s.reason;
        EXPECT_DOUBLE_EQ(s.path_length_mm, g.planned_length_mm);
        EXPECT_GE(g.attempts, 1);
        EXPECT_NE(loaded.description.find("generated: seed 11, index " + std::to_string(g.index)),
                  std::string::npos)
            << loaded.description;
    }
}

// A target only a needle curving as identified reaches is no test of a controller: each
// scenario also plans with the least-curving needle its tissue's law is likely to give a run.
TEST(ScenarioGenerator, EveryScenarioIsSolvableByTheLeastCurvingNeedleItsTissueGives) {
    const GeneratorSettings settings;
    int below_one = 0;
    for (const GeneratedScenario& g : sample()) {
        SCOPED_TRACE(g.scenario.name);
        const auto& law = g.scenario.simulation->distributions.at(0);
        ASSERT_EQ(law.key, "curvature_ratio");
        const double expected = std::min(1.0, law.distribution.a - 2.0 * law.distribution.b);
        EXPECT_DOUBLE_EQ(g.reach_ratio, expected);
        EXPECT_DOUBLE_EQ(reachRatio(g.scenario, settings.reach_sd), expected);
        below_one += g.reach_ratio < 1.0;
        Scenario weakest = g.scenario;
        weakest.needle.kappa_max_per_mm *= g.reach_ratio;
        const Solvability s = checkSolvable(
            weakest, TerminationCondition::iterationsOnly(weakest.planner.max_iterations));
        EXPECT_TRUE(s.solvable) << s.reason;
        EXPECT_NE(g.scenario.description.find("solvable at "), std::string::npos);
    }
    // Mean ratios are uniform in [0.8, 1.1] and the run sd is 0.04: all but those above 1.08.
    EXPECT_GE(below_one, 30);
}

// The check refuses what it should: a tissue curving at half the identified kappa_max needs
// far more candidates than one curving as identified, and with no spread the bound is the
// ratio itself.
TEST(ScenarioGenerator, ATissueThatCurvesLessRefusesMoreCandidates) {
    GeneratorSettings identified = fewObstacles();
    identified.curvature_ratio_min = 1.0;
    identified.curvature_ratio_max = 1.0;
    identified.curvature_ratio_run_sd = 0.0;
    GeneratorSettings half = identified;
    half.curvature_ratio_min = 0.5;
    half.curvature_ratio_max = 0.5;
    int attempts_identified = 0;
    int attempts_half = 0;
    for (int index = 0; index < 12; ++index) {
        const GeneratedScenario a = generateScenario(identified, 31, index);
        const GeneratedScenario b = generateScenario(half, 31, index);
        EXPECT_DOUBLE_EQ(a.reach_ratio, 1.0);
        EXPECT_DOUBLE_EQ(b.reach_ratio, 0.5);
        attempts_identified += a.attempts;
        attempts_half += b.attempts;
    }
    EXPECT_GT(attempts_half, attempts_identified + 6)
        << attempts_half << " against " << attempts_identified;
    GeneratorSettings bad;
    bad.reach_sd = -1.0;
    EXPECT_EQ(settingsProblem(bad),
              "reach sd: expected 0 to 10 run standard deviations, got "
              "-1.000000");
}

TEST(ScenarioGenerator, ObstacleCountsCoverTheRangeAndSomeBlockTheStraightLine) {
    int counts[7] = {0, 0, 0, 0, 0, 0, 0};
    int with_across = 0;
    int circles = 0;
    int polygons = 0;
    for (const GeneratedScenario& g : sample()) {
        const std::size_t n = g.scenario.obstacles.size();
        ASSERT_LE(n, 6u);
        ++counts[n];
        with_across += g.obstacles_across > 0 ? 1 : 0;
        EXPECT_EQ(g.obstacles_across, obstaclesAcrossStraightLine(g.scenario));
        for (const Obstacle& o : g.scenario.obstacles) {
            (std::holds_alternative<Circle>(o.shape) ? circles : polygons) += 1;
        }
    }
    // Counts are uniform on 0..6, drawn once per scenario before any candidate: over 40
    // scenarios each count appears (the chance of missing one is 1.4 %), none more than 14
    // times (expected 5.7), and a fair share has a detour to make.
    for (int n = 0; n <= 6; ++n) {
        EXPECT_GT(counts[n], 0) << "no scenario with " << n << " obstacles";
        EXPECT_LE(counts[n], 14) << n << " obstacles";
    }
    EXPECT_GE(with_across, 12);
    EXPECT_GT(circles, 15);
    EXPECT_GT(polygons, 15);
}

TEST(ScenarioGenerator, EntryAndTargetAreClearAndTheDrawsStayInTheirRanges) {
    const GeneratorSettings r;
    for (const GeneratedScenario& g : sample()) {
        SCOPED_TRACE(g.scenario.name);
        const Scenario& s = g.scenario;
        const auto& v = s.workspace.polygon.vertices;
        ASSERT_TRUE(s.workspace.is_rect);
        const double width = v[2].x() - v[0].x();
        const double height = v[2].y() - v[0].y();
        EXPECT_GE(width, r.workspace_min_mm);
        EXPECT_LE(width, r.workspace_max_mm);
        EXPECT_GE(height, r.workspace_min_mm);
        EXPECT_LE(height, r.workspace_max_mm);
        EXPECT_GE(s.safety_margin_mm, r.safety_margin_min_mm);
        EXPECT_LE(s.safety_margin_mm, r.safety_margin_max_mm);
        const double radius = 1.0 / s.needle.kappa_max_per_mm;
        // kappa is rounded to 1e-6 /mm, and 1/250 and 1/50 are on that grid: no rounding
        // takes the radius past either end.
        EXPECT_GE(radius, 50.0 - 1e-9);
        EXPECT_LE(radius, 250.0 + 1e-9);
        EXPECT_EQ(s.target.radius_mm, 1.0);
        EXPECT_GE((s.target.position - s.entry.position).norm(), r.min_target_distance_mm);
        EXPECT_GE(s.needle.max_depth_mm, g.planned_length_mm);
        // The entry lies inside the border it enters from, pointing inward within +-20 deg.
        const Eigen::Vector2d p = s.entry.position;
        const double to_border[4] = {p.y(), height - p.y(), p.x(), width - p.x()};
        const double normal_deg[4] = {90.0, -90.0, 0.0, 180.0};
        int side = 0;
        for (int k = 1; k < 4; ++k) {
            side = to_border[k] < to_border[side] ? k : side;
        }
        EXPECT_GE(to_border[side], s.safety_margin_mm + r.entry_inset_min_mm - 0.05);
        EXPECT_LE(to_border[side], s.safety_margin_mm + r.entry_inset_max_mm + 0.05);
        const double off_normal =
            std::abs(radToDeg(wrapAngle(s.entry.angle_rad - degToRad(normal_deg[side]))));
        EXPECT_LE(off_normal, r.entry_angle_spread_deg + 1e-9);
        // No obstacle covers the entry or the target, with the margin and some room.
        for (const Obstacle& o : s.obstacles) {
            EXPECT_GE(clearance(s.entry.position, o), s.safety_margin_mm + 1.0) << o.id;
            EXPECT_GE(clearance(s.target.position, o), s.safety_margin_mm + 1.0) << o.id;
        }
        ASSERT_TRUE(s.simulation.has_value());
        const double ratio = s.simulation->kappa_max_true_per_mm / s.needle.kappa_max_per_mm;
        EXPECT_GE(ratio, r.curvature_ratio_min - 1e-3);
        EXPECT_LE(ratio, r.curvature_ratio_max + 1e-3);
        EXPECT_GE(s.simulation->curvature_noise, r.curvature_noise_min);
        EXPECT_LE(s.simulation->curvature_noise, r.curvature_noise_max);
        // Each run draws its own curvature ratio, entry errors and camera latency.
        const auto& laws = s.simulation->distributions;
        ASSERT_EQ(laws.size(), 9u);
        EXPECT_EQ(laws[0].key, "curvature_ratio");
        EXPECT_DOUBLE_EQ(laws[0].distribution.a, ratio);
        EXPECT_EQ(laws[0].distribution.b, r.curvature_ratio_run_sd);
        EXPECT_EQ(laws[1].key, "initial_angle_error_deg");
        EXPECT_EQ(laws[1].distribution.b, r.entry_angle_error_sd_deg);
        EXPECT_EQ(laws[4].key, "camera.latency_ms");
        EXPECT_EQ(laws[4].distribution.a, r.camera_latency_min_ms);
        EXPECT_EQ(laws[4].distribution.b, r.camera_latency_max_ms);
        EXPECT_EQ(laws[8].key, "tissue.misalignment.bevel_deg");
    }
}

TEST(ScenarioGenerator, TheObstacleBoundsAreKept) {
    GeneratorSettings settings;
    settings.min_obstacles = 3;
    settings.max_obstacles = 3;
    for (int index = 0; index < 3; ++index) {
        EXPECT_EQ(generateScenario(settings, 21, index).scenario.obstacles.size(), 3u);
    }
    settings.min_obstacles = 0;
    settings.max_obstacles = 0;
    const GeneratedScenario none = generateScenario(settings, 21, 0);
    EXPECT_TRUE(none.scenario.obstacles.empty());
    EXPECT_EQ(none.obstacles_across, 0);
}

TEST(ScenarioGenerator, UnusableSettingsAndExhaustedAttemptsAreErrorsNamingTheIndex) {
    GeneratorSettings upside_down;
    upside_down.min_obstacles = 4;
    upside_down.max_obstacles = 2;
    EXPECT_EQ(settingsProblem(upside_down),
              "obstacle counts: expected 0 <= min <= max <= 50, got 4 to 2");
    EXPECT_THROW(generateScenario(upside_down, 1, 0), GenerationError);
    GeneratorSettings radii;
    radii.curvature_radius_min_mm = 300.0;  // above the 250 mm upper end
    EXPECT_NE(settingsProblem(radii).find("radius of curvature (mm): expected"), std::string::npos)
        << settingsProblem(radii);
    EXPECT_THROW(generateScenario(radii, 1, 0), GenerationError);
    GeneratorSettings no_attempts;
    no_attempts.max_attempts = 0;
    EXPECT_THROW(generateScenario(no_attempts, 1, 0), GenerationError);
    EXPECT_EQ(settingsProblem(GeneratorSettings{}), "");
    EXPECT_THROW(generateScenario(GeneratorSettings{}, 1, -1), GenerationError);

    // A needle that hardly bends (5 m radius) cannot go around six discs across the straight
    // line: every candidate is refused, and the error says which scenario after how many
    // attempts.
    GeneratorSettings hopeless;
    hopeless.min_obstacles = 6;
    hopeless.across_probability = 1.0;
    hopeless.curvature_radius_min_mm = 5000.0;
    hopeless.curvature_radius_max_mm = 5000.0;
    hopeless.circle_radius_min_mm = 10.0;
    hopeless.polygon_size_min_mm = 15.0;
    hopeless.max_attempts = 5;
    try {
        (void)generateScenario(hopeless, 3, 4);
        ADD_FAILURE() << "expected a GenerationError";
    } catch (const GenerationError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("seed 3, index 4: no solvable candidate in 5 attempts"),
                  std::string::npos)
            << what;
    }
}

}  // namespace
}  // namespace needlesteer
