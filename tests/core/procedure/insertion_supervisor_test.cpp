#include "core/procedure/insertion_supervisor.h"

#include <gtest/gtest.h>

#include "tests/core/procedure/supervisor_harness.h"

// The run of the insertion procedure: plan, start, stop, reset, the planner's answers, and
// the workspace changing under the needle.
namespace needlesteer {
namespace {

using testing_support::answer;
using testing_support::count;
using testing_support::failure;
using testing_support::first;
using testing_support::notified;
using testing_support::SupervisorHarness;
using Kind = OperatorCommand::Kind;

TEST(InsertionSupervisor, PlanAsksTheArcRrtFromTheEntryWithoutTheSimulatedTruth) {
    Scenario s = testing_support::supervisorScenario();
    SimulationTruth truth;
    truth.kappa_max_true_per_mm = 0.0035;
    s.simulation = truth;
    SupervisorHarness h({}, s);
    const SupervisorActions a = h.command(OperatorCommand::of(Kind::Plan));
    const auto* request = first<action::RequestPlan>(a);
    ASSERT_NE(request, nullptr);
    EXPECT_EQ(request->request.kind, PlanRequest::Kind::Initial);
    EXPECT_EQ(request->request.id, 1U);
    EXPECT_EQ(request->request.tip.position, Eigen::Vector2d(40.0, 5.0));
    EXPECT_FALSE(request->request.scenario.simulation.has_value());
    EXPECT_DOUBLE_EQ(request->request.scenario.needle.kappa_max_per_mm, 0.004);
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Planning);
}

TEST(InsertionSupervisor, AnInvalidScenarioIsRefusedWithTheLoadersWords) {
    Scenario s = testing_support::supervisorScenario();
    s.target.position = {200.0, 125.0};  // outside the 100 mm wide workspace
    SupervisorHarness h({}, s);
    const SupervisorActions a = h.command(OperatorCommand::of(Kind::Plan));
    EXPECT_EQ(first<action::RequestPlan>(a), nullptr);
    ASSERT_TRUE(notified(a, "scenario-invalid"));
    EXPECT_NE(first<action::Notify>(a)->what.find("target"), std::string::npos)
        << first<action::Notify>(a)->what;
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Editing);
    EXPECT_EQ(h.supervisor.planFailure(), "invalid_scenario");
}

TEST(InsertionSupervisor, AValidInitialPlanMakesStartPossibleAndAFailedOneDoesNot) {
    SupervisorHarness h;
    h.command(OperatorCommand::of(Kind::Plan));
    PlanOutcome misses = answer(1, PlanRequest::Kind::Initial, h.scenario.entry, 0.0, {{0, 60}});
    misses.reaches_target = false;
    SupervisorActions a = h.plans(misses);
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Editing);
    EXPECT_TRUE(notified(a, "plan-failed"));
    EXPECT_FALSE(h.supervisor.can(RunAction::Start));

    a = h.command(OperatorCommand::of(Kind::Plan));
    ASSERT_EQ(first<action::RequestPlan>(a)->request.id, 2U);
    a = h.plans(answer(2, PlanRequest::Kind::Initial, h.scenario.entry, 0.0, {{0, 120}}));
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Planned);
    EXPECT_EQ(count<action::PlanChanged>(a), 1);
    EXPECT_TRUE(h.supervisor.can(RunAction::Start));
}

TEST(InsertionSupervisor, AnAnswerToASupersededRequestIsDropped) {
    SupervisorHarness h;
    h.command(OperatorCommand::of(Kind::Plan));
    // The operator edits the scene: the request is cancelled; a new Plan asks again.
    SupervisorInputs edit;
    edit.edit = ScenarioEdit{h.scenario, ScenarioPart::Obstacles};
    const SupervisorActions cancelled = h.step(edit);
    EXPECT_EQ(count<action::CancelPlanning>(cancelled), 1);
    h.command(OperatorCommand::of(Kind::Plan));
    h.plans(answer(1, PlanRequest::Kind::Initial, h.scenario.entry, 0.0, {{0, 120}}));
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Planning);  // request 1 was superseded by 2
    h.plans(answer(2, PlanRequest::Kind::Initial, h.scenario.entry, 0.0, {{0, 120}}));
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Planned);
}

TEST(InsertionSupervisor, StartRecordsTheSessionOnlyOnceTheRigHasStarted) {
    SupervisorHarness h;
    h.command(OperatorCommand::of(Kind::Plan));
    h.plans(answer(1, PlanRequest::Kind::Initial, h.scenario.entry, 0.0, {{0, 120}}));
    const SupervisorActions a = h.command(OperatorCommand::of(Kind::Start));
    const auto* start = first<action::StartRig>(a);
    ASSERT_NE(start, nullptr);
    EXPECT_EQ(start->schedule.count, 1);
    EXPECT_DOUBLE_EQ(start->schedule.segments[0].duty_cycle, 1.0);
    EXPECT_EQ(first<action::BeginSession>(a), nullptr);
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Planned);

    SupervisorActions refused;
    h.supervisor.rigStarted(h.t, false, "the arm is not homed", refused);
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Planned);
    ASSERT_TRUE(notified(refused, "rig-start"));
    EXPECT_NE(first<action::Notify>(refused)->what.find("the arm is not homed"), std::string::npos);

    h.command(OperatorCommand::of(Kind::Start));
    SupervisorActions started;
    h.supervisor.rigStarted(h.t, true, "the test rig", started);
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Inserting);
    EXPECT_EQ(count<action::BeginSession>(started), 1);
    const auto* initial = first<action::RecordPlan>(started);
    ASSERT_NE(initial, nullptr);
    EXPECT_FALSE(initial->is_replan);
    EXPECT_EQ(initial->reason, "initial");
}

TEST(InsertionSupervisor, StopHoldsTheMotionInEveryPhaseAndStopsAnInsertion) {
    SupervisorHarness h;
    EXPECT_EQ(count<action::HoldMotion>(h.command(OperatorCommand::of(Kind::Stop))), 1);
    h.planAndStart();
    h.insertTo(10.0);
    const SupervisorActions a = h.command(OperatorCommand::of(Kind::Stop));
    EXPECT_EQ(count<action::HoldMotion>(a), 1);
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Stopped);
    const SupervisorActions resumed = h.command(OperatorCommand::of(Kind::Resume));
    EXPECT_EQ(count<action::ResumeInsertion>(resumed), 1);
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Inserting);
}

TEST(InsertionSupervisor, TheEndOfTheScheduleEndsTheInsertionWithTheBelievedError) {
    SupervisorHarness h;
    h.planAndStart();
    h.insertTo(119.5);
    h.rig.insertion_done = true;
    const SupervisorActions a = h.insertTo(120.0);
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Done);
    const auto* end = first<action::EndSession>(a);
    ASSERT_NE(end, nullptr);
    EXPECT_EQ(end->reason, "plan_complete");
    ASSERT_TRUE(end->final_error_mm.has_value());
    EXPECT_NEAR(*end->final_error_mm, 0.0, 1e-9);  // the model tip at (40, 125): on the target
}

TEST(InsertionSupervisor, ResetReleasesTheRigEndsTheSessionAndForgetsThePlan) {
    SupervisorHarness h;
    h.planAndStart();
    h.insertTo(30.0);
    h.command(OperatorCommand::of(Kind::Stop));
    const SupervisorActions a = h.command(OperatorCommand::of(Kind::Reset));
    EXPECT_EQ(count<action::ReleaseRig>(a), 1);
    EXPECT_EQ(count<action::CancelPlanning>(a), 1);
    const auto* end = first<action::EndSession>(a);
    ASSERT_NE(end, nullptr);
    EXPECT_EQ(end->reason, "reset");
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Editing);
    EXPECT_FALSE(h.supervisor.currentPlan().has_value());
}

TEST(InsertionSupervisor, AWorkspaceChangeReplansFromTheModelTipAndAnEntryChangeDoesNot) {
    SupervisorHarness h;
    h.planAndStart();
    h.insertTo(20.0);
    Scenario moved = h.scenario;
    moved.target.position = {45.0, 125.0};
    SupervisorInputs in;
    in.edit = ScenarioEdit{moved, ScenarioPart::Target};
    SupervisorActions a = h.step(in);
    const auto* request = first<action::RequestPlan>(a);
    ASSERT_NE(request, nullptr);
    EXPECT_EQ(request->request.kind, PlanRequest::Kind::Adaptive);
    EXPECT_DOUBLE_EQ(request->request.depth_mm, 20.0);
    EXPECT_EQ(request->request.tip.position, Eigen::Vector2d(40.0, 25.0));
    EXPECT_EQ(request->request.scenario.target.position, Eigen::Vector2d(45.0, 125.0));
    EXPECT_EQ(request->request.plan_in_force.arcs.size(), 1U);

    Scenario entry_moved = moved;
    entry_moved.entry.position = {30.0, 5.0};
    in.edit = ScenarioEdit{entry_moved, ScenarioPart::Entry};
    a = h.step(in);
    EXPECT_EQ(first<action::RequestPlan>(a), nullptr);
}

TEST(InsertionSupervisor, AnAdaptivePlanGoesToTheRigAndIsRecordedAsAReplan) {
    SupervisorHarness h;
    h.planAndStart();
    h.insertTo(20.0);
    const SupervisorActions asked =
        h.command(OperatorCommand::correctTip({{41.0, 25.0}, degToRad(90.0)}));
    const auto* request = first<action::RequestPlan>(asked);
    ASSERT_NE(request, nullptr);
    const SupervisorActions a =
        h.plans(answer(request->request.id, PlanRequest::Kind::Adaptive,
                       {{41.0, 25.0}, degToRad(90.0)}, 20.0, {{-0.0004, 50.0}, {0.0, 50.0}}));
    const auto* load = first<action::LoadSchedule>(a);
    ASSERT_NE(load, nullptr);
    EXPECT_EQ(load->schedule.count, 2);
    EXPECT_DOUBLE_EQ(load->schedule.segments[0].from_depth_mm, 20.0);
    EXPECT_NEAR(load->schedule.segments[0].duty_cycle, 0.9, 1e-12);  // (2): 1 - 0.0004/0.004
    EXPECT_EQ(load->schedule.segments[0].direction, -1);
    const auto* recorded = first<action::RecordPlan>(a);
    ASSERT_NE(recorded, nullptr);
    EXPECT_TRUE(recorded->is_replan);
    EXPECT_EQ(h.supervisor.replans(), 1);
}

TEST(InsertionSupervisor, AFailedReplanKeepsThePlanInForceAndSaysSo) {
    SupervisorHarness h;
    h.planAndStart();
    h.insertTo(20.0);
    const SupervisorActions asked =
        h.command(OperatorCommand::correctTip({{41.0, 25.0}, degToRad(90.0)}));
    const std::uint64_t id = first<action::RequestPlan>(asked)->request.id;
    const SupervisorActions a = h.plans(failure(id, "no path found within the iteration limit"));
    EXPECT_EQ(first<action::LoadSchedule>(a), nullptr);
    EXPECT_TRUE(notified(a, "replan-failed"));
    EXPECT_EQ(h.supervisor.currentPlan()->request_id, 1U);
    EXPECT_EQ(h.supervisor.phase(), RunPhase::Inserting);
}

}  // namespace
}  // namespace needlesteer
