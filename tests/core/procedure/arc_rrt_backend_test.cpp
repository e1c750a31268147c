#include "core/procedure/arc_rrt_backend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/common/angles.h"

// The steering reserve of the procedure's planning: reserved arcs while they reach the
// target, the whole kappa_max only when they do not, and the duty cycling mapped with the
// whole kappa_max either way (docs/planner.md, "Steering reserve").
namespace needlesteer {
namespace {

constexpr double kKappaMax = 0.02;  // a 50 mm radius of curvature

Scenario openField() {
    Scenario s;
    s.name = "reserve-test";
    s.workspace = Workspace::rect(0.0, 0.0, 150.0, 150.0);
    s.entry.position = {100.0, 10.0};
    s.entry.angle_rad = degToRad(90.0);
    s.target.radius_mm = 1.0;
    s.needle.kappa_max_per_mm = kKappaMax;
    s.needle.max_depth_mm = 160.0;
    s.safety_margin_mm = 1.0;
    s.planner.max_iterations = 5000;
    return s;
}

PlanOutcome planWith(const Scenario& s, double reserve) {
    ArcRrtBackendOptions options;
    options.clock = PlanningClock::IterationsOnly;
    options.record_tree = false;
    options.steering_reserve = reserve;
    ArcRrtBackend backend(options);
    PlanRequest request;
    request.id = 1;
    request.scenario = s;
    request.tip = s.entry;
    const std::atomic<bool> cancel{false};
    return backend.plan(request, cancel);
}

double largestCurvature(const PlanOutcome& out) {
    double k = 0.0;
    for (const Arc& a : out.path) {
        k = std::max(k, std::abs(a.kappa));
    }
    return k;
}

double smallestCurvingDutyCycle(const PlanOutcome& out) {
    double dc = 1.0;
    for (int i = 0; i < out.schedule.count; ++i) {
        dc = std::min(dc, out.schedule.segments[i].duty_cycle);
    }
    return dc;
}

TEST(ArcRrtBackendReserve, AReachableTargetIsPlannedWithTheReserveInHand) {
    Scenario s = openField();
    s.target.position = {80.0, 110.0};  // a gentle left turn
    const PlanOutcome whole = planWith(s, 0.0);
    ASSERT_TRUE(whole.success) << whole.reason;
    // Turn early at kappa_max, then straight (docs/planner.md): duty cycle 0 on the turn.
    EXPECT_NEAR(largestCurvature(whole), kKappaMax, 1e-9);
    EXPECT_NEAR(smallestCurvingDutyCycle(whole), 0.0, 1e-9);

    const PlanOutcome reserved = planWith(s, 0.1);
    ASSERT_TRUE(reserved.success) << reserved.reason;
    EXPECT_TRUE(reserved.reaches_target);
    EXPECT_LE(largestCurvature(reserved), 0.9 * kKappaMax * (1.0 + 1e-9));
    EXPECT_GT(largestCurvature(reserved), 0.5 * kKappaMax);
    // Mapped with the whole kappa_max (2): the reserved turn leaves a duty cycle of 0.1.
    EXPECT_NEAR(smallestCurvingDutyCycle(reserved), 0.1, 1e-6);
}

TEST(ArcRrtBackendReserve, ATargetOnlyTheWholeCurvatureReachesIsStillPlanned) {
    Scenario s = openField();
    // 60 degrees round the 50 mm turning circle on the left, 0.5 mm outside it: within
    // kappa_max's reach, 2 mm beyond the 55.6 mm circle of 0.9 kappa_max.
    const Eigen::Vector2d centre{50.0, 10.0};
    s.target.position =
        centre + 50.5 * Eigen::Vector2d(std::cos(degToRad(60.0)), std::sin(degToRad(60.0)));
    const PlanOutcome reserved = planWith(s, 0.1);
    ASSERT_TRUE(reserved.success) << reserved.reason;
    EXPECT_TRUE(reserved.reaches_target) << reserved.reason;
    EXPECT_GT(largestCurvature(reserved), 0.9 * kKappaMax);
    EXPECT_LE(largestCurvature(reserved), kKappaMax * (1.0 + 1e-9));
    // Both searches ran: the reserved one's iterations are counted too.
    const PlanOutcome whole = planWith(s, 0.0);
    ASSERT_TRUE(whole.success) << whole.reason;
    EXPECT_GT(reserved.iterations, whole.iterations);
}

}  // namespace
}  // namespace needlesteer
