// Planner validity on randomized workspaces: every returned path passes the independent
// validator, and every failure has the reason the test computes on its own.
#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/clearance.h"
#include "core/planning/arc_rrt_planner.h"
#include "core/planning/path_validator.h"
#include "core/planning/random_source.h"
#include "planning_test_support.h"

namespace needlesteer {
namespace {

// A star-shaped polygon around `centre`: vertices at increasing angles, so it is simple.
Polygon randomPolygon(RandomSource& rng, const Eigen::Vector2d& centre, double size) {
    const int n = 3 + static_cast<int>(rng.uniform01() * 5);
    Polygon p;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * kPi * (i + 0.8 * rng.uniform01()) / n;
        const double r = size * rng.uniform(0.3, 1.0);
        p.vertices.push_back(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    return p;
}

PlanningProblem randomProblem(std::uint64_t seed) {
    RandomSource rng(seed * 7919 + 1);
    PlanningProblem p;
    const double w = rng.uniform(80, 160);
    const double h = rng.uniform(100, 200);
    p.workspace = Workspace::rect(0, 0, w, h);
    p.safety_margin_mm = rng.uniform(0.0, 2.0);
    p.kappa_max_per_mm = rng.uniform(0.004, 0.02);
    p.start.position = {rng.uniform(0.2 * w, 0.8 * w), rng.uniform(3.0, 8.0)};
    p.start.angle_rad = degToRad(rng.uniform(70, 110));
    p.target.position = {rng.uniform(0.1 * w, 0.9 * w), rng.uniform(0.55 * h, 0.9 * h)};
    p.target.radius_mm = rng.uniform(0.5, 2.0);
    p.max_depth_mm = 1.6 * (p.target.position - p.start.position).norm() + 40.0;
    const int obstacles = 1 + static_cast<int>(rng.uniform01() * 6);
    for (int i = 0; i < obstacles; ++i) {
        const Eigen::Vector2d c(rng.uniform(0.0, w), rng.uniform(0.15 * h, 0.95 * h));
        const double size = rng.uniform(3.0, 14.0);
        if (rng.uniform01() < 0.5) {
            p.obstacles.push_back({"c" + std::to_string(i), Circle{c, size}});
        } else {
            p.obstacles.push_back({"p" + std::to_string(i), randomPolygon(rng, c, size)});
        }
    }
    p.settings.seed = seed;
    p.settings.goal_bias = 0.1;
    return p;
}

// What the test expects a failure to be, from its own checks of start and target.
PlanFailure expectedFailure(const PlanningProblem& p) {
    const double m = p.safety_margin_mm;
    auto blocked = [&](const Eigen::Vector2d& q) {
        for (const Obstacle& o : p.obstacles) {
            if (clearance(q, o) < m) {
                return true;
            }
        }
        return false;
    };
    if (blocked(p.start.position)) {
        return PlanFailure::entry_in_obstacle;
    }
    if (borderClearance(p.target.position, p.workspace) < m) {
        return PlanFailure::target_outside_workspace;
    }
    if (blocked(p.target.position)) {
        return PlanFailure::target_in_obstacle;
    }
    return PlanFailure::iteration_limit;  // a search that ran out
}

TEST(RandomizedPlanning, EveryPathPassesTheValidatorAndEveryFailureHasTheRightReason) {
    int successes = 0;
    int blocked_ends = 0;
    const int kCases = 400;
    for (std::uint64_t seed = 1; seed <= kCases; ++seed) {
        const PlanningProblem p = randomProblem(seed);
        const PlanResult r = ArcRrtPlanner().solve(p, TerminationCondition::iterationsOnly(2000));
        if (r.success) {
            ++successes;
            const PathValidation v = validatePath(p, r.plan, p.safety_margin_mm);
            ASSERT_TRUE(v.valid) << "seed " << seed << ": " << v.problems.front();
            EXPECT_LT(v.end_distance_to_target_mm, 1e-6) << "seed " << seed;
            EXPECT_GE(r.min_clearance_mm, p.safety_margin_mm) << "seed " << seed;
            EXPECT_GE(v.min_clearance_mm + 1e-9, r.min_clearance_mm) << "seed " << seed;
            continue;
        }
        const PlanFailure expected = expectedFailure(p);
        EXPECT_EQ(toString(r.reason), std::string(toString(expected)))
            << "seed " << seed << ": " << r.message;
        blocked_ends += expected != PlanFailure::iteration_limit ? 1 : 0;
    }
    // Not vacuous: most random problems are solved, and some are rejected up front.
    EXPECT_GT(successes, kCases / 2);
    EXPECT_GT(blocked_ends, 5);
}

TEST(RandomizedPlanning, WalledOffTargetsAlwaysFailWithoutAPath) {
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
        PlanningProblem p = randomProblem(seed);
        p.obstacles.clear();
        const double w = p.workspace.polygon.vertices[2].x();
        const double y = 0.5 * (p.start.position.y() + p.target.position.y());
        p.obstacles.push_back(
            {"wall", Polygon{{{-1, y}, {w + 1, y}, {w + 1, y + 3}, {-1, y + 3}}}});
        const PlanResult r = ArcRrtPlanner().solve(p, TerminationCondition::iterationsOnly(500));
        EXPECT_FALSE(r.success) << "seed " << seed;
        EXPECT_EQ(r.reason, PlanFailure::iteration_limit) << "seed " << seed;
    }
}

}  // namespace
}  // namespace needlesteer
