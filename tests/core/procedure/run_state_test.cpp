#include <gtest/gtest.h>

#include "core/procedure/run_state.h"

namespace needlesteer {
namespace {

// Drives a RunState to `phase` through legal transitions.
RunState reach(RunPhase phase) {
    RunState s;
    if (phase == RunPhase::Editing) {
        return s;
    }
    s.requestPlan();
    if (phase == RunPhase::Planning) {
        return s;
    }
    s.planFinished(true);
    if (phase == RunPhase::Planned) {
        return s;
    }
    s.start();
    switch (phase) {
        case RunPhase::Paused:
            s.pause();
            break;
        case RunPhase::Stopped:
            s.stop();
            break;
        case RunPhase::Faulted:
            s.fault();
            break;
        case RunPhase::Done:
            s.finished();
            break;
        default:
            break;
    }
    return s;
}

TEST(RunState, ActionsAllowedInEachPhase) {
    // Columns: Plan, Start, Pause, Resume, Stop, Reset.
    const struct {
        RunPhase phase;
        bool allowed[6];
    } table[] = {
        {RunPhase::Editing, {true, false, false, false, true, false}},
        {RunPhase::Planning, {false, false, false, false, true, false}},
        {RunPhase::Planned, {true, true, false, false, true, true}},
        {RunPhase::Inserting, {false, false, true, false, true, false}},
        {RunPhase::Paused, {false, false, false, true, true, true}},
        {RunPhase::Stopped, {false, false, false, true, true, true}},
        {RunPhase::Faulted, {false, false, false, false, true, true}},
        {RunPhase::Done, {false, false, false, false, true, true}},
    };
    const RunAction actions[6] = {RunAction::Plan,   RunAction::Start, RunAction::Pause,
                                  RunAction::Resume, RunAction::Stop,  RunAction::Reset};
    for (const auto& row : table) {
        const RunState s = reach(row.phase);
        ASSERT_EQ(s.phase(), row.phase);
        for (int a = 0; a < 6; ++a) {
            EXPECT_EQ(s.can(actions[a]), row.allowed[a]) << toString(row.phase) << " action " << a;
        }
    }
}

TEST(RunState, StartNeedsAValidPlan) {
    RunState s;
    EXPECT_FALSE(s.start());
    s.requestPlan();
    EXPECT_FALSE(s.start());
    s.planFinished(false);
    EXPECT_EQ(s.phase(), RunPhase::Editing);
    EXPECT_FALSE(s.start());
    s.requestPlan();
    s.planFinished(true);
    s.scenarioEdited();  // the plan is stale
    EXPECT_FALSE(s.start());
    EXPECT_EQ(s.phase(), RunPhase::Editing);
}

TEST(RunState, StopHoldsAndResumeOrResetFollows) {
    RunState s = reach(RunPhase::Inserting);
    EXPECT_TRUE(s.stop());
    EXPECT_EQ(s.phase(), RunPhase::Stopped);
    EXPECT_TRUE(s.insertionUnderway());
    EXPECT_FALSE(s.stop());  // already stopped: harmless
    EXPECT_TRUE(s.resume());
    EXPECT_EQ(s.phase(), RunPhase::Inserting);
    EXPECT_FALSE(s.reset());  // never while moving
    EXPECT_TRUE(s.fault());
    EXPECT_FALSE(s.resume());  // a fault needs Reset
    EXPECT_TRUE(s.reset());
    EXPECT_EQ(s.phase(), RunPhase::Editing);
    EXPECT_FALSE(s.insertionUnderway());
}

}  // namespace
}  // namespace needlesteer
