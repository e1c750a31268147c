#include <chrono>
#include <cmath>
#include <cstdio>

#include <filesystem>

#include <gtest/gtest.h>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include "app/console/main_window.h"
#include "core/common/angles.h"
#include "core/session/session_files.h"
#include "core/session/session_reader.h"
#include "hw/robot/local_rig.h"
#include "tests/support/console_helpers.h"
#include "tests/support/gui_helpers.h"

// Full simulated insertions driven through the real main window with mouse and keys: the
// operator draws the scenario, plans, starts, corrects the tip twice by clicking where the
// image shows it, and the needle reaches the target.
namespace needlesteer::console {
namespace {

using test::click;
using test::drag;

RigConfig fastRig() {
    RigConfig c;
    // The same control cycle in simulated time x5: the GUI drains the 4096-sample channel
    // at 30 Hz, and x5 leaves 0.8 s of slack for a GUI stalled by a loaded machine (at x10,
    // 0.4 s, ctest -j2 dropped samples now and then).
    c.robot.simulation_speed = 5.0;
    // 540 deg/s (T_rot = 0.67 s), under joint 6's 600 deg/s limit: at 600 the servo's
    // overshoot tripped the joint speed fault at once, which the silent QTRY_* of QtTest hid.
    c.duty_cycle.omega_ref_deg_s = 540;
    c.duty_cycle.delta_s_mm = 2.0;  // nu up to 3 mm/s
    return c;
}

class InsertionTest : public ::testing::Test {
  protected:
    void open(const RigConfig& config) {
        QStandardPaths::setTestModeEnabled(true);
        window = std::make_unique<MainWindow>(composeConsole(config, QString()));
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        view()->fitToScene();
        connect();
    }
    void TearDown() override {
        if (window) {
            window->procedure()->stop();
            window->document()->markSaved(QString());
            window.reset();
        }
    }
    void connect() {
        QObject::connect(window->procedure(), &ProcedureController::telemetryBatch, window.get(),
                         [this](const std::vector<TelemetrySample>& batch) {
                             samples.insert(samples.end(), batch.begin(), batch.end());
                         });
    }
    widgets::PlaneView* view() const { return window->planeView(); }
    QPoint at(double x, double y) const { return view()->widgetPoint({x, y}); }
    void key(int k, Qt::KeyboardModifiers m = Qt::NoModifier) {
        QTest::keyClick(view(), static_cast<Qt::Key>(k), m);
    }
    LocalRig* rig() const { return dynamic_cast<LocalRig*>(window->procedure()->rig()); }
    double depth() const {
        const auto& s = window->procedure()->digest().latest();
        return s ? s->insertion_depth_mm : 0.0;
    }
    // The operator's click: press on the tip the image shows, drag 40 px along the needle.
    void correctTipWhereTheImageShowsIt() {
        const auto seen = test::imageTip(*window);
        ASSERT_TRUE(seen.has_value());
        key(Qt::Key_K);
        const QPoint from = at(seen->position.x(), seen->position.y());
        const QPoint to =
            from + QPoint(static_cast<int>(std::lround(40 * std::cos(seen->angle_rad))),
                          static_cast<int>(std::lround(40 * std::sin(seen->angle_rad))));
        drag(view(), from, to);
    }
    void drawScenario(const Eigen::Vector2d& target) {
        key(Qt::Key_R);
        drag(view(), at(0, 0), at(100, 150));
        key(Qt::Key_C);
        drag(view(), at(20, 70), at(26, 70));  // a 6 mm cyst left of the way
        key(Qt::Key_E);
        drag(view(), at(40, 5), at(40, 25));
        key(Qt::Key_T);
        click(view(), at(target.x(), target.y()));
    }
    void planAndStart() {
        stamp("plan");
        window->action("plan")->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Planned, 10000);
        ASSERT_TRUE(window->action("start")->isEnabled());
        stamp("planned");
        window->action("start")->trigger();
        stamp("started");
        ASSERT_EQ(window->procedure()->phase(), RunPhase::Inserting)
            << window->noticeBanner()->text().toStdString();
        ASSERT_NE(rig(), nullptr);
    }

    void stamp(const char* what) {
        static const auto t0 = std::chrono::steady_clock::now();
        std::fprintf(stderr, "STAMP %8.3f s %s (samples %zu)\n",
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                     what, samples.size());
    }

    std::unique_ptr<MainWindow> window;
    std::vector<TelemetrySample> samples;
};

TEST_F(InsertionTest, TwoTipCorrectionsBringTheNeedleToTheTarget) {
    open(fastRig());
    // Every insertion is recorded without being asked: into a scratch folder here.
    const auto sessions =
        std::filesystem::temp_directory_path() /
        ("needlesteer-insertion-test-" + std::to_string(QCoreApplication::applicationPid()));
    std::filesystem::remove_all(sessions);
    window->procedure()->setSessionFolder(sessions);
    QSignalSpy saved(window->procedure(), &ProcedureController::sessionSaved);
    // The samples the console had when the insertion ended (its session closes in that same
    // tick; the held arm's telemetry that follows belongs to no session).
    std::size_t samples_at_end = 0;
    QObject::connect(window->procedure(), &ProcedureController::phaseChanged, window.get(),
                     [this, &samples_at_end](RunPhase phase, const QString&) {
                         if (phase == RunPhase::Done && samples_at_end == 0) {
                             samples_at_end = samples.size();
                         }
                     });
    const Eigen::Vector2d target(50.0, 95.0);
    drawScenario(target);
    planAndStart();
    EXPECT_EQ(view()->tool(), widgets::PlaneTool::TipCorrection);  // ready for the operator
    const double length = window->procedure()->currentPlan()->path_length_mm;

    QTRY_VERIFY_WITH_TIMEOUT(depth() > length / 3.0, 60000);
    correctTipWhereTheImageShowsIt();
    QTRY_VERIFY_WITH_TIMEOUT(depth() > 2.0 * length / 3.0, 60000);
    correctTipWhereTheImageShowsIt();
    EXPECT_EQ(window->procedure()->tipUpdates(), 2);
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Done ||
                                 window->procedure()->phase() == RunPhase::Faulted,
                             120000);
    ASSERT_EQ(window->procedure()->phase(), RunPhase::Done)
        << window->noticeBanner()->text().toStdString();

    EXPECT_GE(window->procedure()->replans(), 2);  // every correction replanned

    // The session: complete, every telemetry sample the console saw, both corrections, the
    // plan and each replan.
    QTRY_COMPARE_WITH_TIMEOUT(saved.count(), 1, 10000);
    EXPECT_TRUE(saved.at(0).at(1).toBool());
    const auto files = listSessionFiles(sessions);
    ASSERT_EQ(files.size(), 1U);
    {
        SessionReader session(files.front());
        EXPECT_EQ(session.info().state, SessionState::Complete);
        EXPECT_EQ(session.info().source, "console");
        ASSERT_GT(samples_at_end, 0U);
        EXPECT_EQ(session.telemetryCount(), samples_at_end);
        int tip_updates = 0, plans = 0;
        for (const SessionEvent& e : session.events()) {
            tip_updates += e.kind == EventKind::TipUpdate ? 1 : 0;
            plans += (e.kind == EventKind::Plan || e.kind == EventKind::Replan) ? 1 : 0;
        }
        EXPECT_EQ(tip_updates, 2);
        EXPECT_EQ(plans, 1 + window->procedure()->replans());
    }
    std::filesystem::remove_all(sessions);
    EXPECT_EQ(window->dutyCyclePlot()->markerCount(), 2);
    EXPECT_EQ(rig()->telemetryDropped(), 0u);
    const Configuration tip = *test::imageTip(*window);
    const double error = (tip.position - target).norm();
    std::printf("final error %.2f mm after %d corrections and %d replans, depth %.1f mm\n", error,
                window->procedure()->tipUpdates(), window->procedure()->replans(), depth());
    RecordProperty("final_error_mm", std::to_string(error));
    EXPECT_LT(error, 3.0);
    for (const TelemetrySample& s : samples) {
        ASSERT_EQ(s.fault_flags, 0u) << "at t = " << s.t_s;
    }
}

TEST_F(InsertionTest, EscapeStopsTheMotionWithinOneControlCycle) {
    RigConfig config;  // real time: the real-time loop thread at 1 kHz
    open(config);
    planAndStart();
    ASSERT_EQ(window->rigConfig().robot.simulation_speed, 1.0);
    // Wait until the needle is really moving: inserting and spinning.
    QTRY_VERIFY_WITH_TIMEOUT(!samples.empty() && samples.back().nu_mm_s > 0.0 && depth() > 0.2,
                             10000);
    stamp("moving");
    const std::uint64_t cycles_at_press = rig()->cyclesRun();
    QTest::keyClick(window.get(), Qt::Key_Escape);
    EXPECT_EQ(window->procedure()->phase(), RunPhase::Stopped);
    QTRY_VERIFY_WITH_TIMEOUT(samples.size() > cycles_at_press + 200, 10000);
    stamp("after stop");
    ASSERT_EQ(rig()->telemetryDropped(), 0u);  // sample i is cycle i
    // The cycle running at the press may have read its commands already; the next one
    // cannot have: from it on, no insertion and no spin.
    for (std::size_t i = cycles_at_press + 1; i < samples.size(); ++i) {
        ASSERT_EQ(samples[i].nu_mm_s, 0.0)
            << "cycle " << i << " (press at " << cycles_at_press << ")";
        ASSERT_EQ(samples[i].omega_rad_s, 0.0) << "cycle " << i;
        ASSERT_EQ(samples[i].fsm_state, DutyCycleState::Stop) << "cycle " << i;
    }
    const double depth_at_stop = samples[cycles_at_press + 1].insertion_depth_mm;
    EXPECT_NEAR(samples.back().insertion_depth_mm, depth_at_stop, 0.05);  // the arm holds
    // Space stops too (here: nothing more to stop, and nothing breaks), Resume continues.
    QTest::keyClick(window.get(), Qt::Key_Space);
    EXPECT_EQ(window->procedure()->phase(), RunPhase::Stopped);
    window->action("resume")->trigger();
    EXPECT_EQ(window->procedure()->phase(), RunPhase::Inserting);
    const std::size_t resumed_at = samples.size();
    QTRY_VERIFY_WITH_TIMEOUT(samples.size() > resumed_at + 100 && samples.back().nu_mm_s > 0.0,
                             10000);
}

}  // namespace
}  // namespace needlesteer::console
