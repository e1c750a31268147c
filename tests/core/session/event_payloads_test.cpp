#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/angles.h"
#include "core/session/event_payloads.h"

namespace needlesteer {
namespace {

TEST(EventKinds, NamesRoundTripAndUnknownNamesAreKept) {
    for (int k = 0; k < static_cast<int>(EventKind::Unknown); ++k) {
        const auto kind = static_cast<EventKind>(k);
        EXPECT_EQ(eventKindFromName(eventKindName(kind)), kind) << eventKindName(kind);
    }
    EXPECT_EQ(eventKindFromName("teleport"), EventKind::Unknown);
    EXPECT_STREQ(eventKindName(EventKind::TipUpdate), "tip_update");
}

TEST(PlanPolyline, AQuarterCircleEndsWhereGeometrySays) {
    // Leaving (0, 0) along +x with kappa = 0.01 /mm (radius 100 mm, turning towards +y):
    // a quarter turn of length 50 pi ends at (100, 100) heading +y.
    RecordedPlan plan;
    plan.arcs.push_back({Configuration{{0.0, 0.0}, 0.0}, 0.01, 50.0 * kPi});
    const auto points = planPolyline(plan, 1.0);
    ASSERT_GE(points.size(), 157U);
    EXPECT_NEAR(points.back().x(), 100.0, 1e-9);
    EXPECT_NEAR(points.back().y(), 100.0, 1e-9);
    // Every point is 100 mm from the centre (0, 100).
    for (const auto& p : points) {
        EXPECT_NEAR((p - Eigen::Vector2d(0.0, 100.0)).norm(), 100.0, 1e-9);
    }
}

TEST(PlanPolyline, StraightArcsAndConsecutiveArcsJoinWithoutDuplicates) {
    RecordedPlan plan;
    plan.arcs.push_back({Configuration{{40.0, 5.0}, kPi / 2}, 0.0, 10.0});
    plan.arcs.push_back({Configuration{{40.0, 15.0}, kPi / 2}, 0.0, 5.0});
    const auto points = planPolyline(plan, 2.5);
    ASSERT_EQ(points.size(), 7U);  // 0, 2.5, .., 10 then 12.5, 15
    EXPECT_NEAR(points[4].y(), 15.0, 1e-12);
    EXPECT_NEAR(points.back().y(), 20.0, 1e-12);
    EXPECT_NEAR(points.back().x(), 40.0, 1e-12);
}

TEST(PlanPayload, APlannerPlanIsRecordedArcByArcAndDrawsThroughItsEnd) {
    Plan plan;
    plan.id = 42;
    plan.start = Configuration{{40.0, 5.0}, kPi / 2};
    Arc first{plan.start, 0.004, 60.0};
    Arc second{first.end(), -0.006, 45.0};
    plan.arcs = {first, second};
    DutyCycleSchedule schedule;
    schedule.plan_id = 42;
    schedule.count = 1;
    schedule.segments[0] = {0.0, 105.0, 0.3, 1};
    const RecordedPlan recorded = recordedPlan(plan, schedule, "initial", 8.0);
    EXPECT_EQ(recorded.plan_id, 42U);
    ASSERT_EQ(recorded.arcs.size(), 2U);
    EXPECT_DOUBLE_EQ(recorded.arcs[1].kappa_per_mm, -0.006);
    EXPECT_DOUBLE_EQ(recorded.arcs[1].start.position.y(), first.end().position.y());
    // The recorded polyline (closed-form circle) ends where the planner's own arc
    // geometry (chord form) says the plan ends.
    const auto points = planPolyline(recorded, 0.5);
    EXPECT_NEAR(points.back().x(), plan.end().position.x(), 1e-9);
    EXPECT_NEAR(points.back().y(), plan.end().position.y(), 1e-9);
    const auto round_trip = parsePlanPayload(planEvent(1.0, recorded, false).payload_json);
    ASSERT_TRUE(round_trip.has_value());
    EXPECT_DOUBLE_EQ(round_trip->arcs[0].length_mm, 60.0);
    EXPECT_DOUBLE_EQ(round_trip->planning_time_ms, 8.0);
    EXPECT_EQ(round_trip->schedule.plan_id, 42U);
}

TEST(PlanPayload, MalformedPayloadsAreNotPlans) {
    EXPECT_FALSE(parsePlanPayload("").has_value());
    EXPECT_FALSE(parsePlanPayload("{not json").has_value());
    EXPECT_FALSE(parsePlanPayload(R"({"arcs": [{"start": 3}]})").has_value());
    EXPECT_FALSE(parsePlanPayload(R"([1, 2])").has_value());
    EXPECT_FALSE(parseTipUpdatePayload(R"({"position": "here"})").has_value());
}

// Found by reading what fuzz/session_event_fuzz.cpp exercises: numbers no int or unsigned
// holds were undefined conversions. Now a bad id reads as none and only a direction's sign
// counts.
TEST(PlanPayload, OutOfRangeNumbersAreReadSafely) {
    const auto a = parsePlanPayload(R"({"arcs":[],"plan_id":-1.5,"schedule":{"plan_id":1e300,
        "segments":[{"from_depth_mm":0,"to_depth_mm":1,"duty_cycle":0.5,"direction":-1e300}]}})");
    ASSERT_TRUE(a.has_value());
    EXPECT_EQ(a->plan_id, 0U);
    EXPECT_EQ(a->schedule.plan_id, 0U);
    ASSERT_EQ(a->schedule.count, 1);
    EXPECT_EQ(a->schedule.segments[0].direction, -1);
    EXPECT_FALSE(parsePlanPayload(R"({"arcs":[],"schedule":{"segments":[{"from_depth_mm":0,
        "to_depth_mm":1,"duty_cycle":0.5,"direction":"left"}]}})")
                     .has_value());
}

TEST(PlanPayload, AScheduleLongerThanTheCapacityIsCutNotOverrun) {
    std::string segments;
    for (int i = 0; i < 100; ++i) {
        segments += (i ? "," : "") + std::string(R"({"from_depth_mm":)") + std::to_string(i) +
                    R"(,"to_depth_mm":)" + std::to_string(i + 1) + R"(,"duty_cycle":0.5})";
    }
    const auto plan =
        parsePlanPayload(R"({"arcs": [], "schedule": {"segments": [)" + segments + "]}}");
    ASSERT_TRUE(plan.has_value());
    EXPECT_EQ(plan->schedule.count, DutyCycleSchedule::kCapacity);
}

std::string scenarioText(const std::string& name) {
    std::ifstream in(std::string(NEEDLESTEER_SOURCE_DIR) + "/resources/scenarios/" + name);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(RecordedScene, ReadsTheScenarioAndFollowsChanges) {
    RecordedScene scene = sceneFromScenarioJson(scenarioText("paper-single-arc.json"));
    ASSERT_TRUE(scene.valid);
    EXPECT_DOUBLE_EQ(scene.entry.position.x(), 40.0);
    EXPECT_NEAR(scene.entry.angle_rad, kPi / 2, 1e-12);
    EXPECT_DOUBLE_EQ(scene.target.position.y(), 125.0);
    ASSERT_EQ(scene.workspace.polygon.vertices.size(), 4U);
    EXPECT_DOUBLE_EQ(scene.workspace.polygon.vertices[2].x(), 100.0);
    EXPECT_TRUE(scene.obstacles.empty());

    Obstacle wall{"wall", Polygon{{{10, 50}, {30, 50}, {30, 60}}}};
    Obstacle disc{"disc", Circle{{50, 70}, 4.0}};
    applySceneEvent(scene,
                    workspaceChangeEvent(1.0, Workspace::rect(0, 0, 90, 140), {wall, disc}, 2.0));
    ASSERT_EQ(scene.obstacles.size(), 2U);
    EXPECT_EQ(scene.obstacles[1].id, "disc");
    EXPECT_DOUBLE_EQ(std::get<Circle>(scene.obstacles[1].shape).radius, 4.0);
    EXPECT_EQ(std::get<Polygon>(scene.obstacles[0].shape).vertices.size(), 3U);
    EXPECT_DOUBLE_EQ(scene.safety_margin_mm, 2.0);
    EXPECT_DOUBLE_EQ(scene.workspace.polygon.vertices[2].x(), 90.0);

    applySceneEvent(scene, targetChangeEvent(2.0, Target{{70.0, 110.0}, 2.0}));
    EXPECT_DOUBLE_EQ(scene.target.position.x(), 70.0);
    EXPECT_DOUBLE_EQ(scene.target.radius_mm, 2.0);

    // A malformed change is ignored, the scene stays as it was.
    applySceneEvent(scene, SessionEvent{3.0, EventKind::TargetChange, "{\"target\": 5}"});
    EXPECT_DOUBLE_EQ(scene.target.position.x(), 70.0);
}

TEST(RecordedScene, ObstaclesOfTheExampleScenariosAreRead) {
    const RecordedScene scene = sceneFromScenarioJson(scenarioText("obstacle-detour.json"));
    ASSERT_TRUE(scene.valid);
    EXPECT_FALSE(scene.obstacles.empty());
    EXPECT_FALSE(sceneFromScenarioJson("not a scenario").valid);
}

TEST(BeforeStart, AKeptEventMovesToTimeZeroAndSaysHowLongBefore) {
    const SessionEvent kept = beforeStart(logEvent(7.5, "info", "Opened x"), 4.25);
    EXPECT_EQ(kept.t_s, 0.0);
    EXPECT_EQ(kept.kind, EventKind::Log);
    EXPECT_EQ(kept.payload_json, R"({"before_start_s":4.25,"level":"info","message":"Opened x"})");
    // A payload that is not an object (a newer writer's, say) is kept untouched.
    const SessionEvent odd = beforeStart(SessionEvent{2.0, EventKind::Unknown, "[1,2]"}, 1.0);
    EXPECT_EQ(odd.t_s, 0.0);
    EXPECT_EQ(odd.payload_json, "[1,2]");
}

}  // namespace
}  // namespace needlesteer
