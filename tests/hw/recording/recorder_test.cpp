#include "hw/recording/recorder.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/session/event_payloads.h"
#include "core/session/frame_codec.h"
#include "core/session/session_error.h"
#include "core/session/session_reader.h"
#include "tests/core/session/session_test_support.h"

namespace needlesteer {
namespace {

using test::makeFrame;
using test::makeSample;
using test::needleLength;
using test::ScratchDir;

SessionSetup setup() {
    SessionSetup s;
    s.source = "test";
    s.scenario_name = "recorder-test";
    s.scenario_json = R"({"format": "needlesteer.scenario/1", "name": "recorder-test"})";
    return s;
}

// A recorder that never wakes by itself during the test: what it holds is exactly what was
// pushed, until stop() drains it.
RecorderSettings asleep() {
    RecorderSettings s;
    s.wake_period_s = 60.0;
    s.batch_interval_s = 60.0;
    return s;
}

TEST(Recorder, RecordsEveryStreamFromItsProducerThreads) {
    ScratchDir dir;
    const auto file = dir / "run.nsession.sqlite";
    constexpr int kSamples = 6000;  // 6 s at 1 kHz
    constexpr int kFrames = 180;    // 6 s at 30 fps
    constexpr int kEvents = 50;
    RecorderSettings settings;
    settings.batch_interval_s = 0.05;
    settings.wake_period_s = 0.002;
    // Queues larger than the whole test's data: this test is about every item arriving from
    // concurrent producers, the drop policy is tested below.
    settings.max_pending_frames = kFrames;
    settings.max_pending_events = kEvents;
    static_assert(kSamples < Recorder::kTelemetryCapacity);
    RecorderStats final_stats;
    {
        Recorder recorder(file, setup(), settings);
        // Producers faster than real time, concurrent with the recorder's draining.
        std::thread control([&] {
            for (int i = 0; i < kSamples; ++i) {
                ASSERT_TRUE(recorder.pushTelemetry(makeSample(i)));
                if (i % 64 == 0) {
                    std::this_thread::sleep_for(std::chrono::microseconds(200));
                }
            }
        });
        std::thread camera([&] {
            for (int f = 0; f < kFrames; ++f) {
                ASSERT_TRUE(recorder.pushFrame(makeFrame(f), f / 30.0, f));
            }
        });
        std::thread gui([&] {
            for (int e = 0; e < kEvents; ++e) {
                ASSERT_TRUE(
                    recorder.pushEvent(logEvent(e * 0.1, "info", "line " + std::to_string(e))));
            }
        });
        control.join();
        camera.join();
        gui.join();
        recorder.setOutcome(SessionOutcome{"end of plan", 1.25});
        recorder.stop();
        final_stats = recorder.stats();
    }
    EXPECT_FALSE(final_stats.failed) << final_stats.error;
    EXPECT_EQ(final_stats.telemetry_dropped, 0U);
    EXPECT_EQ(final_stats.frames_dropped, 0U);
    EXPECT_EQ(final_stats.events_dropped, 0U);
    EXPECT_EQ(final_stats.telemetry_committed, static_cast<std::uint64_t>(kSamples));
    EXPECT_GE(final_stats.batches, 2U);

    SessionReader reader(file, /*verify=*/true);
    EXPECT_EQ(reader.info().state, SessionState::Complete);
    EXPECT_EQ(reader.info().end_reason, "end of plan");
    const auto samples = reader.telemetry();
    ASSERT_EQ(samples.size(), static_cast<std::size_t>(kSamples));
    for (int i = 0; i < kSamples; i += 97) {
        EXPECT_DOUBLE_EQ(samples[static_cast<std::size_t>(i)].t_s, makeSample(i).t_s);
        EXPECT_DOUBLE_EQ(samples[static_cast<std::size_t>(i)].measured_tip_y_mm,
                         makeSample(i).measured_tip_y_mm);
    }
    const auto frames = reader.frameIndex();
    ASSERT_EQ(frames.size(), static_cast<std::size_t>(kFrames));
    const cv::Mat f77 = decodeFrame(*reader.frameAt(77 / 30.0));
    EXPECT_NEAR(needleLength(f77), needleLength(makeFrame(77)), 1);

    // makeSample's fault flags change every sample whose index mod 3 is 2 or 0: those
    // transitions become fault events, besides the 50 log lines.
    const SessionSummary summary = reader.summary();
    int expected_faults = 0;
    for (int i = 1; i < kSamples; ++i) {
        expected_faults += makeSample(i).fault_flags != makeSample(i - 1).fault_flags ? 1 : 0;
    }
    EXPECT_EQ(summary.faults, expected_faults);
    EXPECT_EQ(summary.events, static_cast<std::uint64_t>(kEvents + expected_faults));
    EXPECT_EQ(summary.telemetry_dropped, 0U);
}

TEST(Recorder, AFullFrameQueueDropsAndCountsInsteadOfWaiting) {
    ScratchDir dir;
    const auto file = dir / "drops.nsession.sqlite";
    RecorderSettings settings = asleep();
    settings.max_pending_frames = 2;
    settings.max_pending_events = 3;
    {
        Recorder recorder(file, setup(), settings);
        int accepted = 0;
        for (int f = 0; f < 10; ++f) {
            accepted += recorder.pushFrame(makeFrame(f), f / 30.0, f) ? 1 : 0;
        }
        for (int e = 0; e < 5; ++e) {
            accepted += recorder.pushEvent(logEvent(0.0, "info", "x")) ? 1 : 0;
        }
        EXPECT_EQ(accepted, 5);
        EXPECT_EQ(recorder.stats().frames_dropped, 8U);
        EXPECT_EQ(recorder.stats().events_dropped, 2U);
    }
    SessionReader reader(file);
    EXPECT_EQ(reader.frameIndex().size(), 2U);
    EXPECT_EQ(reader.events().size(), 3U);
    const SessionSummary s = reader.summary();
    EXPECT_EQ(s.frames_dropped, 8U);
    EXPECT_EQ(s.events_dropped, 2U);
}

TEST(Recorder, AFullTelemetryChannelDropsTheNewestAndKeepsTheRest) {
    ScratchDir dir;
    const auto file = dir / "full.nsession.sqlite";
    Recorder recorder(file, setup(), asleep());
    const std::size_t usable = Recorder::kTelemetryCapacity - 1;
    std::size_t accepted = 0;
    for (std::size_t i = 0; i < usable + 100; ++i) {
        accepted += recorder.pushTelemetry(makeSample(static_cast<int>(i))) ? 1 : 0;
    }
    EXPECT_EQ(accepted, usable);
    EXPECT_EQ(recorder.stats().telemetry_dropped, 100U);
    recorder.stop();
    EXPECT_EQ(recorder.stats().telemetry_written, usable);
    SessionReader reader(file);
    EXPECT_EQ(reader.telemetryCount(), usable);
    EXPECT_DOUBLE_EQ(reader.telemetryAt(1e9)->t_s, makeSample(static_cast<int>(usable - 1)).t_s);
    EXPECT_EQ(reader.summary().telemetry_dropped, 100U);
}

TEST(Recorder, AnUnusableImageIsADroppedFrameWithALogLine) {
    ScratchDir dir;
    const auto file = dir / "bad.nsession.sqlite";
    {
        Recorder recorder(file, setup(), asleep());
        EXPECT_TRUE(recorder.pushFrame(cv::Mat(8, 8, CV_32FC1), 0.5, 7));
        EXPECT_TRUE(recorder.pushFrame(makeFrame(1), 0.6, 8));
        recorder.stop();
        EXPECT_EQ(recorder.stats().frames_dropped, 1U);
        EXPECT_EQ(recorder.stats().frames_written, 1U);
    }
    SessionReader reader(file);
    ASSERT_EQ(reader.frameIndex().size(), 1U);
    EXPECT_EQ(reader.frameIndex()[0].frame_index, 8);
    const auto events = reader.events();
    ASSERT_EQ(events.size(), 1U);
    EXPECT_EQ(events[0].kind, EventKind::Log);
    EXPECT_NE(events[0].payload_json.find("frame not recorded"), std::string::npos);
}

TEST(Recorder, BatchesAreCommittedWhileRecording) {
    ScratchDir dir;
    const auto file = dir / "live.nsession.sqlite";
    RecorderSettings settings;
    settings.batch_interval_s = 0.02;
    settings.wake_period_s = 0.005;
    Recorder recorder(file, setup(), settings);
    for (int i = 0; i < 500; ++i) {
        ASSERT_TRUE(recorder.pushTelemetry(makeSample(i)));
    }
    // Wait (bounded) for the recorder to commit them; a reader then sees them while the
    // session is still being recorded.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (recorder.stats().telemetry_committed < 500 &&
           std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_EQ(recorder.stats().telemetry_committed, 500U);
    SessionReader live(file);
    EXPECT_EQ(live.info().state, SessionState::Recording);
    EXPECT_EQ(live.telemetryCount(), 500U);
    // Stopping while the reader still has the file open: the session still closes cleanly.
    recorder.stop();
    EXPECT_FALSE(recorder.stats().failed) << recorder.stats().error;
    EXPECT_EQ(SessionReader(file).info().state, SessionState::Complete);
    EXPECT_EQ(live.telemetryCount(), 500U);
}

TEST(Recorder, RefusesAFileThatExistsAndStopsTwiceSafely) {
    ScratchDir dir;
    const auto file = dir / "twice.nsession.sqlite";
    Recorder recorder(file, setup(), asleep());
    EXPECT_THROW(Recorder(file, setup(), asleep()), SessionError);
    recorder.stop();
    recorder.stop();
    EXPECT_FALSE(recorder.pushEvent(logEvent(0.0, "info", "after stop")));
}

}  // namespace
}  // namespace needlesteer
