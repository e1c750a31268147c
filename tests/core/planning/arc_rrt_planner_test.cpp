#include "core/planning/arc_rrt_planner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "core/planning/path_validator.h"
#include "core/planning/validity_checker.h"
#include "planning_test_support.h"

namespace needlesteer {
namespace {

using testing_support::exampleProblem;
using testing_support::openProblem;
using testing_support::pose;

class ExamplePlans : public ::testing::TestWithParam<const char*> {};

TEST_P(ExamplePlans, SucceedAndPassTheIndependentValidator) {
    PlanningProblem problem = exampleProblem(GetParam());
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        problem.settings.seed = seed;
        const PlanResult r =
            ArcRrtPlanner().solve(problem, TerminationCondition::iterationsOnly(200000));
        ASSERT_TRUE(r.success) << GetParam() << " seed " << seed << ": " << r.message;
        const PathValidation v = validatePath(problem, r.plan, problem.safety_margin_mm);
        EXPECT_TRUE(v.valid) << GetParam() << " seed " << seed << ": "
                             << (v.problems.empty() ? "" : v.problems.front());
        // The path ends on the target's centre (the last arc is aimed at it).
        EXPECT_LT(v.end_distance_to_target_mm, 1e-6) << GetParam() << " seed " << seed;
        // Exact clearance: at least the margin, and no more than what sampling sees.
        EXPECT_GE(r.min_clearance_mm, problem.safety_margin_mm);
        EXPECT_LE(r.min_clearance_mm, v.min_clearance_mm + 1e-9);
        // Simplified, then the last arc split into turn and straight approach at most.
        EXPECT_LE(static_cast<int>(r.plan.arcs.size()), r.arcs_before_simplification + 1);
        EXPECT_LE(r.plan.lengthMm(), problem.max_depth_mm);
    }
}

INSTANTIATE_TEST_SUITE_P(Examples, ExamplePlans,
                         ::testing::Values("paper-single-arc", "obstacle-detour", "narrow-gap",
                                           "moving-target"));

TEST(ArcRrtPlanner, PaperSingleArcIsTheDirectArcComputedByHand) {
    PlanningProblem p = exampleProblem("paper-single-arc");
    p.settings.approach = PlanApproach::arc;  // the paper's single arc
    const PlanResult r = ArcRrtPlanner().solve(p);
    ASSERT_TRUE(r.success);
    ASSERT_EQ(r.plan.arcs.size(), 1U);
    EXPECT_EQ(r.iterations, 0);  // the direct arc from the entry is tried first
    // kappa = 2 sin(theta) / d = 2 * (-20) / 14800, length = 740 atan(1/6) (see arc_test).
    EXPECT_NEAR(r.plan.arcs[0].kappa, -1.0 / 370.0, 1e-15);
    EXPECT_NEAR(r.plan.arcs[0].length, 740.0 * std::atan(1.0 / 6.0), 1e-10);
    // No obstacle: the clearance is the border's, smallest at the entry, 5 mm below the top
    // border (the target is 25 mm above the bottom, the arc 40 mm or more from the sides).
    EXPECT_NEAR(r.min_clearance_mm, 5.0, 1e-9);
}

// The default approach: the same direct connection, as a turn at kappa_max = 1/250 then a
// straight segment tangent to the turning circle. In the entry's frame the target is 120 mm
// ahead and 20 mm to the right, the circle's centre 250 mm to the right: the target is
// (120, 230) from it, so the straight segment is sqrt(120^2 + 230^2 - 250^2) = sqrt(4800) long.
TEST(ArcRrtPlanner, PaperSingleArcTurnsEarlyAndApproachesStraight) {
    const PlanningProblem p = exampleProblem("paper-single-arc");
    const PlanResult r = ArcRrtPlanner().solve(p);
    ASSERT_TRUE(r.success);
    ASSERT_EQ(r.plan.arcs.size(), 2U);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_NEAR(r.plan.arcs[0].kappa, -0.004, 1e-15);
    EXPECT_EQ(r.plan.arcs[1].kappa, 0.0);
    EXPECT_NEAR(r.plan.arcs[1].length, std::sqrt(4800.0), 1e-9);
    // Tangent: the straight segment starts with the turn's end heading, and ends on the target.
    EXPECT_NEAR(r.plan.arcs[1].start.angle_rad, r.plan.arcs[0].end().angle_rad, 1e-12);
    EXPECT_LT((r.plan.end().position - p.target.position).norm(), 1e-9);
    // The turn of theta = L1 / 250 solves 250 (1 - cos theta) + sqrt(4800) sin theta = 20.
    const double theta = r.plan.arcs[0].length / 250.0;
    EXPECT_NEAR(250.0 * (1.0 - std::cos(theta)) + std::sqrt(4800.0) * std::sin(theta), 20.0, 1e-9);
    EXPECT_NEAR(r.plan.arcs[0].length, 52.636, 0.001);
    // No longer than the single arc (122.2 mm): turning early is also the shorter way here.
    EXPECT_LT(r.plan.lengthMm(), 740.0 * std::atan(1.0 / 6.0));
}

TEST(ArcRrtPlanner, SameSeedSamePathDifferentSeedDifferentTree) {
    PlanningProblem p = exampleProblem("narrow-gap");
    ArcRrtOptions options;
    options.record_tree = true;
    const ArcRrtPlanner planner(options);
    const auto budget = TerminationCondition::iterationsOnly(200000);
    const PlanResult a = planner.solve(p, budget);
    const PlanResult b = planner.solve(p, budget);
    ASSERT_TRUE(a.success);
    ASSERT_EQ(a.plan.arcs.size(), b.plan.arcs.size());
    for (std::size_t i = 0; i < a.plan.arcs.size(); ++i) {
        EXPECT_EQ(a.plan.arcs[i].kappa, b.plan.arcs[i].kappa);
        EXPECT_EQ(a.plan.arcs[i].length, b.plan.arcs[i].length);
    }
    EXPECT_EQ(a.iterations, b.iterations);
    p.settings.seed += 1;
    const PlanResult c = planner.solve(p, budget);
    ASSERT_TRUE(c.success);
    EXPECT_NE(a.iterations, c.iterations);
}

TEST(ArcRrtPlanner, RecordsAValidTreeWhenAsked) {
    ArcRrtOptions options;
    options.record_tree = true;
    const PlanningProblem p = exampleProblem("obstacle-detour");
    const PlanResult r =
        ArcRrtPlanner(options).solve(p, TerminationCondition::iterationsOnly(200000));
    ASSERT_TRUE(r.success);
    ASSERT_FALSE(r.tree.empty());
    const StateValidityChecker checker(p.workspace, p.obstacles, p.safety_margin_mm);
    const ArcMotionValidator validator(checker);
    for (const Arc& edge : r.tree) {
        EXPECT_LE(std::abs(edge.kappa), p.kappa_max_per_mm);
        EXPECT_TRUE(validator.checkMotion(edge));
    }
    EXPECT_TRUE(ArcRrtPlanner().solve(p).tree.empty());  // not recorded by default
}

PlanFailure reasonOf(const PlanningProblem& p) {
    const PlanResult r = ArcRrtPlanner().solve(p, TerminationCondition::iterationsOnly(3000));
    EXPECT_FALSE(r.success);
    EXPECT_TRUE(r.plan.arcs.empty());
    EXPECT_FALSE(r.message.empty());
    return r.reason;
}

TEST(ArcRrtPlannerFailures, TargetInObstacleOrWithinItsMargin) {
    PlanningProblem p = openProblem();
    p.obstacles.push_back({"cyst", Circle{{60, 120}, 8}});
    EXPECT_EQ(reasonOf(p), PlanFailure::target_in_obstacle);
    p.obstacles[0] = {"cyst", Circle{{60, 115}, 9.5}};  // target 0.5 mm outside, margin 1
    EXPECT_EQ(reasonOf(p), PlanFailure::target_in_obstacle);
}

TEST(ArcRrtPlannerFailures, EntryInObstacle) {
    const PlanningProblem p = PlanningProblem::fromScenario(loadScenarioFile(
        std::string(NEEDLESTEER_TEST_RESOURCES) + "/scenarios/entry-in-obstacle.json"));
    EXPECT_EQ(reasonOf(p), PlanFailure::entry_in_obstacle);
}

TEST(ArcRrtPlannerFailures, EntryOrTargetOutsideTheWorkspace) {
    PlanningProblem p = openProblem();
    p.start = pose(-3, 5, 90);
    EXPECT_EQ(reasonOf(p), PlanFailure::entry_outside_workspace);
    p.start = pose(40, 0.5, 90);  // inside, but within the 1 mm margin of the border
    EXPECT_EQ(reasonOf(p), PlanFailure::entry_outside_workspace);
    p = openProblem();
    p.target.position = {60, 160};
    EXPECT_EQ(reasonOf(p), PlanFailure::target_outside_workspace);
}

TEST(ArcRrtPlannerFailures, TargetBeyondTheDepthLeft) {
    PlanningProblem p = openProblem();
    p.max_depth_mm = 100;  // the target is 121.7 mm away
    EXPECT_EQ(reasonOf(p), PlanFailure::target_beyond_max_depth);
}

TEST(ArcRrtPlannerFailures, InvalidParameters) {
    PlanningProblem p = openProblem();
    p.kappa_max_per_mm = 0.0;
    EXPECT_EQ(reasonOf(p), PlanFailure::invalid_problem);
    p = openProblem();
    p.workspace.polygon.vertices = {{0, 0}, {100, 150}, {100, 0}, {0, 150}};  // bow tie
    EXPECT_EQ(reasonOf(p), PlanFailure::invalid_problem);
}

// A wall across the whole workspace: no path exists.
PlanningProblem walledOff() {
    PlanningProblem p = openProblem();
    p.obstacles.push_back({"wall", Polygon{{{0, 60}, {100, 60}, {100, 70}, {0, 70}}}});
    return p;
}

TEST(ArcRrtPlannerFailures, UnreachableTargetStopsAtTheIterationLimit) {
    const PlanResult r =
        ArcRrtPlanner().solve(walledOff(), TerminationCondition::iterationsOnly(2000));
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.reason, PlanFailure::iteration_limit);
    EXPECT_EQ(r.iterations, 2000);
}

TEST(ArcRrtPlannerFailures, UnreachableTargetStopsAtTheTimeLimit) {
    const PlanResult r = ArcRrtPlanner().solve(walledOff(), TerminationCondition(0.02, 1L << 40));
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.reason, PlanFailure::timeout);
    EXPECT_STREQ(toString(r.reason), "timeout");
}

TEST(ArcRrtPlannerFailures, CancelFlagStopsPlanning) {
    std::atomic<bool> cancel{true};
    const PlanResult r =
        ArcRrtPlanner().solve(walledOff(), TerminationCondition(10.0, 1L << 40, &cancel));
    EXPECT_EQ(r.reason, PlanFailure::cancelled);
    EXPECT_EQ(r.iterations, 0);
}

TEST(ArcRrtPlanner, NeedsAnSCurveAroundAnObstacleOnTheStraightLine) {
    // obstacle-detour: the direct arc from the entry crosses the vessel, so the planner
    // iterates and the path has at least two arcs, curving both ways.
    const PlanResult r = ArcRrtPlanner().solve(exampleProblem("obstacle-detour"));
    ASSERT_TRUE(r.success);
    EXPECT_GT(r.iterations, 0);
    ASSERT_GE(r.plan.arcs.size(), 2U);
    bool left = false;
    bool right = false;
    for (const Arc& a : r.plan.arcs) {
        left = left || a.kappa > 0.0;
        right = right || a.kappa < 0.0;
    }
    EXPECT_TRUE(left && right);
}

}  // namespace
}  // namespace needlesteer
