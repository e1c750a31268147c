// The planner watchdog in the console: a planner that hangs - fault injection by a backend that
// never answers - is reported within twice its time limit plus a second; before an
// insertion Plan can be pressed again, during one the plan in force stays and the needle
// keeps following it.
#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>
#include <QElapsedTimer>
#include <QStandardPaths>
#include <QTest>

#include "app/console/main_window.h"
#include "core/procedure/arc_rrt_backend.h"

namespace needlesteer::console {
namespace {

// Plans the initial path for real; each request of a kind in `hang` blocks, ignoring its
// cancel flag, until the test releases it (a planner stuck in a loop).
ArcRrtBackendOptions depthCap() {
    ArcRrtBackendOptions options;
    options.depth_cap_mm = 250.0;
    return options;
}

class HangingBackend : public PlanningBackend {
  public:
    HangingBackend(std::shared_ptr<std::atomic<bool>> release, bool hang_initial)
        : release_(std::move(release)), hang_initial_(hang_initial), real_(depthCap()) {}
    PlanOutcome plan(const PlanRequest& request, const std::atomic<bool>& cancel) override {
        const bool hang = request.kind == PlanRequest::Kind::Adaptive || hang_initial_;
        if (!hang) {
            return real_.plan(request, cancel);
        }
        while (!release_->load()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        PlanOutcome out;
        out.reason = "released";
        return out;
    }

  private:
    std::shared_ptr<std::atomic<bool>> release_;
    bool hang_initial_;
    ArcRrtBackend real_;
};

class PlannerWatchdogTest : public ::testing::Test {
  protected:
    void open(bool hang_initial) {
        QStandardPaths::setTestModeEnabled(true);
        RigConfig config;
        config.robot.simulation_speed = 10.0;
        ConsoleParts parts = composeConsole(config, QString());
        parts.planner = std::make_unique<HangingBackend>(release, hang_initial);
        window = std::make_unique<MainWindow>(std::move(parts));
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        Scenario s = window->document()->scenario();
        s.planner.time_limit_s = 0.2;  // the watchdog fires after 2 x 0.2 + 1 = 1.4 s
        window->document()->reset(s, QString());
        const auto dir =
            std::filesystem::temp_directory_path() /
            ("needlesteer-watchdog-test-" + std::to_string(QCoreApplication::applicationPid()));
        window->procedure()->setSessionFolder(dir);
        sessions = dir;
    }
    void TearDown() override {
        release->store(true);  // let the planner thread finish
        if (window) {
            window->procedure()->stop();
            window->document()->markSaved(QString());
            window.reset();
        }
        std::filesystem::remove_all(sessions);
    }
    bool warned() const {
        return window->noticeBanner()->currentKey() == QStringLiteral("planner-timeout");
    }

    std::shared_ptr<std::atomic<bool>> release = std::make_shared<std::atomic<bool>>(false);
    std::unique_ptr<MainWindow> window;
    std::filesystem::path sessions;
};

TEST_F(PlannerWatchdogTest, AHungInitialPlanIsReportedAndPlanCanBePressedAgain) {
    open(true);
    QElapsedTimer clock;
    clock.start();
    window->action("plan")->trigger();
    ASSERT_EQ(window->procedure()->phase(), RunPhase::Planning);
    QTRY_VERIFY_WITH_TIMEOUT(warned(), 5000);
    const double after_s = clock.elapsed() / 1000.0;
    std::printf("hung planner reported after %.2f s (limit 0.2 s)\n", after_s);
    EXPECT_GE(after_s, 1.4);
    EXPECT_LT(after_s, 2.5);
    EXPECT_NE(window->procedure()->phase(), RunPhase::Planning);
    EXPECT_TRUE(window->action("plan")->isEnabled());
    EXPECT_FALSE(window->action("start")->isEnabled());  // no plan, no start
    EXPECT_NE(window->noticeBanner()->text().indexOf(QStringLiteral("0.2 s")), -1)
        << window->noticeBanner()->text().toStdString();
}

TEST_F(PlannerWatchdogTest, AHungReplanKeepsThePlanInForceAndTheNeedleGoingOn) {
    open(false);
    window->action("plan")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Planned, 10000);
    window->action("start")->trigger();
    ASSERT_EQ(window->procedure()->phase(), RunPhase::Inserting);
    const auto depth = [this] {
        const auto& s = window->procedure()->digest().latest();
        return s ? s->insertion_depth_mm : 0.0;
    };
    QTRY_VERIFY_WITH_TIMEOUT(depth() > 3.0, 20000);
    const auto plan_before = window->procedure()->currentPlan()->request_id;
    const auto& s = *window->procedure()->digest().latest();
    window->procedure()->correctTip(
        Configuration{{s.model_tip_x_mm + 0.5, s.model_tip_y_mm}, s.model_tip_angle_rad});
    QElapsedTimer clock;
    clock.start();
    const double depth_at_correction = depth();
    QTRY_VERIFY_WITH_TIMEOUT(warned(), 5000);
    EXPECT_GE(clock.elapsed(), 1400);
    EXPECT_EQ(window->procedure()->phase(), RunPhase::Inserting);
    EXPECT_EQ(window->procedure()->currentPlan()->request_id, plan_before);
    EXPECT_GT(depth(), depth_at_correction + 1.0) << "the needle follows the plan in force";
}

}  // namespace
}  // namespace needlesteer::console
