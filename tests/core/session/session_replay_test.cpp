#include "core/session/session_replay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "core/common/angles.h"
#include "core/session/event_payloads.h"
#include "core/session/frame_codec.h"
#include "core/session/session_error.h"
#include "core/session/session_writer.h"
#include "tests/core/session/session_test_support.h"

namespace needlesteer {
namespace {

using test::makeFrame;
using test::makeSample;
using test::needleLength;
using test::ScratchDir;

constexpr int kSamples = 3000;
constexpr int kFrames = 90;

RecordedPlan plan(std::uint64_t id, double length) {
    RecordedPlan p;
    p.plan_id = id;
    p.arcs.push_back({Configuration{{40.0, 5.0}, kPi / 2}, 0.004, length});
    return p;
}

std::filesystem::path writeSession(const ScratchDir& dir) {
    const auto file = dir / "replay.nsession.sqlite";
    SessionSetup setup;
    setup.scenario_json = R"({"workspace": {"rect": [0, 0, 100, 150]},
        "entry": {"position": [40, 5], "angle_deg": 90},
        "target": {"position": [60, 125], "radius_mm": 1}})";
    SessionWriter writer(file, setup);
    for (int i = 0; i < kSamples; ++i) {
        writer.writeTelemetry(makeSample(i));
    }
    for (int f = 0; f < kFrames; ++f) {
        writer.writeFrame(encodeFrame(makeFrame(f), f / 30.0, f, 90));
    }
    writer.writeEvent(planEvent(0.0, plan(1, 120.0), false));
    writer.writeEvent(tipUpdateEvent(1.45, Configuration{{41.0, 60.0}, 1.5}, "operator"));
    writer.writeEvent(planEvent(1.5, plan(2, 70.0), true));
    writer.writeEvent(targetChangeEvent(2.0, Target{{65.0, 120.0}, 1.0}));
    writer.finish(SessionOutcome{}, RecordingCounts{});
    return file;
}

TEST(SessionReplay, FindsTheFrameOnScreenAndStepsFrameByFrame) {
    ScratchDir dir;
    SessionReplay replay(writeSession(dir));
    ASSERT_EQ(replay.frames().size(), static_cast<std::size_t>(kFrames));
    EXPECT_EQ(replay.frameIndexAt(1.0).value(), 30U);
    EXPECT_EQ(replay.frameIndexAt(std::nextafter(1.0, 0.0)).value(), 29U);
    EXPECT_EQ(replay.frameIndexAt(-3.0).value(), 0U);
    EXPECT_EQ(replay.frameIndexAt(100.0).value(), 89U);
    EXPECT_DOUBLE_EQ(replay.nextFrameTime(1.0).value(), 31 / 30.0);
    EXPECT_DOUBLE_EQ(replay.nextFrameTime(1.01).value(), 31 / 30.0);
    EXPECT_DOUBLE_EQ(replay.previousFrameTime(1.01).value(), 29 / 30.0);
    EXPECT_DOUBLE_EQ(replay.nextFrameTime(-1.0).value(), 0.0);
    EXPECT_FALSE(replay.previousFrameTime(0.0).has_value());
    EXPECT_FALSE(replay.nextFrameTime(89 / 30.0).has_value());
    const cv::Mat picture = replay.frameImage(10);
    ASSERT_FALSE(picture.empty());
    EXPECT_NEAR(needleLength(picture), needleLength(makeFrame(10)), 1);
    EXPECT_TRUE(replay.frameImage(kFrames).empty());
    EXPECT_DOUBLE_EQ(replay.sampleAt(1.2345)->t_s, 1.234);
    EXPECT_TRUE(replay.lastError().empty());
}

TEST(SessionReplay, PlansAndSceneInForceAtAnInstant) {
    ScratchDir dir;
    SessionReplay replay(writeSession(dir));
    EXPECT_EQ(replay.plansUpTo(1.0).size(), 1U);
    const auto plans = replay.plansUpTo(1.6);
    ASSERT_EQ(plans.size(), 2U);
    EXPECT_EQ(plans.back().plan_id, 2U);
    EXPECT_DOUBLE_EQ(plans.back().arcs[0].length_mm, 70.0);
    ASSERT_TRUE(replay.sceneAt(0.0).valid);
    EXPECT_DOUBLE_EQ(replay.sceneAt(1.9).target.position.x(), 60.0);
    EXPECT_DOUBLE_EQ(replay.sceneAt(2.1).target.position.x(), 65.0);
    EXPECT_EQ(replay.summary().replans, 1);
    EXPECT_DOUBLE_EQ(replay.startTime(), 0.0);
    EXPECT_DOUBLE_EQ(replay.endTime(), 2.999);
}

TEST(SessionReplay, PlotSeriesAreDecimatedButKeepEveryExtreme) {
    ScratchDir dir;
    SessionReplay replay(writeSession(dir), /*plot_buckets=*/100);
    const auto& plots = replay.plots();
    ASSERT_EQ(plots.size(), 6U);
    EXPECT_EQ(plots[0].name, "DC reference");
    EXPECT_EQ(plots[3].name, "x error");
    EXPECT_EQ(plots[3].unit, "mm");
    double x_min = 1e9, x_max = -1e9, beta_max = -1e9;
    for (int i = 0; i < kSamples; ++i) {
        const TelemetrySample s = makeSample(i);
        x_min = std::min(x_min, s.task_error[1] * 1000.0);
        x_max = std::max(x_max, s.task_error[1] * 1000.0);
        beta_max = std::max(beta_max, radToDeg(s.task_error[0]));
    }
    for (const PlotSeries& series : plots) {
        EXPECT_LE(series.t_s.size(), 200U) << series.name;
        EXPECT_GE(series.t_s.size(), 100U) << series.name;
        EXPECT_TRUE(std::is_sorted(series.t_s.begin(), series.t_s.end())) << series.name;
    }
    const auto& x = plots[3].value;
    EXPECT_DOUBLE_EQ(*std::min_element(x.begin(), x.end()), x_min);
    EXPECT_DOUBLE_EQ(*std::max_element(x.begin(), x.end()), x_max);
    EXPECT_DOUBLE_EQ(*std::max_element(plots[2].value.begin(), plots[2].value.end()), beta_max);
    // omega switches between 0 and one turn per second: both levels survive decimation.
    const auto& omega = plots[1].value;
    EXPECT_DOUBLE_EQ(*std::min_element(omega.begin(), omega.end()), 0.0);
    EXPECT_DOUBLE_EQ(*std::max_element(omega.begin(), omega.end()), 6.283185307179586);
}

TEST(SessionReplay, AnUnreviewableFileIsRefusedWithTheReason) {
    ScratchDir dir;
    const auto file = dir / "junk.nsession.sqlite";
    { std::ofstream(file) << "junk"; }
    try {
        SessionReplay replay(file);
        FAIL() << "a junk file was opened for review";
    } catch (const SessionError& e) {
        EXPECT_NE(std::string(e.what()).find("junk.nsession.sqlite"), std::string::npos);
    }
}

}  // namespace
}  // namespace needlesteer
