#include <gtest/gtest.h>
#include <QApplication>
#include <QMessageBox>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include "app/console/main_window.h"
#include "core/common/angles.h"
#include "core/common/version.h"
#include "sim/closed_loop_simulation.h"
#include "tests/support/gui_helpers.h"
#include "tests/support/sample_scenario.h"
#include "widgets/review/review_window.h"

namespace needlesteer::console {
namespace {

using test::click;
using test::drag;

class MainWindowTest : public ::testing::Test {
  protected:
    void SetUp() override {
        QStandardPaths::setTestModeEnabled(true);  // QSettings away from the user's own
        window = std::make_unique<MainWindow>();
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        window->planeView()->fitToScene();
    }
    void TearDown() override {
        // Close message boxes a test left open, then the window without asking.
        for (QWidget* w : QApplication::topLevelWidgets()) {
            if (auto* box = qobject_cast<QMessageBox*>(w)) {
                box->close();
            }
        }
        window->document()->markSaved(window->document()->filePath());
        window.reset();
    }
    widgets::PlaneView* view() const { return window->planeView(); }
    QPoint at(double x, double y) const { return view()->widgetPoint({x, y}); }
    const Scenario& scenario() const { return window->document()->scenario(); }
    void key(int k, Qt::KeyboardModifiers m = Qt::NoModifier) {
        QTest::keyClick(view(), static_cast<Qt::Key>(k), m);
    }

    std::unique_ptr<MainWindow> window;
};

TEST_F(MainWindowTest, OpensOnThePaperExampleWithStopAlwaysAvailable) {
    EXPECT_TRUE(window->windowTitle().contains(QString::fromUtf8(kVersion)));
    EXPECT_EQ(scenario().name, "paper-single-arc");
    EXPECT_EQ(window->procedure()->phase(), RunPhase::Editing);
    EXPECT_TRUE(window->action("plan")->isEnabled());
    EXPECT_FALSE(window->action("start")->isEnabled());  // no plan yet
    EXPECT_TRUE(window->action("stop")->isEnabled());
    EXPECT_TRUE(window->stopButton()->isVisible());
    EXPECT_EQ(window->procedurePanel()->valueText("phase"), "SET UP");
}

// File > Open session: a recorded insertion opens in a review window; a file that is not a
// session says so in the banner and opens nothing.
// A 1366x768 laptop screen: the docks' minimum sizes no longer add up to more than it (they
// were 1440x1309 px), the window takes that size, and the plane view keeps most of it with
// every dock still shown.
TEST_F(MainWindowTest, FitsALaptopScreenWithTheViewKeepingMostOfIt) {
    const QSize minimum = window->minimumSizeHint();
    EXPECT_LE(minimum.width(), 1366);
    EXPECT_LE(minimum.height(), 768);
    window->resize(1366, 768);
    QApplication::processEvents();
    EXPECT_EQ(window->size(), QSize(1366, 768));
    const QSize view = window->planeView()->size();
    EXPECT_GT(view.width() * view.height(), 1366 * 768 / 3) << view.width() << "x" << view.height();
    for (const char* dock : {"procedureDock", "errorsDock", "dutyCycleDock", "logDock"}) {
        const auto* d = window->findChild<QWidget*>(QString::fromLatin1(dock));
        ASSERT_NE(d, nullptr) << dock;
        EXPECT_TRUE(d->isVisible()) << dock;
        EXPECT_GT(d->height(), 60) << dock;
    }
}

TEST_F(MainWindowTest, OpenSessionReviewsARecordedInsertionAndRefusesOtherFiles) {
    QTemporaryDir dir;
    const std::string file = (dir.path() + QStringLiteral("/run.nsession.sqlite")).toStdString();
    sim::SimulationOptions options;
    options.record_file = file;
    sim::simulateInsertion(test::sampleScenario(), options);

    const auto reviews = [] {
        int n = 0;
        for (QWidget* w : QApplication::topLevelWidgets()) {
            n += qobject_cast<review::ReviewWindow*>(w) != nullptr && w->isVisible() ? 1 : 0;
        }
        return n;
    };
    EXPECT_FALSE(window->openSessionFile(
        QStringLiteral(NEEDLESTEER_TEST_RESOURCES "/console/truncated.json")));
    EXPECT_TRUE(window->noticeBanner()->text().contains(QStringLiteral("Cannot open the session")))
        << window->noticeBanner()->text().toStdString();
    EXPECT_EQ(reviews(), 0);
    ASSERT_TRUE(window->openSessionFile(QString::fromStdString(file)));
    EXPECT_EQ(reviews(), 1);
    for (QWidget* w : QApplication::topLevelWidgets()) {
        if (qobject_cast<review::ReviewWindow*>(w) != nullptr) {
            w->close();  // WA_DeleteOnClose
        }
    }
    QApplication::processEvents();
}

TEST_F(MainWindowTest, OpeningAMalformedScenarioShowsTheErrorAndChangesNothing) {
    const Scenario before = scenario();
    for (const char* name :
         {"unknown-key.json", "negative-radius.json", "truncated.json", "does-not-exist.json"}) {
        const QString path =
            QStringLiteral(NEEDLESTEER_TEST_RESOURCES "/console/") + QString::fromLatin1(name);
        EXPECT_FALSE(window->openScenarioFile(path)) << name;
        EXPECT_TRUE(scenario() == before) << name;
        EXPECT_EQ(window->document()->undoStack()->count(), 0);
        QMessageBox* box = window->findChild<QMessageBox*>(QStringLiteral("fileErrorBox"));
        ASSERT_NE(box, nullptr) << name;
        EXPECT_TRUE(box->isVisible());
        EXPECT_TRUE(box->text().contains(QString::fromLatin1(name))) << box->text().toStdString();
        if (QString::fromLatin1(name) == QLatin1String("unknown-key.json")) {
            EXPECT_TRUE(box->informativeText().contains(QStringLiteral("obstacels")))
                << box->informativeText().toStdString();
        }
        if (QString::fromLatin1(name) == QLatin1String("negative-radius.json")) {
            EXPECT_TRUE(
                box->informativeText().contains(QStringLiteral("obstacles[0].circle.radius")))
                << box->informativeText().toStdString();
        }
        delete box;
    }
    EXPECT_TRUE(window->logPanel()->lastLine().contains(QStringLiteral("Not opened")));
}

TEST_F(MainWindowTest, SavedScenariosOpenAgainIdentical) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("saved.json"));
    key(Qt::Key_C);
    drag(view(), at(30, 60), at(36, 60));
    ASSERT_EQ(scenario().obstacles.size(), 1u);
    ASSERT_TRUE(window->saveScenarioFile(path));
    EXPECT_FALSE(window->document()->isModified());
    const Scenario saved = scenario();
    window->loadDefaultScenario();
    EXPECT_TRUE(scenario().obstacles.empty());
    ASSERT_TRUE(window->openScenarioFile(path));
    EXPECT_TRUE(scenario() == saved);
}

TEST_F(MainWindowTest, UndoAndRedoRestoreEveryEditMadeWithTheTools) {
    std::vector<Scenario> states{scenario()};
    key(Qt::Key_R);  // workspace rectangle
    drag(view(), at(2, 2), at(98, 148));
    states.push_back(scenario());
    key(Qt::Key_C);  // circle obstacle
    drag(view(), at(25, 70), at(31, 70));
    states.push_back(scenario());
    key(Qt::Key_O);  // polygon obstacle
    click(view(), at(65, 60));
    click(view(), at(80, 60));
    click(view(), at(72, 75));
    click(view(), at(65, 60));
    states.push_back(scenario());
    key(Qt::Key_E);  // entry
    drag(view(), at(45, 6), at(45, 20));
    states.push_back(scenario());
    key(Qt::Key_T);  // target
    click(view(), at(55, 120));
    states.push_back(scenario());
    key(Qt::Key_V);  // select: move the circle, then delete the polygon
    drag(view(), at(25, 70), at(22, 80));
    states.push_back(scenario());
    click(view(), at(72, 65));
    key(Qt::Key_Delete);
    states.push_back(scenario());
    ASSERT_EQ(window->document()->undoStack()->count(), 7);
    EXPECT_EQ(scenario().obstacles.size(), 1u);

    for (int i = static_cast<int>(states.size()) - 2; i >= 0; --i) {
        key(Qt::Key_Z, Qt::ControlModifier);
        EXPECT_TRUE(scenario() == states[static_cast<std::size_t>(i)]) << "undo to " << i;
    }
    EXPECT_FALSE(window->document()->isModified());
    for (std::size_t i = 1; i < states.size(); ++i) {
        key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        EXPECT_TRUE(scenario() == states[i]) << "redo to " << i;
    }
}

TEST_F(MainWindowTest, EscapeAbandonsADrawingInProgressInTheView) {
    const Scenario before = scenario();
    key(Qt::Key_R);  // workspace rectangle, dragged halfway
    QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, at(10, 20));
    test::sendMouseMove(view(), at(40, 60), Qt::LeftButton);
    ASSERT_TRUE(view()->gestureInProgress());
    key(Qt::Key_Escape);  // STOP: the motion first, then the view's gesture
    EXPECT_FALSE(view()->gestureInProgress());
    QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, at(40, 60));
    key(Qt::Key_O);  // polygon obstacle, two corners placed
    click(view(), at(65, 60));
    click(view(), at(80, 60));
    key(Qt::Key_Escape);
    EXPECT_FALSE(view()->gestureInProgress());
    QSignalSpy clicked(view(), &widgets::PlaneView::clicked);
    click(view(), at(72, 75));
    ASSERT_EQ(clicked.count(), 1);
    EXPECT_EQ(clicked[0][1].toString(), "first corner");  // the polygon starts again
    EXPECT_EQ(window->document()->undoStack()->count(), 0);
    EXPECT_TRUE(scenario() == before);
}

TEST_F(MainWindowTest, DrawAScenarioThenPlanEnablesStart) {
    key(Qt::Key_R);
    drag(view(), at(0, 0), at(100, 150));
    key(Qt::Key_C);
    drag(view(), at(28, 70), at(34, 70));  // radius 6 mm, beside the straight line
    key(Qt::Key_E);
    drag(view(), at(40, 5), at(40, 25));  // entry at the top, pointing down
    key(Qt::Key_T);
    click(view(), at(60, 125));
    EXPECT_NEAR(radToDeg(scenario().entry.angle_rad), 90.0, 1.0);
    ASSERT_EQ(window->procedure()->phase(), RunPhase::Editing);

    window->action("plan")->trigger();
    EXPECT_EQ(window->procedure()->phase(), RunPhase::Planning);
    EXPECT_FALSE(window->action("start")->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Planned, 10000);
    const auto& plan = window->procedure()->currentPlan();
    ASSERT_TRUE(plan.has_value());
    EXPECT_TRUE(plan->reaches_target);
    EXPECT_FALSE(plan->path.empty());
    EXPECT_GT(plan->schedule.count, 0);
    const Configuration end = plan->path.back().end();
    EXPECT_LE((end.position - scenario().target.position).norm(),
              scenario().target.radius_mm + 1e-6);
    EXPECT_FALSE(view()->overlays().current_path.empty());
    EXPECT_TRUE(window->action("start")->isEnabled());
    EXPECT_EQ(window->procedurePanel()->valueText("phase"), "READY");

    // Editing the scenario makes the plan stale: Start is disabled again.
    key(Qt::Key_T);
    click(view(), at(62, 120));
    EXPECT_EQ(window->procedure()->phase(), RunPhase::Editing);
    EXPECT_FALSE(window->action("start")->isEnabled());
    EXPECT_TRUE(view()->overlays().current_path.empty());
}

TEST_F(MainWindowTest, AnUnplannableScenarioSaysWhyAndStaysEditable) {
    key(Qt::Key_T);
    click(view(), at(150, 125));  // outside the 100 x 150 workspace
    window->action("plan")->trigger();
    EXPECT_EQ(window->procedure()->phase(), RunPhase::Editing);
    EXPECT_TRUE(window->noticeBanner()->isShown());
    EXPECT_TRUE(window->noticeBanner()->text().contains(QStringLiteral("target")))
        << window->noticeBanner()->text().toStdString();
}

}  // namespace
}  // namespace needlesteer::console
