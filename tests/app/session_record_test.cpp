#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <nlohmann/json.hpp>

#include "app/console/main_window.h"
#include "core/session/session_files.h"
#include "core/session/session_reader.h"
#include "tests/support/gui_helpers.h"

// Issue 7: every click and tool edit goes into the session, and so do the log lines. A
// session is one insertion, so what the operator did to set the scene up before Start is
// written first into it (at t 0, with how long before the start), and what happens during
// the insertion at its session time.
namespace needlesteer::console {
namespace {

using nlohmann::json;
using test::click;
using test::drag;

class SessionRecordTest : public ::testing::Test {
  protected:
    void SetUp() override {
        QStandardPaths::setTestModeEnabled(true);
        RigConfig config;
        config.robot.simulation_speed = 10.0;
        window = std::make_unique<MainWindow>(composeConsole(config, QString()));
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        window->planeView()->fitToScene();
        sessions =
            std::filesystem::temp_directory_path() /
            ("needlesteer-record-test-" + std::to_string(QCoreApplication::applicationPid()));
        std::filesystem::remove_all(sessions);
        window->procedure()->setSessionFolder(sessions);
    }
    void TearDown() override {
        if (window) {
            window->procedure()->stop();
            window->document()->markSaved(QString());
            window.reset();
        }
        std::filesystem::remove_all(sessions);
    }
    QPoint at(double x, double y) const { return window->planeView()->widgetPoint({x, y}); }
    void key(int k) { QTest::keyClick(window->planeView(), static_cast<Qt::Key>(k)); }

    std::unique_ptr<MainWindow> window;
    std::filesystem::path sessions;
};

TEST_F(SessionRecordTest, ClicksEditsAndLogLinesBeforeAndDuringTheInsertionAreInTheSession) {
    widgets::PlaneView* view = window->planeView();
    QSignalSpy saved(window->procedure(), &ProcedureController::sessionSaved);
    // The scene, as an operator marks it: 4 presses, 4 edits, then an undo and a redo.
    key(Qt::Key_R);
    drag(view, at(0, 0), at(100, 150));
    key(Qt::Key_C);
    drag(view, at(20, 70), at(26, 70));
    key(Qt::Key_E);
    drag(view, at(40, 5), at(40, 25));
    key(Qt::Key_T);
    click(view, at(50, 95));
    window->action("undo")->trigger();
    window->action("redo")->trigger();
    const std::size_t kept = window->procedure()->journal().size();
    EXPECT_GE(kept, 10U);  // 4 clicks, 6 edits, and the log lines since the console opened

    QTRY_VERIFY_WITH_TIMEOUT(window->camera()->isOpen(), 20000);
    window->action("plan")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Planned, 10000);
    window->action("start")->trigger();
    ASSERT_EQ(window->procedure()->phase(), RunPhase::Inserting);
    ASSERT_TRUE(window->camera()->isOpen());
    EXPECT_EQ(window->procedure()->journal().size(), 0U) << "the journal went into the session";
    // During the insertion: a press with the tip tool (a correction) at session time > 0.
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->digest().latest() &&
                                 window->procedure()->digest().latest()->insertion_depth_mm > 5.0,
                             30000);
    const auto& tip = window->procedure()->digest().latest();
    const QPoint from = at(tip->model_tip_x_mm, tip->model_tip_y_mm);
    drag(view, from, from + QPoint(0, 40));
    ASSERT_EQ(window->procedure()->tipUpdates(), 1);
    window->action("stop")->trigger();
    window->action("reset")->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(saved.count(), 1, 10000);

    const auto files = listSessionFiles(sessions);
    ASSERT_EQ(files.size(), 1U);
    SessionReader session(files.front());
    // The calibration in force is in the session, and with it the frames' scale.
    ASSERT_TRUE(window->camera()->calibration());
    EXPECT_EQ(session.info().pixels_per_mm, window->camera()->calibration()->px_per_mm);
    EXPECT_GT(session.info().pixels_per_mm, 1.0);
    EXPECT_NE(session.info().calibration_json.find("px_per_mm"), std::string::npos);
    std::map<std::string, int> clicks_before;  // tool -> presses before the start
    std::vector<std::string> edits_before;
    int logs_before = 0, logs_during = 0, tip_clicks_during = 0;
    bool recording_line = false;
    double start_t = -1.0;
    for (const SessionEvent& e : session.events()) {
        const json p = json::parse(e.payload_json);
        const bool before = p.contains("before_start_s");
        if (before) {
            EXPECT_EQ(e.t_s, 0.0);
            EXPECT_GT(p["before_start_s"].get<double>(), 0.0);
            EXPECT_LT(p["before_start_s"].get<double>(), 120.0);
            EXPECT_LT(start_t, 0.0) << "kept events come before the start event";
        }
        switch (e.kind) {
            case EventKind::Start:
                start_t = e.t_s;
                break;
            case EventKind::Click:
                if (before) {
                    ++clicks_before[p["tool"].get<std::string>()];
                    ASSERT_TRUE(p.contains("at_mm"));
                } else if (p["tool"] == "Tip correction") {
                    ++tip_clicks_during;
                    EXPECT_GT(e.t_s, 0.0);
                    EXPECT_NEAR(p["at_mm"][1].get<double>(), tip->model_tip_y_mm, 1.0);
                }
                break;
            case EventKind::ToolEdit:
                if (before) {
                    edits_before.push_back(p["tool"].get<std::string>() + " / " +
                                           p["action"].get<std::string>());
                }
                break;
            case EventKind::Log:
                (before ? logs_before : logs_during) += 1;
                recording_line = recording_line || p["message"].get<std::string>().rfind(
                                                       "Recording the session", 0) == 0;
                break;
            default:
                break;
        }
    }
    EXPECT_EQ(start_t, 0.0);
    EXPECT_EQ(clicks_before["Workspace rectangle"], 1);
    EXPECT_EQ(clicks_before["Circle obstacle"], 1);
    EXPECT_EQ(clicks_before["Entry point"], 1);
    EXPECT_EQ(clicks_before["Target"], 1);
    ASSERT_EQ(edits_before.size(), 6U);
    EXPECT_EQ(edits_before[0].rfind("Workspace rectangle / edit: ", 0), 0U) << edits_before[0];
    EXPECT_EQ(edits_before[1].rfind("Circle obstacle / edit: ", 0), 0U) << edits_before[1];
    EXPECT_EQ(edits_before[2].rfind("Entry point / edit: ", 0), 0U) << edits_before[2];
    EXPECT_EQ(edits_before[3].rfind("Target / edit: ", 0), 0U) << edits_before[3];
    EXPECT_EQ(edits_before[4],
              "undo / undo: " + edits_before[3].substr(std::string("Target / edit: ").size()));
    EXPECT_EQ(edits_before[5],
              "redo / redo: " + edits_before[3].substr(std::string("Target / edit: ").size()));
    EXPECT_GE(logs_before, 1);  // at least the console's opening lines
    EXPECT_TRUE(recording_line);
    EXPECT_GE(logs_during, 2);  // the correction's replan, the stop
    EXPECT_EQ(tip_clicks_during, 1);
}

}  // namespace
}  // namespace needlesteer::console
