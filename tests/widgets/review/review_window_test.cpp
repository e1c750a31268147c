#include "widgets/review/review_window.h"

#include <gtest/gtest.h>
#include <QApplication>
#include <QTest>

#include <opencv2/imgproc.hpp>

#include "core/common/angles.h"
#include "core/session/event_payloads.h"
#include "core/session/frame_codec.h"
#include "core/session/session_writer.h"
#include "tests/core/session/session_test_support.h"
#include "widgets/review/review_chart.h"
#include "widgets/review/review_event_list.h"
#include "widgets/review/review_frame_view.h"
#include "widgets/review/review_timeline.h"
#include "widgets/review/session_summary_view.h"

// The review mode opened offscreen on a recorded session, driven through its own clock and
// buttons: the frame shown and the plots' cursors must match the replay instant.
namespace needlesteer::review {
namespace {

using test::makeFrame;
using test::makeSample;
using test::needleLength;
using test::ScratchDir;

constexpr int kSamples = 3000;  // 3 s at 1 kHz
constexpr int kFrames = 90;     // 3 s at 30 fps

std::filesystem::path recordSession(const ScratchDir& dir) {
    const auto file = dir / "review.nsession.sqlite";
    SessionSetup setup;
    setup.scenario_name = "review-test";
    setup.scenario_json = R"({"workspace": {"rect": [0, 0, 80, 45]},
        "obstacles": [{"id": "o", "circle": {"center": [40, 30], "radius": 4}}],
        "entry": {"position": [40, 2], "angle_deg": 90},
        "target": {"position": [45, 40], "radius_mm": 1}})";
    setup.pixels_per_mm = 4.0;  // 320x180 frames over 80x45 mm
    SessionWriter writer(file, setup);
    for (int i = 0; i < kSamples; ++i) {
        writer.writeTelemetry(makeSample(i));
    }
    for (int f = 0; f < kFrames; ++f) {
        writer.writeFrame(encodeFrame(makeFrame(f), f / 30.0, 100 + f, 90));
    }
    RecordedPlan plan;
    plan.plan_id = 1;
    plan.reason = "initial";
    plan.arcs.push_back({Configuration{{40.0, 2.0}, kPi / 2}, 0.004, 40.0});
    writer.writeEvent(planEvent(0.0, plan, false));
    writer.writeEvent(runEvent(0.05, EventKind::Start, "operator"));
    writer.writeEvent(tipUpdateEvent(1.2, Configuration{{41.0, 20.0}, 1.5}, "operator"));
    plan.plan_id = 2;
    plan.reason = "tip update";
    writer.writeEvent(planEvent(1.21, plan, true));
    writer.writeEvent(logEvent(1.5, "info", "not listed"));
    writer.writeEvent(faultEvent(2.5, "following_error", "joint 3 behind"));
    writer.writeEvent(runEvent(2.9, EventKind::Stop, "fault", 1.4));
    writer.finish(SessionOutcome{"fault", 1.4}, RecordingCounts{kSamples, kFrames, 7, 0, 0, 0});
    return file;
}

// The frame index the picture on screen shows, read from the picture itself (the needle's
// length encodes it).
int pictureIndex(const QImage& shown) {
    QImage rgb = shown.convertToFormat(QImage::Format_BGR888);
    const cv::Mat view(rgb.height(), rgb.width(), CV_8UC3, rgb.bits(),
                       static_cast<std::size_t>(rgb.bytesPerLine()));
    // Needle lengths 10 + (7 f mod 160) are distinct for every f < 160: the nearest one
    // names the frame.
    const int length = needleLength(view);
    int best = -1;
    int best_difference = 1000;
    for (int f = 0; f < kFrames; ++f) {
        const int difference = std::abs(needleLength(makeFrame(f)) - length);
        if (difference < best_difference) {
            best = f;
            best_difference = difference;
        }
    }
    return best_difference == 0 ? best : -1;
}

class ReviewWindowTest : public ::testing::Test {
  protected:
    void SetUp() override {
        window_ = std::make_unique<ReviewWindow>(
            std::make_unique<SessionReplay>(recordSession(dir_)), clock_);
        window_->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    }

    ScratchDir dir_;
    ReplayClock clock_;  // injected: the test is the only one moving it
    std::unique_ptr<ReviewWindow> window_;
};

TEST_F(ReviewWindowTest, SeekShowsTheFrameAndCursorsOfThatInstant) {
    clock_.seek(1.0);
    const ReviewFrameView* view = window_->frameView();
    ASSERT_TRUE(view->shownFrameIndex().has_value());
    EXPECT_EQ(*view->shownFrameIndex(), 130);  // frame 30 of the camera, captured at 1.0 s
    EXPECT_DOUBLE_EQ(*view->shownFrameTime(), 1.0);
    EXPECT_EQ(pictureIndex(view->picture()), 30);
    EXPECT_DOUBLE_EQ(window_->dutyCycleChart()->cursorTime(), 1.0);
    EXPECT_DOUBLE_EQ(window_->errorChart()->cursorTime(), 1.0);

    // Between two frames the earlier one stays on screen; the cursors follow the instant.
    clock_.seek(1.05);
    EXPECT_EQ(*view->shownFrameIndex(), 131);
    EXPECT_EQ(pictureIndex(view->picture()), 31);
    EXPECT_DOUBLE_EQ(window_->errorChart()->cursorTime(), 1.05);
    EXPECT_NE(window_->timeline()->timeText().indexOf("1.050 / 2.999 s"), -1)
        << window_->timeline()->timeText().toStdString();
}

TEST_F(ReviewWindowTest, StepButtonsMoveOneFrameAndPause) {
    clock_.seek(1.0);
    clock_.play();
    QTest::mouseClick(window_->timeline()->stepForwardButton(), Qt::LeftButton);
    EXPECT_FALSE(clock_.playing());
    EXPECT_DOUBLE_EQ(clock_.time(), 31 / 30.0);
    EXPECT_EQ(*window_->frameView()->shownFrameIndex(), 131);
    EXPECT_EQ(pictureIndex(window_->frameView()->picture()), 31);
    EXPECT_DOUBLE_EQ(window_->dutyCycleChart()->cursorTime(), 31 / 30.0);
    QTest::mouseClick(window_->timeline()->stepBackButton(), Qt::LeftButton);
    QTest::mouseClick(window_->timeline()->stepBackButton(), Qt::LeftButton);
    EXPECT_DOUBLE_EQ(clock_.time(), 29 / 30.0);
    EXPECT_EQ(pictureIndex(window_->frameView()->picture()), 29);
}

TEST_F(ReviewWindowTest, PlayingAdvancesAtTheChosenSpeedAndStopsAtTheEnd) {
    clock_.seek(0.5);
    window_->timeline()->speedBox()->setCurrentIndex(
        window_->timeline()->speedBox()->findData(2.0));
    EXPECT_DOUBLE_EQ(clock_.speed(), 2.0);
    QTest::mouseClick(window_->timeline()->playButton(), Qt::LeftButton);
    ASSERT_TRUE(clock_.playing());
    clock_.advance(0.25);  // a quarter second of wall time at 2x
    EXPECT_DOUBLE_EQ(clock_.time(), 1.0);
    EXPECT_EQ(*window_->frameView()->shownFrameIndex(), 130);
    clock_.advance(10.0);
    EXPECT_DOUBLE_EQ(clock_.time(), 2.999);
    EXPECT_FALSE(clock_.playing());
    EXPECT_EQ(*window_->frameView()->shownFrameIndex(), 100 + kFrames - 1);
}

TEST_F(ReviewWindowTest, TheEventListJumpsToUpdatesReplansAndFaults) {
    ReviewEventList* events = window_->eventList();
    EXPECT_EQ(events->rowCount(), 6);  // the log line is not listed
    clock_.seek(0.5);
    QTest::mouseClick(events->nextButton(), Qt::LeftButton);
    EXPECT_DOUBLE_EQ(clock_.time(), 1.2);  // the operator's tip update
    EXPECT_EQ(events->currentRow(), 2);
    QTest::mouseClick(events->nextButton(), Qt::LeftButton);
    EXPECT_DOUBLE_EQ(clock_.time(), 1.21);  // its replan
    QTest::mouseClick(events->nextButton(), Qt::LeftButton);
    EXPECT_DOUBLE_EQ(clock_.time(), 2.5);  // the fault
    EXPECT_EQ(*window_->frameView()->shownFrameIndex(), 175);
    EXPECT_DOUBLE_EQ(window_->errorChart()->cursorTime(), 2.5);
    QTest::mouseClick(events->previousButton(), Qt::LeftButton);
    EXPECT_DOUBLE_EQ(clock_.time(), 1.21);
    // Clicking a row seeks there too.
    QListWidget* list = events->list();
    const QRect first = list->visualItemRect(list->item(0));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, first.center());
    EXPECT_DOUBLE_EQ(clock_.time(), 0.0);
}

TEST_F(ReviewWindowTest, SummaryAndPlotsDescribeTheSession) {
    const QString summary = window_->summaryView()->text();
    EXPECT_NE(summary.indexOf("state: complete"), -1) << summary.toStdString();
    EXPECT_NE(summary.indexOf("final error: 1.40 mm"), -1) << summary.toStdString();
    EXPECT_NE(summary.indexOf("updates: 1 (1 by the operator)"), -1);
    EXPECT_NE(summary.indexOf("replans: 1"), -1);
    EXPECT_NE(summary.indexOf("faults: 1"), -1);
    EXPECT_NE(summary.indexOf("duration: 3.0 s"), -1);
    EXPECT_EQ(window_->dutyCycleChart()->seriesCount(), 2);
    EXPECT_EQ(window_->errorChart()->seriesCount(), 4);
    EXPECT_EQ(window_->dutyCycleChart()->markerCount(), 1);  // the tip update of Fig. 9
}

TEST(ReviewWithoutVideo, TheOverlayIsDrawnAndTheViewSaysWhy) {
    ScratchDir dir;
    const auto file = dir / "novideo.nsession.sqlite";
    {
        SessionSetup setup;
        setup.scenario_json = R"({"workspace": {"rect": [0, 0, 100, 150]},
            "entry": {"position": [40, 5], "angle_deg": 90},
            "target": {"position": [60, 125], "radius_mm": 1}})";
        SessionWriter writer(file, setup);
        for (int i = 0; i < 100; ++i) {
            writer.writeTelemetry(makeSample(i));
        }
        writer.finish(SessionOutcome{}, RecordingCounts{});
    }
    ReplayClock clock;
    ReviewWindow window(std::make_unique<SessionReplay>(file), clock);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    clock.seek(0.05);
    EXPECT_FALSE(window.frameView()->shownFrameIndex().has_value());
    EXPECT_NE(window.frameView()->note().indexOf("no video"), -1);
    EXPECT_DOUBLE_EQ(window.dutyCycleChart()->cursorTime(), 0.05);
    const QImage drawn = window.frameView()->grab().toImage();
    EXPECT_FALSE(drawn.isNull());
}

}  // namespace
}  // namespace needlesteer::review

namespace needlesteer::review {
namespace {

TEST(ReviewEventText, AClickFromBeforeTheStartSaysHowLongBefore) {
    const SessionEvent kept = beforeStart(
        toolEvent(3.0, EventKind::Click, "Target", "place target", Eigen::Vector2d(50, 95)), 12.34);
    EXPECT_EQ(kept.t_s, 0.0);
    EXPECT_EQ(describeEvent(kept).toStdString(),
              "    0.000 s  click: Target place target (12.3 s before the start)");
    const SessionEvent now = toolEvent(3.0, EventKind::ToolEdit, "undo", "undo: Set target");
    EXPECT_EQ(describeEvent(now).toStdString(), "    3.000 s  tool edit: undo undo: Set target");
}

}  // namespace
}  // namespace needlesteer::review
