#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>
#include <QSignalSpy>
#include <QTest>

#include "app/console/planner_worker.h"

namespace needlesteer::console {
namespace {

// A backend that records what it was asked and, for requests whose depth is negative,
// works until it is cancelled (a planner that would otherwise run for ever).
struct Probe {
    std::atomic<int> calls{0};
    std::atomic<int> cancelled{0};
    std::atomic<bool> running{false};
    std::atomic<std::thread::id> thread{};
};

class ProbeBackend : public PlanningBackend {
  public:
    explicit ProbeBackend(Probe* probe) : probe_(probe) {}
    PlanOutcome plan(const PlanRequest& request, const std::atomic<bool>& cancel) override {
        probe_->calls++;
        probe_->thread = std::this_thread::get_id();
        PlanOutcome out;
        if (request.depth_mm < 0.0) {
            probe_->running = true;
            while (!cancel.load()) {
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
            probe_->running = false;
            probe_->cancelled++;
            out.reason = "cancelled";
            return out;
        }
        out.success = true;
        out.reaches_target = true;
        out.path_length_mm = request.depth_mm;  // echo, to tell answers apart
        return out;
    }

  private:
    Probe* probe_;
};

PlanRequest requestWithDepth(std::uint64_t id, double depth) {
    PlanRequest r;
    r.id = id;
    r.kind = PlanRequest::Kind::Adaptive;
    r.depth_mm = depth;
    return r;
}

// The answers waiting for the procedure's next step.
std::vector<PlanOutcome> answers(PlannerThread& planner) {
    std::vector<PlanOutcome> out;
    planner.takeAnswers(0.0, out);
    return out;
}

TEST(PlannerThread, AnswersOnTheGuiThreadTaggedWithTheRequestId) {
    Probe probe;
    PlannerThread planner(std::make_unique<ProbeBackend>(&probe));
    QSignalSpy spy(&planner, &PlannerThread::answered);
    planner.request(requestWithDepth(1, 42.0));
    EXPECT_TRUE(planner.busy());
    ASSERT_TRUE(spy.wait(5000));
    const std::vector<PlanOutcome> got = answers(planner);
    ASSERT_EQ(got.size(), 1U);
    const PlanOutcome& outcome = got[0];
    EXPECT_EQ(outcome.request_id, 1U);
    EXPECT_EQ(outcome.kind, PlanRequest::Kind::Adaptive);
    EXPECT_EQ(outcome.path_length_mm, 42.0);
    EXPECT_FALSE(planner.busy());
    EXPECT_NE(probe.thread.load(), std::this_thread::get_id());  // planned off the GUI thread
}

TEST(PlannerThread, ANewerRequestCancelsTheRunningOneAndOnlyItsAnswerArrives) {
    Probe probe;
    PlannerThread planner(std::make_unique<ProbeBackend>(&probe));
    QSignalSpy spy(&planner, &PlannerThread::answered);
    planner.request(requestWithDepth(1, -1.0));  // runs until cancelled
    QTRY_VERIFY_WITH_TIMEOUT(probe.running.load(), 5000);
    planner.request(requestWithDepth(2, -1.0));  // queued behind it, superseded before it runs
    planner.request(requestWithDepth(3, 7.0));
    ASSERT_TRUE(spy.wait(5000));
    QTest::qWait(50);  // nothing else may follow
    ASSERT_EQ(spy.count(), 1);
    const std::vector<PlanOutcome> got = answers(planner);
    ASSERT_EQ(got.size(), 1U);
    EXPECT_EQ(got[0].request_id, 3U);
    EXPECT_EQ(got[0].path_length_mm, 7.0);
    EXPECT_EQ(probe.cancelled.load(), 1);
    EXPECT_EQ(probe.calls.load(), 2);  // the superseded queued request never ran
}

TEST(PlannerThread, CancelStopsTheRunningRequestAndNoAnswerArrives) {
    Probe probe;
    PlannerThread planner(std::make_unique<ProbeBackend>(&probe));
    QSignalSpy spy(&planner, &PlannerThread::answered);
    planner.request(requestWithDepth(1, -1.0));
    QTRY_VERIFY_WITH_TIMEOUT(probe.running.load(), 5000);
    planner.cancel();
    QTRY_VERIFY_WITH_TIMEOUT(probe.cancelled.load() == 1, 5000);
    QTest::qWait(50);
    EXPECT_EQ(spy.count(), 0);
    EXPECT_TRUE(answers(planner).empty());
    EXPECT_FALSE(planner.busy());
}

TEST(PlannerThread, DestroyingItWhilePlanningCancelsAndJoins) {
    Probe probe;
    {
        PlannerThread planner(std::make_unique<ProbeBackend>(&probe));
        planner.request(requestWithDepth(1, -1.0));
        QTRY_VERIFY_WITH_TIMEOUT(probe.running.load(), 5000);
    }
    EXPECT_EQ(probe.cancelled.load(), 1);
    EXPECT_FALSE(probe.running.load());
}

}  // namespace
}  // namespace needlesteer::console
