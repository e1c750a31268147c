// The console on the two-computer setup: robot.backend "remote" drives a real
// needlesteer-controller process on 127.0.0.1 over the OpenIGTLink link - the same window,
// the same plan, Start, recording - and pauses with a clear notice when the controller dies.
#include <filesystem>

#include <gtest/gtest.h>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include "app/console/controller_link.h"
#include "app/console/main_window.h"
#include "core/session/session_files.h"
#include "core/session/session_reader.h"
#include "tests/app_controller/controller_process.h"

namespace needlesteer::console {
namespace {

using controller::testing::ControllerProcess;

const QString kScenario =
    QStringLiteral(NEEDLESTEER_TEST_RESOURCES) + QStringLiteral("/controller-e2e.json");

class RemoteConsoleTest : public ::testing::Test {
  protected:
    void SetUp() override {
        QStandardPaths::setTestModeEnabled(true);
        controller = std::make_unique<ControllerProcess>(std::vector<std::string>{
            "--listen", "127.0.0.1:0", "--scenario", kScenario.toStdString()});
        const auto line = controller->waitForLine(R"(listening on 127\.0\.0\.1:(\d+))", 20.0);
        ASSERT_TRUE(line) << controller->allOutput();
        RigConfig config;
        config.robot.backend = RobotBackend::Remote;
        config.robot.controller_address = "127.0.0.1:" + (*line)[1].str();
        window = std::make_unique<MainWindow>(composeConsole(config, QString()));
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        ASSERT_TRUE(window->openScenarioFile(kScenario));
        sessions =
            std::filesystem::temp_directory_path() /
            ("needlesteer-remote-test-" + std::to_string(QCoreApplication::applicationPid()));
        std::filesystem::remove_all(sessions);
        window->procedure()->setSessionFolder(sessions);
        ASSERT_NE(window->controllerLink(), nullptr);
        QTRY_VERIFY_WITH_TIMEOUT(window->controllerLink()->state() == link::LinkState::Connected,
                                 10000);
    }
    void TearDown() override {
        if (window) {
            window->procedure()->stop();
            window->document()->markSaved(QString());
            window.reset();
        }
        std::filesystem::remove_all(sessions);
    }
    double depth() const {
        const auto& s = window->procedure()->digest().latest();
        return s ? s->insertion_depth_mm : 0.0;
    }
    void planAndStart() {
        window->action("plan")->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Planned, 10000);
        window->action("start")->trigger();
        ASSERT_EQ(window->procedure()->phase(), RunPhase::Inserting)
            << window->noticeBanner()->text().toStdString();
    }

    std::unique_ptr<ControllerProcess> controller;
    std::unique_ptr<MainWindow> window;
    std::filesystem::path sessions;
};

TEST_F(RemoteConsoleTest, AnInsertionOnTheRemoteControllerRunsToTheEndAndIsRecorded) {
    EXPECT_TRUE(window->procedurePanel()
                    ->valueText(QStringLiteral("link"))
                    .startsWith(QStringLiteral("connected")))
        << window->procedurePanel()->valueText(QStringLiteral("link")).toStdString();
    QSignalSpy saved(window->procedure(), &ProcedureController::sessionSaved);
    planAndStart();
    const double length = window->procedure()->currentPlan()->path_length_mm;
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Done ||
                                 window->procedure()->phase() == RunPhase::Faulted,
                             60000);
    ASSERT_EQ(window->procedure()->phase(), RunPhase::Done)
        << window->noticeBanner()->text().toStdString() << "\n"
        << controller->allOutput();
    // The controller's telemetry (100 Hz over the link) brought the needle to the plan's end.
    EXPECT_NEAR(depth(), length, 0.5);
    ASSERT_TRUE(controller->waitForLine("RUNNING -> FINISHED", 5.0)) << controller->allOutput();

    QTRY_COMPARE_WITH_TIMEOUT(saved.count(), 1, 10000);
    const auto files = listSessionFiles(sessions);
    ASSERT_EQ(files.size(), 1U);
    SessionReader session(files.front());
    EXPECT_EQ(session.info().state, SessionState::Complete);
    EXPECT_GT(session.telemetryCount(), 100U);
}

TEST_F(RemoteConsoleTest, TheConsolePausesWithANoticeWhenTheControllerDies) {
    planAndStart();
    QTRY_VERIFY_WITH_TIMEOUT(depth() > 2.0, 20000);
    ::kill(controller->pid(), SIGKILL);
    controller->waitForExit(5.0);
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Paused, 3000);
    EXPECT_EQ(window->noticeBanner()->currentKey(), QStringLiteral("link"));
    EXPECT_NE(window->noticeBanner()->text().indexOf(QStringLiteral("controller")), -1)
        << window->noticeBanner()->text().toStdString();
    QTRY_VERIFY_WITH_TIMEOUT(window->procedurePanel()
                                     ->valueText(QStringLiteral("link"))
                                     .startsWith(QStringLiteral("down")) ||
                                 window->procedurePanel()
                                     ->valueText(QStringLiteral("link"))
                                     .startsWith(QStringLiteral("reconnecting")),
                             5000);
}

}  // namespace
}  // namespace needlesteer::console
