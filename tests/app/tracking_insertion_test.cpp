#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include "app/console/main_window.h"
#include "core/session/session_files.h"
#include "core/session/session_reader.h"
#include "hw/robot/local_rig.h"
#include "tests/support/console_helpers.h"
#include "widgets/common/core_metatypes.h"

// The console's camera pipeline on the simulated rig: the simulated webcam films the phantom
// and the needle as it really is, the camera thread rectifies and tracks, and with automatic
// tracking on the tracked tip adapts the plan as an operator click would. The paper's
// example (tissue 12% less curved than identified, entry 2 degrees off) misses by about
// 6 mm open loop (docs/results.md); tracking must bring it to the target.
namespace needlesteer::console {
namespace {

class TrackingInsertionTest : public ::testing::Test {
  protected:
    void open(bool automatic, CameraStallPolicy stall = CameraStallPolicy::Pause) {
        QStandardPaths::setTestModeEnabled(true);
        RigConfig config;
        config.camera.stall_policy = stall;
        // The paper's duty cycling (360 deg/s, 1 mm per cycle) in simulated time x10; the
        // camera films at 30 fps of the wall clock, so a frame every 1/3 s of insertion.
        config.robot.simulation_speed = 10.0;
        config.camera.tip_tracking = automatic ? TipTracking::Automatic : TipTracking::Manual;
        window = std::make_unique<MainWindow>(composeConsole(config, QString()));
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        sessions =
            std::filesystem::temp_directory_path() /
            ("needlesteer-tracking-test-" + std::to_string(QCoreApplication::applicationPid()));
        std::filesystem::remove_all(sessions);
        window->procedure()->setSessionFolder(sessions);
        QObject::connect(window->procedure(), &ProcedureController::logMessage, window.get(),
                         [](LogLevel, const QString& text) {
                             std::fprintf(stderr, "LOG %s\n", text.toUtf8().constData());
                         });
    }
    void TearDown() override {
        if (window) {
            window->procedure()->stop();
            window->document()->markSaved(QString());
            window.reset();
        }
        std::filesystem::remove_all(sessions);
    }
    LocalRig* rig() const { return dynamic_cast<LocalRig*>(window->procedure()->rig()); }
    void insertToTheEnd() {
        QTRY_VERIFY_WITH_TIMEOUT(window->camera()->isOpen(), 20000);
        ASSERT_NO_FATAL_FAILURE(test::planAndStart(*window));
        QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Done ||
                                     window->procedure()->phase() == RunPhase::Faulted,
                                 180000);
        ASSERT_EQ(window->procedure()->phase(), RunPhase::Done)
            << window->noticeBanner()->text().toStdString();
    }
    double finalErrorOnTheImage() const {
        const Configuration tip = *test::imageTip(*window);
        return (tip.position - window->document()->scenario().target.position).norm();
    }

    std::unique_ptr<MainWindow> window;
    std::filesystem::path sessions;
};

TEST_F(TrackingInsertionTest, TheCameraShowsTheRectifiedPhantom) {
    open(false);
    QTRY_VERIFY_WITH_TIMEOUT(window->camera()->isOpen(), 20000);
    QTRY_VERIFY_WITH_TIMEOUT(window->planeView()->hasCameraFrame(), 5000);
    const auto& calibration = *window->camera()->calibration();
    // Calibrated from the chessboard, not the renderer's truth: a real but small error.
    EXPECT_GT(calibration.rms_error_mm, 0.0);
    EXPECT_LT(calibration.rms_error_mm, 0.2);
    EXPECT_EQ(calibration.image_size.width, 1280);
    EXPECT_EQ(calibration.image_size.height, 720);
    // Frames keep coming at the camera's rate.
    const auto before = window->camera()->framesReceived();
    QTest::qWait(1000);
    EXPECT_GE(window->camera()->framesReceived() - before, 15u);
    EXPECT_NE(window->procedurePanel()
                  ->valueText(QStringLiteral("camera"))
                  .indexOf(QStringLiteral("sim")),
              -1);
}

TEST_F(TrackingInsertionTest, AutomaticTrackingBringsTheNeedleToTheTarget) {
    open(true);
    QSignalSpy saved(window->procedure(), &ProcedureController::sessionSaved);
    ASSERT_TRUE(window->action("tracking")->isChecked());
    // Each tracked frame is tagged with the robot's depth at its exposure, which the camera
    // latency (50-150 ms of the wall clock, drawn per insertion, x10 simulated time) puts
    // behind the depth the robot has when the frame arrives.
    std::vector<double> lags_mm;
    // Once the tracker follows the needle it reads a region of the frame, which holds the tip
    // it finds there; the view shows the region.
    int in_region = 0, outside_region = 0, region_shown = 0;
    QObject::connect(window->camera(), &CameraPipeline::frameReady, window.get(),
                     [&](const ProcessedFrame& frame) {
                         const auto& latest = window->procedure()->supervisor().latestSample();
                         if (frame.tip_found && latest && frame.depth_mm > 5.0) {
                             lags_mm.push_back(latest->insertion_depth_mm - frame.depth_mm);
                         }
                         if (frame.tip_found && frame.tracker_region_mm) {
                             (frame.tracker_region_mm->contains(frame.tip.position)
                                  ? in_region
                                  : outside_region)++;
                         }
                         region_shown += window->planeView()->overlays().tracker_region ? 1 : 0;
                     });
    insertToTheEnd();
    std::printf("tracked tips inside the tracker's region: %d, outside: %d\n", in_region,
                outside_region);
    EXPECT_GT(in_region, 50);
    EXPECT_EQ(outside_region, 0);
    EXPECT_GT(region_shown, 50);
    ASSERT_GT(lags_mm.size(), 50u);
    std::nth_element(lags_mm.begin(), lags_mm.begin() + lags_mm.size() / 2, lags_mm.end());
    const double median_lag_mm = lags_mm[lags_mm.size() / 2];
    std::printf("median depth lag of a tracked frame at arrival: %.2f mm\n", median_lag_mm);
    // At least 50 ms x 10 of insertion behind (the tissue is entered at about 1 mm/s or
    // more): a prior taken at arrival would have no lag.
    EXPECT_GT(median_lag_mm, 0.2);
    const double error = finalErrorOnTheImage();
    std::printf("tracking: final error %.2f mm, %d tracked frames, %d replans\n", error,
                window->procedure()->trackedFrames(), window->procedure()->replans());
    RecordProperty("final_error_mm", std::to_string(error));
    EXPECT_GT(window->procedure()->trackedFrames(), 100);
    EXPECT_GE(window->procedure()->replans(), 1);
    EXPECT_LT(error, 2.0);  // open loop: about 6 mm
    // paper-single-arc's tissue curves 12% less than identified (0.0035 vs 0.004 /mm): the
    // console fits it from the tracked headings and plans with it, as the simulator does.
    std::printf("fitted curvature ratio %.3f\n", window->procedure()->curvatureRatio());
    EXPECT_GT(window->procedure()->curvatureRatio(), 0.80);
    EXPECT_LT(window->procedure()->curvatureRatio(), 0.95);
    const QString kappa = window->procedurePanel()->valueText(QStringLiteral("kappa"));
    EXPECT_NE(kappa.indexOf(QStringLiteral("of identified, fitted")), -1) << kappa.toStdString();

    // The session holds the camera frames and the tracked tips.
    QTRY_COMPARE_WITH_TIMEOUT(saved.count(), 1, 20000);
    const auto files = listSessionFiles(sessions);
    ASSERT_EQ(files.size(), 1U);
    SessionReader session(files.front());
    EXPECT_GT(session.frameCount(), 100u);
    const SessionSummary summary = session.summary();
    EXPECT_EQ(summary.telemetry_dropped, 0u);
    EXPECT_EQ(summary.events_dropped, 0u);
    // Frames may be dropped when the machine is overloaded (the recorder never makes the
    // camera wait); they are counted, never silently lost. On an idle machine: none.
    std::printf("frames recorded %llu, dropped %llu\n",
                static_cast<unsigned long long>(session.frameCount()),
                static_cast<unsigned long long>(summary.frames_dropped));
    int tracked = 0;
    for (const SessionEvent& e : session.events()) {
        if (e.kind == EventKind::TipUpdate &&
            e.payload_json.find("tracking") != std::string::npos) {
            ++tracked;
        }
    }
    EXPECT_EQ(tracked, window->procedure()->trackedFrames());
}

TEST_F(TrackingInsertionTest, WithTrackingOffTheTrackedTipIsOnlyShown) {
    open(false);
    widgets::registerCoreMetaTypes();
    QSignalSpy tracked(window->procedure(), &ProcedureController::trackedTip);
    QTRY_VERIFY_WITH_TIMEOUT(window->camera()->isOpen(), 20000);
    ASSERT_NO_FATAL_FAILURE(test::insertBeyond(*window, 30.0, 60000));
    EXPECT_GT(tracked.count(), 10);                   // the tracker runs and its tip is shown...
    EXPECT_EQ(window->procedure()->tipUpdates(), 0);  // ...but nothing is fed back
    EXPECT_EQ(window->procedure()->replans(), 0);
    EXPECT_NE(window->procedurePanel()
                  ->valueText(QStringLiteral("tracking"))
                  .indexOf(QStringLiteral("shown only")),
              -1);
    // Switching it on mid-insertion (Ctrl+T) feeds the next tracked tips back.
    QTest::keyClick(window.get(), Qt::Key_T, Qt::ControlModifier);
    EXPECT_TRUE(window->procedure()->automaticTracking());
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->tipUpdates() > 5, 10000);
}

TEST_F(TrackingInsertionTest, ACameraThatStopsSendingFramesPausesATrackedInsertion) {
    open(true);
    QTRY_VERIFY_WITH_TIMEOUT(window->camera()->isOpen(), 20000);
    ASSERT_NO_FATAL_FAILURE(test::planAndStart(*window));
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->trackedFrames() > 10, 20000);
    QElapsedTimer since_freeze;
    window->camera()->injectFrozenCamera(true);
    since_freeze.start();
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Paused, 5000);
    const qint64 detected_ms = since_freeze.elapsed();
    std::printf("camera stall detected after %lld ms\n", static_cast<long long>(detected_ms));
    const qint64 limit_ms = std::lround(ProcedurePolicy{}.camera_stall_s * 1000.0);
    EXPECT_GE(detected_ms, limit_ms - 100);   // not before the limit
    EXPECT_LT(detected_ms, limit_ms + 2500);  // + frames in flight, one step
    EXPECT_NE(window->noticeBanner()->text().indexOf(QStringLiteral("camera")), -1)
        << window->noticeBanner()->text().toStdString();
    // Paused means no motion: once the telemetry shows the stop (the GUI drains it behind the
    // control loop), the depth holds.
    QTRY_VERIFY_WITH_TIMEOUT(
        window->procedure()->digest().latest()->fsm_state == DutyCycleState::Stop &&
            window->procedure()->digest().latest()->nu_mm_s == 0.0,
        5000);
    QTest::qWait(200);
    const double held = window->procedure()->digest().latest()->insertion_depth_mm;
    QTest::qWait(500);
    EXPECT_NEAR(window->procedure()->digest().latest()->insertion_depth_mm, held, 0.05);
    // Frames back, Resume continues.
    window->camera()->injectFrozenCamera(false);
    window->action("resume")->trigger();
    EXPECT_EQ(window->procedure()->phase(), RunPhase::Inserting);
    const int tracked = window->procedure()->trackedFrames();
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->trackedFrames() > tracked + 5, 10000);
    EXPECT_EQ(window->procedure()->phase(), RunPhase::Inserting);
}

// Clicking on the image needs a live image too: a frozen camera pauses a manual insertion.
TEST_F(TrackingInsertionTest, AFrozenCameraPausesAManualInsertionToo) {
    open(false);
    QTRY_VERIFY_WITH_TIMEOUT(window->camera()->isOpen(), 20000);
    ASSERT_NO_FATAL_FAILURE(test::insertBeyond(*window, 1.0, 20000));
    window->camera()->injectFrozenCamera(true);
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->phase() == RunPhase::Paused, 5000);
    EXPECT_NE(window->noticeBanner()->text().indexOf(QStringLiteral("image is frozen")), -1)
        << window->noticeBanner()->text().toStdString();
    // Resume on a camera still frozen goes on on the model, without pausing again.
    window->action("resume")->trigger();
    const double resumed_at = window->procedure()->digest().latest()->insertion_depth_mm;
    QTRY_VERIFY_WITH_TIMEOUT(
        window->procedure()->digest().latest()->insertion_depth_mm > resumed_at + 0.5, 20000);
    EXPECT_EQ(window->procedure()->phase(), RunPhase::Inserting);
}

// camera.stall_policy "continue": the insertion goes on on the model, with a warning.
TEST_F(TrackingInsertionTest, WithTheContinuePolicyAFrozenCameraOnlyWarns) {
    open(true, CameraStallPolicy::Continue);
    QTRY_VERIFY_WITH_TIMEOUT(window->camera()->isOpen(), 20000);
    ASSERT_NO_FATAL_FAILURE(test::planAndStart(*window));
    QTRY_VERIFY_WITH_TIMEOUT(window->procedure()->trackedFrames() > 10, 20000);
    window->camera()->injectFrozenCamera(true);
    QTRY_COMPARE_WITH_TIMEOUT(window->noticeBanner()->currentKey(), QStringLiteral("camera-stall"),
                              5000);
    EXPECT_NE(window->noticeBanner()->text().indexOf(QStringLiteral("continues on the model")), -1)
        << window->noticeBanner()->text().toStdString();
    EXPECT_EQ(window->procedure()->phase(), RunPhase::Inserting);
    const double depth = window->procedure()->digest().latest()->insertion_depth_mm;
    QTRY_VERIFY_WITH_TIMEOUT(
        window->procedure()->digest().latest()->insertion_depth_mm > depth + 0.5, 20000);
    EXPECT_EQ(window->procedure()->phase(), RunPhase::Inserting);
}

}  // namespace
}  // namespace needlesteer::console
