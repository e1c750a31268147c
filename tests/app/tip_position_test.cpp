// Where the tip is: during an insertion the console watches its belief of the tip
// (the model tip, restarted by every correction). Outside the workspace or inside an
// obstacle the motion stops with a latched fault; inside an obstacle's safety margin the
// operator is warned once. The cases are made by editing the scene under the needle.
#include <gtest/gtest.h>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include "app/console/main_window.h"
#include "tests/support/console_helpers.h"

namespace needlesteer::console {
namespace {

class TipPositionTest : public ::testing::Test {
  protected:
    void SetUp() override {
        QStandardPaths::setTestModeEnabled(true);
        RigConfig config;
        config.robot.simulation_speed = 25.0;
        window = std::make_unique<MainWindow>(composeConsole(config, QString()));
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        sessions = std::filesystem::temp_directory_path() /
                   ("needlesteer-tip-test-" + std::to_string(QCoreApplication::applicationPid()));
        window->procedure()->setSessionFolder(sessions);
        ASSERT_NO_FATAL_FAILURE(test::insertBeyond(*window, 3.0, 20000));
    }
    void TearDown() override {
        window->procedure()->stop();
        window->document()->markSaved(QString());
        window.reset();
        std::filesystem::remove_all(sessions);
    }
    Eigen::Vector2d tip() const {
        const auto& s = *window->procedure()->digest().latest();
        return {s.model_tip_x_mm, s.model_tip_y_mm};
    }
    QString banner() const { return window->noticeBanner()->text(); }

    std::unique_ptr<MainWindow> window;
    std::filesystem::path sessions;
};

TEST_F(TipPositionTest, ATipOutsideTheWorkspaceStopsTheMotion) {
    const Eigen::Vector2d t = tip();
    // The operator redraws the workspace below the needle: the tip is now 40 mm outside it
    // (at 25 times real speed the needle advances a few millimetres in a pure-insertion stretch
    // before the next tick looks; it must still be outside then).
    ASSERT_TRUE(window->document()->setWorkspace(
        Workspace::rect(t.x() - 40.0, t.y() + 40.0, t.x() + 40.0, t.y() + 190.0)));
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Faulted, 2000);
    EXPECT_NE(banner().indexOf(QStringLiteral("left the workspace")), -1) << banner().toStdString();
    // Telemetry of the cycles before the stop may still be on its way to the GUI thread (at
    // 25 times real speed 4 ms of it are 0.1 mm): measure the hold once that has arrived.
    QTest::qWait(300);
    const double depth = window->procedure()->digest().latest()->insertion_depth_mm;
    QTest::qWait(300);
    EXPECT_NEAR(window->procedure()->digest().latest()->insertion_depth_mm, depth, 0.05)
        << "the arm holds";
}

TEST_F(TipPositionTest, ATipInsideAnObstacleStopsTheMotion) {
    // Large enough that the needle, at 25 times real speed, is still inside at the next tick.
    ASSERT_TRUE(window->document()->addObstacle({"bubble", Circle{tip(), 20.0}}));
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Faulted, 2000);
    EXPECT_NE(banner().indexOf(QStringLiteral("entered the obstacle 'bubble'")), -1)
        << banner().toStdString();
}

TEST_F(TipPositionTest, ATipInsideASafetyMarginWarnsOnceAndGoesOn) {
    ASSERT_TRUE(window->document()->setSafetyMargin(2.0));
    const double margin = 2.0;
    // An obstacle beside the needle, its rim half the margin from the tip.
    // The replanning this edit starts may show its own banner after ours: watch the notices.
    QSignalSpy notices(window->procedure(), &ProcedureController::notice);
    // A strip along the needle's way, on the side it turns away from: at 25 times real speed
    // the tip is still inside the margin for ~20 mm of insertion (about a second), however late
    // the next tick comes on a loaded machine.
    const Eigen::Vector2d t = tip();
    const double rim = t.x() - 0.5 * margin;
    ASSERT_TRUE(
        window->document()->addObstacle({"vessel-2", Polygon{{{rim - 5.0, t.y() - 10.0},
                                                              {rim, t.y() - 10.0},
                                                              {rim, t.y() + 80.0},
                                                              {rim - 5.0, t.y() + 80.0}}}}));
    const auto warnings = [&notices] {
        int n = 0;
        for (const QList<QVariant>& args : notices) {
            if (args.at(1).toString() == QStringLiteral("near-obstacle")) {
                ++n;
                EXPECT_NE(args.at(2).toString().indexOf(QStringLiteral("inside its safety margin")),
                          -1)
                    << args.at(2).toString().toStdString();
            }
        }
        return n;
    };
    QTRY_VERIFY_WITH_TIMEOUT(warnings() >= 1, 2000);
    QTest::qWait(300);
    EXPECT_EQ(warnings(), 1) << "once, not every tick";
    EXPECT_NE(window->procedure()->phase(), RunPhase::Faulted);
}

}  // namespace
}  // namespace needlesteer::console
