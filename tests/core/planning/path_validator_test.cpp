#include "core/planning/path_validator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planning_test_support.h"

namespace needlesteer {
namespace {

using testing_support::openProblem;
using testing_support::pose;

// Straight down from (40, 5) for 60 mm, then the arc through the target (60, 125).
Plan twoArcPlan(const PlanningProblem& p) {
    Plan plan;
    plan.start = p.start;
    const Arc first{p.start, 0.0, 60.0};
    plan.arcs.push_back(first);
    plan.arcs.push_back(*arcThrough(first.end(), p.target.position));
    return plan;
}

bool mentions(const PathValidation& v, const std::string& text) {
    for (const auto& line : v.problems) {
        if (line.find(text) != std::string::npos) {
            return true;
        }
    }
    return false;
}

TEST(PathValidator, AcceptsAValidPlanAndSamplesEveryTenthOfAMillimetre) {
    const PlanningProblem p = openProblem();
    const Plan plan = twoArcPlan(p);
    const PathValidation v = validatePath(p, plan, p.safety_margin_mm);
    EXPECT_TRUE(v.valid) << (v.problems.empty() ? "" : v.problems[0]);
    EXPECT_NEAR(v.min_clearance_mm, 5.0, 1e-9);  // the entry, 5 mm below the top border
    EXPECT_LT(v.end_distance_to_target_mm, 1e-9);
    EXPECT_NEAR(v.length_mm, plan.lengthMm(), 1e-12);
    // 600 steps on the 60 mm segment and ceil(L2 / 0.1) on the arc, both ends included.
    const int second = static_cast<int>(std::ceil(plan.arcs[1].length / 0.1));
    EXPECT_EQ(v.samples, 601 + second + 1);
}

TEST(PathValidator, DetectsADiscontinuity) {
    const PlanningProblem p = openProblem();
    Plan plan = twoArcPlan(p);
    plan.arcs[1].start.position.x() += 0.01;
    const PathValidation v = validatePath(p, plan, p.safety_margin_mm);
    EXPECT_FALSE(v.valid);
    EXPECT_TRUE(mentions(v, "arc 1: does not start where the previous arc ends"));
    plan = twoArcPlan(p);
    plan.arcs[1].start.angle_rad += 1e-3;
    EXPECT_FALSE(validatePath(p, plan, p.safety_margin_mm).valid);
}

TEST(PathValidator, DetectsACurvatureBeyondKappaMax) {
    PlanningProblem p = openProblem();
    const Plan plan = twoArcPlan(p);
    p.kappa_max_per_mm = 0.5 * std::abs(plan.arcs[1].kappa);
    const PathValidation v = validatePath(p, plan, p.safety_margin_mm);
    EXPECT_FALSE(v.valid);
    EXPECT_TRUE(mentions(v, "exceeds kappa_max"));
}

TEST(PathValidator, DetectsACollisionAndReportsTheClearance) {
    PlanningProblem p = openProblem();
    p.obstacles.push_back({"rib", Circle{{43, 40}, 2.5}});  // 3 mm right of the first segment
    const Plan plan = twoArcPlan(p);
    PathValidation v = validatePath(p, plan, 0.4);
    EXPECT_TRUE(v.valid);
    EXPECT_NEAR(v.min_clearance_mm, 0.5, 1e-9);  // 3 mm to the centre, minus the radius
    v = validatePath(p, plan, 1.0);              // the margin is the argument's, not the problem's
    EXPECT_FALSE(v.valid);
    EXPECT_TRUE(mentions(v, "arc 0: comes within 0.5 mm of obstacle \"rib\" at s = 35 mm"));
    p.obstacles[0] = {"rib", Circle{{41, 40}, 2.5}};  // now across the segment
    v = validatePath(p, plan, 0.0);
    EXPECT_FALSE(v.valid);
    EXPECT_NEAR(v.min_clearance_mm, -1.5, 1e-9);
}

TEST(PathValidator, DetectsLeavingTheWorkspace) {
    PlanningProblem p = openProblem();
    Plan plan;
    plan.start = p.start;
    plan.arcs.push_back(Arc{p.start, -0.0125, 150.0});  // curls out through the right border
    const PathValidation v = validatePath(p, plan, 0.0);
    EXPECT_FALSE(v.valid);
    EXPECT_TRUE(mentions(v, "the workspace border"));
    EXPECT_LT(v.min_clearance_mm, 0.0);
}

TEST(PathValidator, DetectsAnEndOutsideTheTargetAndATooLongPath) {
    PlanningProblem p = openProblem();
    Plan plan = twoArcPlan(p);
    plan.arcs[1].length *= 0.95;
    PathValidation v = validatePath(p, plan, p.safety_margin_mm);
    EXPECT_FALSE(v.valid);
    EXPECT_TRUE(mentions(v, "outside its radius"));
    plan = twoArcPlan(p);
    p.max_depth_mm = 100;
    v = validatePath(p, plan, p.safety_margin_mm);
    EXPECT_TRUE(mentions(v, "of insertion are left"));
}

TEST(PathValidator, DetectsAWrongStartAndAnEmptyPlan) {
    const PlanningProblem p = openProblem();
    Plan plan = twoArcPlan(p);
    plan.start = pose(41, 5, 90);
    EXPECT_TRUE(mentions(validatePath(p, plan, 1.0), "does not start at the problem's start"));
    EXPECT_TRUE(mentions(validatePath(p, Plan{}, 1.0), "no arcs"));
}

}  // namespace
}  // namespace needlesteer
