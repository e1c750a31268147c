#include "core/planning/adaptive_replanner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/angles.h"
#include "core/planning/path_validator.h"
#include "core/planning/validity_checker.h"
#include "planning_test_support.h"

namespace needlesteer {
namespace {

using testing_support::exampleProblem;

const TerminationCondition kBudget = TerminationCondition::iterationsOnly(100000);

// The problem as it stands with the tip at `tip`, `depth` mm deep.
PlanningProblem fromTip(PlanningProblem p, const Configuration& tip, double depth) {
    p.start = tip;
    p.start_depth_mm = depth;
    return p;
}

Configuration displaced(const Configuration& q, double side_mm, double turn_rad) {
    Configuration out = q;
    out.position += side_mm * Eigen::Vector2d(-std::sin(q.angle_rad), std::cos(q.angle_rad));
    out.angle_rad += turn_rad;
    return out;
}

void expectValid(const PlanningProblem& p, const ReplanResult& r) {
    const PathValidation v = validatePath(p, r.plan, r.margin_mm);
    EXPECT_TRUE(v.valid) << toString(r.outcome) << ": "
                         << (v.problems.empty() ? "" : v.problems.front());
    EXPECT_LT(v.end_distance_to_target_mm, 1e-6);
}

TEST(AdaptiveReplanner, FirstPlanGetsAnId) {
    AdaptiveReplanner replanner;
    const PlanningProblem p = exampleProblem("obstacle-detour");
    const ReplanResult r = replanner.plan(p, kBudget);
    EXPECT_EQ(r.outcome, ReplanOutcome::planned);
    EXPECT_TRUE(r.reaches_target);
    EXPECT_EQ(r.plan.id, 1U);
    ASSERT_TRUE(replanner.currentPlan().has_value());
    EXPECT_EQ(replanner.currentPlan()->id, 1U);
    expectValid(p, r);
}

TEST(AdaptiveReplanner, TipOffsetIsAbsorbedByAdjustingTheRemainingArcs) {
    AdaptiveReplanner replanner;
    const PlanningProblem p = exampleProblem("obstacle-detour");
    const ReplanResult first = replanner.plan(p, kBudget);
    ASSERT_TRUE(first.reaches_target);
    const double depth = 0.4 * first.plan.lengthMm();
    const Configuration tip = displaced(first.plan.at(depth), 1.0, 0.02);
    const PlanningProblem now = fromTip(p, tip, depth);
    const ReplanResult r = replanner.update(now, kBudget);
    EXPECT_EQ(r.outcome, ReplanOutcome::adjusted);
    EXPECT_TRUE(r.reaches_target);
    EXPECT_EQ(r.plan.id, 2U);
    EXPECT_EQ(r.plan.start, tip);
    EXPECT_DOUBLE_EQ(r.plan.start_depth_mm, depth);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_LE(r.plan.arcs.size(), first.plan.arcs.size());
    expectValid(now, r);
    // Without the adjustment, the planned curvatures followed from the displaced tip would
    // miss the target by millimetres.
    Configuration q = tip;
    double s = 0.0;
    for (const Arc& a : first.plan.arcs) {
        const double ahead = std::min(a.length, s + a.length - depth);
        s += a.length;
        if (ahead > 0.0) {
            q = Arc{q, a.kappa, ahead}.end();
        }
    }
    EXPECT_GT((q.position - p.target.position).norm(), 1.0);
}

TEST(AdaptiveReplanner, FollowsAMovedTarget) {
    AdaptiveReplanner replanner;
    Scenario s = loadScenarioFile(std::string(NEEDLESTEER_SOURCE_DIR) +
                                  "/resources/scenarios/moving-target.json");
    PlanningProblem p = PlanningProblem::fromScenario(s);
    const ReplanResult first = replanner.plan(p, kBudget);
    ASSERT_TRUE(first.reaches_target);
    // At 50 mm the scenario moves the target 6 mm sideways and adds an obstacle.
    PlanningProblem now = fromTip(p, first.plan.at(50.0), 50.0);
    for (const ScenarioEvent& e : s.simulation->events) {
        ASSERT_TRUE(now.apply(e));
    }
    EXPECT_EQ(now.target.position, Eigen::Vector2d(76, 140));
    ASSERT_EQ(now.obstacles.size(), 2U);
    const ReplanResult r = replanner.update(now, kBudget);
    EXPECT_TRUE(r.reaches_target);
    EXPECT_NE(r.outcome, ReplanOutcome::kept_previous);
    expectValid(now, r);
    EXPECT_LT((r.plan.end().position - Eigen::Vector2d(76, 140)).norm(), 1e-6);
}

TEST(AdaptiveReplanner, AnObstacleAddedOnThePathForcesANewValidPath) {
    AdaptiveReplanner replanner;
    const PlanningProblem p = exampleProblem("moving-target");
    const ReplanResult first = replanner.plan(p, kBudget);
    ASSERT_TRUE(first.reaches_target);
    // A lesion appears right on the remaining path, 40 mm further down.
    const double depth = 30.0;
    PlanningProblem now = fromTip(p, first.plan.at(depth), depth);
    now.obstacles.push_back({"lesion", Circle{first.plan.at(depth + 40.0).position, 2.0}});
    const StateValidityChecker checker(now.workspace, now.obstacles, 0.0);
    ASSERT_LT(pathClearance(checker, first.plan.arcs), 0.0) << "the old plan now collides";
    const ReplanResult r = replanner.update(now, kBudget);
    EXPECT_TRUE(r.reaches_target);
    // The re-fit goes around the lesion (steering first, then back towards the target).
    EXPECT_EQ(r.outcome, ReplanOutcome::adjusted);
    expectValid(now, r);
    EXPECT_GT(pathClearance(checker, r.plan.arcs), now.safety_margin_mm);
}

TEST(AdaptiveReplanner, AnObstacleNoAdjustmentAvoidsIsReplannedFromTheTip) {
    // Planned while the right bone of narrow-gap was not there; it appears at 5 mm depth,
    // across the plan, and only the gap between the bones remains: no re-fit of the old arcs
    // threads it, the Arc-RRT from the tip does.
    const PlanningProblem full = exampleProblem("narrow-gap");
    PlanningProblem without = full;
    without.obstacles.erase(without.obstacles.begin() + 1);
    AdaptiveReplanner replanner;
    const ReplanResult first = replanner.plan(without, kBudget);
    ASSERT_TRUE(first.reaches_target);
    const PlanningProblem now = fromTip(full, first.plan.at(5.0), 5.0);
    const ReplanResult r = replanner.update(now, kBudget);
    EXPECT_EQ(r.outcome, ReplanOutcome::replanned);
    EXPECT_GT(r.iterations, 0);
    EXPECT_TRUE(r.reaches_target);
    expectValid(now, r);
}

TEST(AdaptiveReplanner, KeepsTheLastValidPlanWhenNothingIsFound) {
    AdaptiveReplanner replanner;
    const PlanningProblem p = exampleProblem("paper-single-arc");
    const ReplanResult first = replanner.plan(p, kBudget);
    ASSERT_TRUE(first.reaches_target);
    PlanningProblem now = fromTip(p, first.plan.at(20.0), 20.0);
    now.obstacles.push_back({"wall", Polygon{{{0, 80}, {100, 80}, {100, 90}, {0, 90}}}});
    const ReplanResult r = replanner.update(now, TerminationCondition::iterationsOnly(3000));
    EXPECT_EQ(r.outcome, ReplanOutcome::kept_previous);
    EXPECT_FALSE(r.reaches_target);
    EXPECT_FALSE(replanner.reachesTarget());
    EXPECT_EQ(r.reason, PlanFailure::iteration_limit);
    EXPECT_EQ(r.plan.id, first.plan.id);
    EXPECT_EQ(r.plan.arcs.size(), first.plan.arcs.size());
    EXPECT_NE(r.message.find("no longer reaches the target"), std::string::npos);
    // Once the wall is gone, the next update reaches the target again, under a new id.
    now.obstacles.pop_back();
    const ReplanResult again = replanner.update(now, kBudget);
    EXPECT_TRUE(again.reaches_target);
    EXPECT_GT(again.plan.id, first.plan.id);
}

// A tip that has fallen behind its plan so far that no arc within kappa_max reaches the
// target: the replanner steers as close as the needle can get, says so, and the arc is valid.
TEST(AdaptiveReplanner, AnOutOfReachTargetGetsTheClosestApproach) {
    AdaptiveReplanner replanner;
    const PlanningProblem p = exampleProblem("paper-single-arc");
    const ReplanResult first = replanner.plan(p, kBudget);
    ASSERT_TRUE(first.reaches_target);
    // 60 mm deep, heading 10 deg away from the side the target is on.
    const Configuration tip = displaced(first.plan.at(60.0), 3.0, degToRad(8.0));
    const PlanningProblem now = fromTip(p, tip, 60.0);
    const ReplanResult r = replanner.update(now, TerminationCondition::iterationsOnly(3000));
    ASSERT_EQ(r.outcome, ReplanOutcome::closest_approach) << r.message;
    EXPECT_FALSE(r.reaches_target);
    EXPECT_FALSE(replanner.reachesTarget());
    ASSERT_EQ(r.plan.arcs.size(), 1U);
    EXPECT_NEAR(std::abs(r.plan.arcs[0].kappa), p.kappa_max_per_mm, 1e-12);
    EXPECT_EQ(r.plan.start, tip);
    const double miss = (r.plan.end().position - p.target.position).norm();
    EXPECT_GT(miss, p.target.radius_mm);
    // It is the closest point of that arc: 1 mm on either side is farther.
    Arc arc = r.plan.arcs[0];
    EXPECT_LT(miss, (arc.pointAt(arc.length - 1.0).position - p.target.position).norm());
    EXPECT_LT(miss, (arc.pointAt(arc.length + 1.0).position - p.target.position).norm());
    EXPECT_NE(r.message.find("closest approach"), std::string::npos);
}

TEST(AdaptiveReplanner, TipInsideAnObstacleKeepsThePlanWithTheReason) {
    AdaptiveReplanner replanner;
    const PlanningProblem p = exampleProblem("paper-single-arc");
    const ReplanResult first = replanner.plan(p, kBudget);
    PlanningProblem now = fromTip(p, first.plan.at(40.0), 40.0);
    now.obstacles.push_back({"blob", Circle{now.start.position, 3.0}});
    const ReplanResult r = replanner.update(now, kBudget);
    EXPECT_EQ(r.outcome, ReplanOutcome::kept_previous);
    EXPECT_EQ(r.reason, PlanFailure::entry_in_obstacle);
    EXPECT_FALSE(r.reaches_target);
}

TEST(AdaptiveReplanner, TipAlreadyInsideTheMarginRelaxesItToTheTipsClearance) {
    AdaptiveReplanner replanner;
    const PlanningProblem p = exampleProblem("obstacle-detour");  // margin 2 mm
    const ReplanResult first = replanner.plan(p, kBudget);
    ASSERT_TRUE(first.reaches_target);
    // Put the tip 1.2 mm from the vessel (centre (60, 70), radius 12), heading down.
    Configuration tip = testing_support::pose(60 - 13.2, 70, 90);
    const double depth = 70.0;
    const PlanningProblem now = fromTip(p, tip, depth);
    const ReplanResult r = replanner.update(now, kBudget);
    ASSERT_TRUE(r.reaches_target) << r.message;
    EXPECT_NEAR(r.margin_mm, 1.2, 1e-5);
    EXPECT_LT(r.margin_mm, 1.2);
    expectValid(now, r);
    EXPECT_FALSE(validatePath(now, r.plan, p.safety_margin_mm).valid)
        << "the full margin cannot hold from this tip";
}

TEST(AdaptiveReplanner, UpdateWithoutAPlanPlans) {
    AdaptiveReplanner replanner;
    const ReplanResult r = replanner.update(exampleProblem("narrow-gap"), kBudget);
    EXPECT_EQ(r.outcome, ReplanOutcome::planned);
    EXPECT_TRUE(r.reaches_target);
}

}  // namespace
}  // namespace needlesteer
