#include <gtest/gtest.h>

#include <cstdio>

#include "core/common/angles.h"
#include "core/planning/adaptive_replanner.h"
#include "core/planning/arc_rrt_planner.h"
#include "core/planning/path_adjuster.h"
#include "core/planning/path_validator.h"
#include "core/planning/validity_checker.h"
#include "planning_test_support.h"

// What keeps a replan through a narrow passage from failing: the previous plan's points as a
// waypoint cache for the Arc-RRT, and a clearance to spare asked for before the bare margin
// (adaptive_replanner.h, arc_rrt_planner.h). The case is narrow-gap, 11 mm in, where a
// tracked run (seed 1) lost every replan for 40 mm and clipped the left bone.
namespace needlesteer {
namespace {

using testing_support::exampleProblem;
using testing_support::pose;

// narrow-gap with the tip where the needle was 11.2 mm in (as tracked), kappa_max as fitted.
PlanningProblem tipInTheApproachToTheGap() {
    PlanningProblem p = exampleProblem("narrow-gap");
    p.start = pose(45.62, 16.54, 84.63);
    p.start_depth_mm = 11.2;
    p.kappa_max_per_mm = 0.01257;
    return p;
}

int successes(const PlanningProblem& base, const ArcRrtOptions& options, int runs) {
    int found = 0;
    for (int seed = 1; seed <= runs; ++seed) {
        PlanningProblem p = base;
        p.settings.seed = static_cast<std::uint64_t>(seed);
        const PlanResult r =
            ArcRrtPlanner(options).solve(p, TerminationCondition::iterationsOnly(20000));
        if (r.success) {
            ++found;
            EXPECT_TRUE(validatePath(p, r.plan, p.safety_margin_mm).valid) << "seed " << seed;
        }
    }
    return found;
}

// Without the cache the gap is found by chance (measured: 0 of 20 searches of 20 000
// iterations, as in the simulated run); with the points of a plan threading it (planned from
// the entry) 4 of 20 find it. Not a cure: the replanner asks again at every trigger, and a
// fifth of the replans succeeding is what kept seed 1 off the bone.
TEST(ReplanInNarrowPassage, ThePreviousPlansPointsLeadTheSearchThroughTheGap) {
    const PlanningProblem from_entry = exampleProblem("narrow-gap");
    const PlanResult first =
        ArcRrtPlanner().solve(from_entry, TerminationCondition::iterationsOnly(200000));
    ASSERT_TRUE(first.success);
    const PlanningProblem now = tipInTheApproachToTheGap();

    const int without = successes(now, ArcRrtOptions{}, 20);
    ArcRrtOptions cached;
    cached.waypoint_cache = remainingWaypoints(first.plan, now.start_depth_mm, 2.0);
    const int with = successes(now, cached, 20);
    std::printf("narrow gap from 11.2 mm: %d of 20 found without the cache, %d with it\n", without,
                with);
    EXPECT_LE(without, 1);
    EXPECT_GE(with, 3);
}

// The waypoint cache only biases the samples: a search with it still plans a valid path
// where the cache is useless (points far from any path).
TEST(ReplanInNarrowPassage, AUselessCacheStillPlans) {
    ArcRrtOptions options;
    options.waypoint_cache = {{1.0, 1.0}, {139.0, 169.0}};
    const PlanningProblem p = exampleProblem("obstacle-detour");
    const PlanResult r =
        ArcRrtPlanner(options).solve(p, TerminationCondition::iterationsOnly(200000));
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_TRUE(validatePath(p, r.plan, p.safety_margin_mm).valid);
}

// A replan from the tip asks first for 1 mm of clearance more than the margin, then 0.5 mm,
// then the margin. Narrow-gap's right bone appearing at 5 mm forces an Arc-RRT replan; the
// gap leaves room for more than the 1 mm margin, and the replan takes it. Without the slack
// the same replan is planned at the margin.
TEST(ReplanInNarrowPassage, AReplanKeepsClearanceToSpareWhenThereIsRoom) {
    const PlanningProblem full = exampleProblem("narrow-gap");
    PlanningProblem without_bone = full;
    without_bone.obstacles.erase(without_bone.obstacles.begin() + 1);
    const TerminationCondition budget = TerminationCondition::iterationsOnly(100000);
    for (const double slack : {1.0, 0.0}) {
        AdaptiveReplanner replanner(ArcRrtOptions{}, slack);
        const ReplanResult first = replanner.plan(without_bone, budget);
        ASSERT_TRUE(first.reaches_target);
        PlanningProblem now = full;
        now.start = first.plan.at(5.0);
        now.start_depth_mm = 5.0;
        const ReplanResult r = replanner.update(now, budget);
        ASSERT_EQ(r.outcome, ReplanOutcome::replanned) << r.message;
        const StateValidityChecker plain(now.workspace, now.obstacles, 0.0);
        const double clearance = pathClearance(plain, r.plan.arcs);
        std::printf("slack %.1f mm: planned at margin %.2f mm, clearance %.2f mm\n", slack,
                    r.margin_mm, clearance);
        EXPECT_TRUE(validatePath(now, r.plan, r.margin_mm).valid);
        EXPECT_GE(clearance, r.margin_mm);
        if (slack > 0.0) {
            EXPECT_GE(r.margin_mm, 1.5);
        } else {
            EXPECT_DOUBLE_EQ(r.margin_mm, 1.0);
        }
    }
}

}  // namespace
}  // namespace needlesteer
