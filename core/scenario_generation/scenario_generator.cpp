#include "core/scenario_generation/scenario_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/planning/termination_condition.h"
#include "core/scenario/scenario_error.h"
#include "core/scenario/scenario_limits.h"
#include "core/scenario/scenario_loader.h"
#include "core/scenario/scenario_writer.h"
#include "core/scenario_generation/candidate_drawing.h"
#include "core/scenario_generation/solvability.h"

namespace needlesteer {
namespace {

// Obstacle counts the generator accepts: beyond this the candidates are rarely solvable and
// the bounded attempts would be spent for nothing.
constexpr int kMaxObstacles = 50;
constexpr int kMaxAttempts = 100000;
constexpr int kMaxPlannerIterations = static_cast<int>(scenario_limits::kMaxIterations);

std::string fixed(double v, int digits) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", digits, v);
    return text;
}

std::string describe(const GeneratedScenario& g) {
    const Scenario& s = g.scenario;
    const std::size_t n = s.obstacles.size();
    return "generated: seed " + std::to_string(g.seed) + ", index " + std::to_string(g.index) +
           ", attempt " + std::to_string(g.attempts) + ", " + std::to_string(n) +
           (n == 1 ? " obstacle, " : " obstacles, ") + std::to_string(g.obstacles_across) +
           " across the straight line, needle radius of curvature " +
           fixed(1.0 / s.needle.kappa_max_per_mm, 1) + " mm, planned path length " +
           fixed(g.planned_length_mm, 1) + " mm, solvable at " + fixed(g.reach_ratio, 2) +
           " kappa_max";
}

}  // namespace

std::string generatedScenarioName(std::uint64_t seed, int index) {
    char text[48];
    std::snprintf(text, sizeof text, "gen-%llu-%04d", static_cast<unsigned long long>(seed), index);
    return text;
}

std::string settingsProblem(const GeneratorSettings& g) {
    if (g.min_obstacles < 0 || g.max_obstacles > kMaxObstacles ||
        g.min_obstacles > g.max_obstacles) {
        return "obstacle counts: expected 0 <= min <= max <= " + std::to_string(kMaxObstacles) +
               ", got " + std::to_string(g.min_obstacles) + " to " +
               std::to_string(g.max_obstacles);
    }
    if (g.max_attempts < 1 || g.max_attempts > kMaxAttempts) {
        return "attempts: expected 1 to " + std::to_string(kMaxAttempts) + ", got " +
               std::to_string(g.max_attempts);
    }
    // Each range: its name, its ends, and the least its lower end may be.
    struct Range {
        const char* name;
        double lo, hi, least;
    };
    const Range ranges[] = {
        {"workspace side (mm)", g.workspace_min_mm, g.workspace_max_mm, 20.0},
        {"radius of curvature (mm)", g.curvature_radius_min_mm, g.curvature_radius_max_mm, 1.0},
        {"safety margin (mm)", g.safety_margin_min_mm, g.safety_margin_max_mm, 0.0},
        {"entry inset (mm)", g.entry_inset_min_mm, g.entry_inset_max_mm, 0.0},
        {"depth factor", g.depth_factor_min, g.depth_factor_max, 1.0},
        {"circle radius (mm)", g.circle_radius_min_mm, g.circle_radius_max_mm, 0.1},
        {"polygon size (mm)", g.polygon_size_min_mm, g.polygon_size_max_mm, 1.0},
        {"curvature ratio", g.curvature_ratio_min, g.curvature_ratio_max, 0.01},
        {"curvature noise", g.curvature_noise_min, g.curvature_noise_max, 0.0},
    };
    for (const Range& r : ranges) {
        if (!(r.lo >= r.least && r.lo <= r.hi && std::isfinite(r.hi))) {
            return std::string(r.name) + ": expected " + fixed(r.least, 1) +
                   " <= min <= max (finite), got " + std::to_string(r.lo) + " to " +
                   std::to_string(r.hi);
        }
    }
    if (!(g.reach_sd >= 0.0 && g.reach_sd <= 10.0)) {
        return "reach sd: expected 0 to 10 run standard deviations, got " +
               std::to_string(g.reach_sd);
    }
    if (!(g.entry_angle_spread_deg >= 0.0 && g.entry_angle_spread_deg < 90.0)) {
        return "entry angle spread: expected 0 to 90 degrees (exclusive), got " +
               std::to_string(g.entry_angle_spread_deg);
    }
    if (g.planner_max_iterations < 1 || g.planner_max_iterations > kMaxPlannerIterations) {
        return "planner iterations: expected 1 to " + std::to_string(kMaxPlannerIterations) +
               ", got " + std::to_string(g.planner_max_iterations);
    }
    if (!scenario_limits::kTimeLimitS.contains(g.planner_time_limit_s)) {
        return "planner time limit: " +
               outOfRange(g.planner_time_limit_s, scenario_limits::kTimeLimitS);
    }
    return {};
}

double reachRatio(const Scenario& scenario, double reach_sd) {
    if (!scenario.simulation || scenario.needle.kappa_max_per_mm <= 0.0) {
        return 1.0;
    }
    const SimulationTruth& truth = *scenario.simulation;
    double low = truth.kappa_max_true_per_mm / scenario.needle.kappa_max_per_mm;
    for (const KeyDistribution& k : truth.distributions) {
        if (k.key == "curvature_ratio") {
            const Distribution& d = k.distribution;
            low = d.law == Distribution::Law::Normal ? d.a - reach_sd * d.b : d.a;
        }
    }
    // Fewer than 5 % of kappa_max is a straight needle, not a bound worth planning with.
    return std::clamp(low, 0.05, 1.0);
}

std::vector<int> shardIndices(int count, int shard, int shards) {
    std::vector<int> indices;
    if (count < 0 || shards < 1 || shard < 1 || shard > shards) {
        return indices;
    }
    for (int i = shard - 1; i < count; i += shards) {
        indices.push_back(i);
    }
    return indices;
}

GeneratedScenario generateScenario(const GeneratorSettings& settings, std::uint64_t seed,
                                   int index) {
    if (const std::string problem = settingsProblem(settings); !problem.empty()) {
        throw GenerationError("scenario generator: " + problem);
    }
    if (index < 0) {
        throw GenerationError("scenario generator: index " + std::to_string(index) +
                              "; expected an index >= 0");
    }
    const std::string name = generatedScenarioName(seed, index);
    PortableRandom random(scenarioStreamSeed(seed, static_cast<std::uint64_t>(index)));
    // The count is the scenario's, drawn once: only the geometry is drawn again, so that the
    // planner's verdict does not bias the counts towards the easy ones.
    const auto obstacles =
        static_cast<int>(random.integer(settings.min_obstacles, settings.max_obstacles));
    std::string last_reason = "no candidate drawn";
    for (int attempt = 1; attempt <= settings.max_attempts; ++attempt) {
        std::optional<Scenario> candidate = drawCandidate(settings, obstacles, random);
        if (!candidate) {
            last_reason = "target or obstacles could not be placed";
            continue;
        }
        GeneratedScenario g;
        g.seed = seed;
        g.index = index;
        g.attempts = attempt;
        candidate->name = name;
        // What the planner checks is what the loader reads back from the written file.
        Scenario unchecked;
        try {
            unchecked = parseScenario(writeScenario(*candidate), name);
        } catch (const ScenarioError& e) {
            // Every candidate is drawn inside the format's limits: a refusal is a bug here.
            throw GenerationError("scenario generator: the loader refused candidate " +
                                  std::to_string(attempt) + " of " + name + ": " + e.what());
        }
        const TerminationCondition bounded =
            TerminationCondition::iterationsOnly(unchecked.planner.max_iterations);
        // First with the least-curving needle the tissue is likely to give (the stricter
        // check, so the one that refuses most), then the file as `needlesteer plan` reads it.
        g.reach_ratio = reachRatio(unchecked, settings.reach_sd);
        if (g.reach_ratio < 1.0) {
            Scenario weakest = unchecked;
            weakest.needle.kappa_max_per_mm *= g.reach_ratio;
            const Solvability reach = checkSolvable(weakest, bounded);
            if (!reach.solvable) {
                last_reason = "not solvable at " + fixed(g.reach_ratio, 2) +
                              " kappa_max, the tissue's least curvature: " + reach.reason;
                continue;
            }
        }
        const Solvability verdict = checkSolvable(unchecked, bounded);
        if (!verdict.solvable) {
            last_reason = verdict.reason;
            continue;
        }
        g.scenario = unchecked;
        g.obstacles_across = obstaclesAcrossStraightLine(g.scenario);
        g.planned_length_mm = verdict.path_length_mm;
        g.planner_iterations = verdict.iterations;
        g.scenario.description = describe(g);
        g.text = writeScenario(g.scenario);
        g.scenario = parseScenario(g.text, name);
        return g;
    }
    throw GenerationError("scenario generator: seed " + std::to_string(seed) + ", index " +
                          std::to_string(index) + ": no solvable candidate in " +
                          std::to_string(settings.max_attempts) +
                          " attempts (the last: " + last_reason + ")");
}

void generateScenarios(const GeneratorSettings& settings, std::uint64_t seed, int first_index,
                       int count, const std::function<void(const GeneratedScenario&)>& accept) {
    for (int i = 0; i < count; ++i) {
        accept(generateScenario(settings, seed, first_index + i));
    }
}

}  // namespace needlesteer
