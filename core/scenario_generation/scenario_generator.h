#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/portable_random.h"
#include "core/scenario/scenario.h"

// Random, solvable scenarios for held-out evaluation (docs/scenario-format.md, "Generated
// scenarios"): a phantom-sized rectangular workspace, an entry on its border pointing
// roughly inward, a reachable target, a bevel-tip needle of the literature's steerability,
// circle and polygon obstacles some of which block the straight line to the target, and a
// `simulation` block of the tissue's truth. Every candidate is written, read back by the
// project's loader and planned by the project's planner; one without a plan is drawn again.
//
// Deterministic: scenario `index` of `seed` depends on (seed, index) alone, through its own
// stream (scenarioStreamSeed, core/common/portable_random.h), and the planner's verdict is bounded
// by iterations, not time.
namespace needlesteer {

// The seed of scenario `index`'s own stream: a function of (seed, index) alone, so that a
// scenario is the same whatever the count, the shard or the order it is generated in.
constexpr std::uint64_t scenarioStreamSeed(std::uint64_t seed, std::uint64_t index) {
    return splitMix64(splitMix64(seed) ^ splitMix64(index + 0x5CE7A710ull));
}

// The ranges every scenario is drawn from; the defaults are the documented ones.
struct GeneratorSettings {
    // Uniform in [min, max], drawn once per scenario (not per candidate).
    int min_obstacles = 0;
    int max_obstacles = 6;
    // Candidates per scenario before giving up on it (a GenerationError, never a hang).
    int max_attempts = 200;

    double workspace_min_mm = 80.0;  // each side, uniform
    double workspace_max_mm = 200.0;
    // The needle's radius of curvature 1 / kappa_max, log-uniform.
    double curvature_radius_min_mm = 50.0;
    double curvature_radius_max_mm = 250.0;
    double safety_margin_min_mm = 1.0;
    double safety_margin_max_mm = 3.0;
    // The entry's angle from the inward normal of its border, uniform in +-.
    double entry_angle_spread_deg = 20.0;
    // The entry lies this much inside the border, beyond the safety margin (uniform).
    double entry_inset_min_mm = 2.0;
    double entry_inset_max_mm = 5.0;
    // Shortest straight distance from the entry to the target.
    double min_target_distance_mm = 30.0;
    // Clearance of the target from the border, and of entry and target from every
    // obstacle, beyond the safety margin.
    double target_border_clearance_mm = 5.0;
    double obstacle_clearance_mm = 2.0;
    // max_depth_mm is this factor times the single free-space arc to the target, uniform.
    double depth_factor_min = 1.3;
    double depth_factor_max = 1.7;
    double circle_radius_min_mm = 3.0;
    double circle_radius_max_mm = 15.0;
    // Polygons: 3 to 6 vertices around an ellipse of this semi-major axis.
    double polygon_size_min_mm = 5.0;
    double polygon_size_max_mm = 20.0;
    // Probability that an obstacle is placed across the straight line entry -> target.
    double across_probability = 0.5;

    double planner_time_limit_s = 2.0;
    int planner_max_iterations = 20000;

    // The simulated tissue's truth: each scenario's mean ratio kappa_max_true / kappa_max
    // (uniform) and its curvature noise (uniform); each run's ratio normal about that mean,
    // its entry errors normal about zero, its camera latency uniform (laws of the file).
    double curvature_ratio_min = 0.8;
    double curvature_ratio_max = 1.1;
    double curvature_ratio_run_sd = 0.04;
    double entry_angle_error_sd_deg = 1.5;
    double entry_position_error_sd_mm = 0.5;
    double curvature_noise_min = 0.02;
    double curvature_noise_max = 0.08;
    double camera_latency_min_ms = 50.0;
    double camera_latency_max_ms = 150.0;
    // A candidate must also be solvable by the least-curving needle its tissue is likely to
    // give a run: kappa_max times min(1, mean ratio - reach_sd run sds). A target only a
    // needle curving as identified can reach is no test of a controller: a third of the
    // tissues curve less, and no feedback reaches what the needle cannot.
    double reach_sd = 2.0;
};

// The fraction of kappa_max a scenario must be solvable with: min(1, mean - reach_sd sd) of
// its `curvature_ratio` law (its central value when the ratio is not drawn per run), never
// below 0.05; 1 without a simulation block.
double reachRatio(const Scenario& scenario, double reach_sd);

// No solvable candidate within max_attempts, or settings no scenario can meet.
class GenerationError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct GeneratedScenario {
    Scenario scenario;  // as the loader reads `text` back
    std::string text;   // the file, as the project's scenario writer writes it
    std::uint64_t seed = 0;
    int index = 0;
    int attempts = 0;                // candidates drawn, the accepted one included
    int obstacles_across = 0;        // obstacles the straight segment entry -> target meets
    double planned_length_mm = 0.0;  // of the plan `needlesteer plan` finds for the file
    // The curvature, as a fraction of kappa_max, the scenario was also checked solvable with
    // (GeneratorSettings::reach_sd).
    double reach_ratio = 1.0;
    long planner_iterations = 0;
};

// "gen-7-0003": the scenario's name; its file is that name plus ".json".
std::string generatedScenarioName(std::uint64_t seed, int index);

// Scenario `index` (>= 0) of `seed`. Throws GenerationError (naming the index and the
// attempts) when no candidate of max_attempts is solvable, or when the settings are unusable.
GeneratedScenario generateScenario(const GeneratorSettings& settings, std::uint64_t seed,
                                   int index);

// Scenarios first_index .. first_index + count - 1, each handed to `accept` as soon as it is
// made (so that a caller writes it before the next is drawn).
void generateScenarios(const GeneratorSettings& settings, std::uint64_t seed, int first_index,
                       int count, const std::function<void(const GeneratedScenario&)>& accept);

// The indices of shard `shard` of `shards` (1 <= shard <= shards) among 0 .. count - 1: those
// with i mod shards = shard - 1. The shards 1 .. shards together are every index once; empty
// for arguments out of range.
std::vector<int> shardIndices(int count, int shard, int shards);

// Why `settings` cannot generate (a range upside down, counts out of bounds), or empty.
std::string settingsProblem(const GeneratorSettings& settings);

}  // namespace needlesteer
