#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/common/version.h"
#include "core/session/event_payloads.h"
#include "core/session/frame_codec.h"
#include "core/session/session_error.h"
#include "core/session/session_reader.h"
#include "core/session/session_writer.h"
#include "core/session/telemetry_columns.h"
#include "tests/core/session/session_test_support.h"

namespace needlesteer {
namespace {

using test::makeFrame;
using test::makeSample;
using test::needleLength;
using test::ScratchDir;

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

SessionSetup exampleSetup() {
    SessionSetup setup;
    setup.source = "test";
    setup.scenario_name = "paper-single-arc";
    setup.scenario_json = readText(std::filesystem::path(NEEDLESTEER_SOURCE_DIR) /
                                   "resources/scenarios/paper-single-arc.json");
    setup.calibration_json = R"({"format": "needlesteer.calibration/1", "rms_mm": 0.08})";
    setup.pixels_per_mm = 4.0;
    setup.control_rate_hz = 1000.0;
    return setup;
}

void expectSameSample(const TelemetrySample& a, const TelemetrySample& b) {
    // Every column, by the table that drives the writer: a field left out of the table or
    // stored in the wrong column fails here with its name.
    for (const auto& column : telemetryColumns()) {
        EXPECT_DOUBLE_EQ(column.get(a), column.get(b)) << column.name;
    }
    // And the struct itself, field by field, for fields the table could have missed.
    EXPECT_EQ(a.t_s, b.t_s);
    EXPECT_EQ(a.joint_measured, b.joint_measured);
    EXPECT_EQ(a.joint_commanded, b.joint_commanded);
    EXPECT_EQ(a.task_value, b.task_value);
    EXPECT_EQ(a.task_error, b.task_error);
    EXPECT_EQ(a.fsm_state, b.fsm_state);
    EXPECT_EQ(a.dc_reference, b.dc_reference);
    EXPECT_EQ(a.direction, b.direction);
    EXPECT_EQ(a.omega_rad_s, b.omega_rad_s);
    EXPECT_EQ(a.nu_mm_s, b.nu_mm_s);
    EXPECT_EQ(a.insertion_depth_mm, b.insertion_depth_mm);
    EXPECT_EQ(a.model_tip_x_mm, b.model_tip_x_mm);
    EXPECT_EQ(a.model_tip_y_mm, b.model_tip_y_mm);
    EXPECT_EQ(a.model_tip_angle_rad, b.model_tip_angle_rad);
    EXPECT_EQ(a.measured_tip_valid, b.measured_tip_valid);
    EXPECT_EQ(a.measured_tip_x_mm, b.measured_tip_x_mm);
    EXPECT_EQ(a.measured_tip_y_mm, b.measured_tip_y_mm);
    EXPECT_EQ(a.measured_tip_angle_rad, b.measured_tip_angle_rad);
    EXPECT_EQ(a.cycle_work_us, b.cycle_work_us);
    EXPECT_EQ(a.wake_latency_us, b.wake_latency_us);
    EXPECT_EQ(a.fault_flags, b.fault_flags);
}

RecordedPlan examplePlan(std::uint64_t id) {
    RecordedPlan plan;
    plan.plan_id = id;
    plan.reason = id == 1 ? "initial" : "tip update";
    plan.planning_time_ms = 12.5;
    Configuration start;
    start.position = {40.0, 5.0};
    start.angle_rad = 1.5707963267948966;
    plan.arcs.push_back({start, 0.003, 60.0});
    plan.arcs.push_back({start, -0.002, 40.0});
    plan.schedule.plan_id = id;
    plan.schedule.count = 2;
    plan.schedule.segments[0] = {0.0, 60.0, 0.25, 1};
    plan.schedule.segments[1] = {60.0, 100.0, 0.5, -1};
    return plan;
}

// Writes a 2 s session: 2000 samples, 60 frames at 30 fps, and one event of each kind.
void writeExampleSession(const std::filesystem::path& file) {
    SessionWriter writer(file, exampleSetup());
    RecordingCounts counts;
    for (int i = 0; i < 2000; ++i) {
        writer.writeTelemetry(makeSample(i));
        ++counts.telemetry;
        if (i % 500 == 499) {
            writer.commitBatch(counts);
        }
    }
    for (int f = 0; f < 60; ++f) {
        writer.writeFrame(encodeFrame(makeFrame(f), f / 30.0, 1000 + f, 90));
        ++counts.frames;
    }
    Configuration tip;
    tip.position = {41.0, 30.0};
    tip.angle_rad = 1.5;
    const std::vector<SessionEvent> events = {
        toolEvent(0.0, EventKind::Click, "target", "set", Eigen::Vector2d(60.0, 125.0)),
        toolEvent(0.01, EventKind::ToolEdit, "obstacle", "add"),
        planEvent(0.05, examplePlan(1), false),
        runEvent(0.1, EventKind::Start, "operator"),
        tipUpdateEvent(0.5, tip, "operator"),
        planEvent(0.52, examplePlan(2), true),
        tipUpdateEvent(0.9, tip, "tracking"),
        planEvent(0.91, examplePlan(3), true),
        runEvent(1.0, EventKind::Pause, "operator"),
        runEvent(1.1, EventKind::Resume, "operator"),
        faultEvent(1.2, "camera_stall", "no frame for 0.5 s"),
        logEvent(1.3, "info", "hello"),
        workspaceChangeEvent(1.4, Workspace::rect(0, 0, 90, 140), {}, 1.0),
        targetChangeEvent(1.5, Target{{62.0, 120.0}, 1.5}),
        runEvent(1.999, EventKind::Stop, "end of plan", 2.75),
    };
    for (const auto& e : events) {
        writer.writeEvent(e);
        ++counts.events;
    }
    writer.finish(SessionOutcome{"end of plan", 2.75}, counts);
}

TEST(SessionRoundTrip, EveryTelemetryFieldComesBackExactly) {
    ScratchDir dir;
    const auto file = dir / "a.nsession.sqlite";
    writeExampleSession(file);
    SessionReader reader(file, /*verify=*/true);
    const auto samples = reader.telemetry();
    ASSERT_EQ(samples.size(), 2000U);
    for (int i = 0; i < 2000; ++i) {
        expectSameSample(samples[static_cast<std::size_t>(i)], makeSample(i));
    }
}

TEST(SessionRoundTrip, TelemetryByTimeRangeAndAtAnInstant) {
    ScratchDir dir;
    const auto file = dir / "a.nsession.sqlite";
    writeExampleSession(file);
    SessionReader reader(file);
    const auto window = reader.telemetry(0.5, 0.6);
    ASSERT_EQ(window.size(), 101U);  // 0.500 .. 0.600 inclusive at 1 kHz
    EXPECT_DOUBLE_EQ(window.front().t_s, 0.5);
    EXPECT_DOUBLE_EQ(window.back().t_s, 0.6);
    EXPECT_DOUBLE_EQ(reader.telemetryAt(0.12345)->t_s, 0.123);
    EXPECT_DOUBLE_EQ(reader.telemetryAt(-1.0)->t_s, 0.0);  // before the start: the first
    EXPECT_DOUBLE_EQ(reader.telemetryAt(99.0)->t_s, 1.999);
}

TEST(SessionRoundTrip, EventsComeBackInOrderWithTheirPayloads) {
    ScratchDir dir;
    const auto file = dir / "a.nsession.sqlite";
    writeExampleSession(file);
    SessionReader reader(file);
    const auto events = reader.events();
    ASSERT_EQ(events.size(), 15U);
    EXPECT_EQ(events[0].kind, EventKind::Click);
    EXPECT_EQ(events[5].kind, EventKind::Replan);
    EXPECT_EQ(events[14].kind, EventKind::Stop);
    EXPECT_DOUBLE_EQ(events[14].t_s, 1.999);
    const auto plan = parsePlanPayload(events[5].payload_json);
    ASSERT_TRUE(plan.has_value());
    EXPECT_EQ(plan->plan_id, 2U);
    EXPECT_EQ(plan->reason, "tip update");
    ASSERT_EQ(plan->arcs.size(), 2U);
    EXPECT_DOUBLE_EQ(plan->arcs[1].kappa_per_mm, -0.002);
    EXPECT_DOUBLE_EQ(plan->arcs[0].start.angle_rad, 1.5707963267948966);
    ASSERT_EQ(plan->schedule.count, 2);
    EXPECT_DOUBLE_EQ(plan->schedule.segments[1].duty_cycle, 0.5);
    EXPECT_EQ(plan->schedule.segments[1].direction, -1);
    const auto tip = parseTipUpdatePayload(events[4].payload_json);
    ASSERT_TRUE(tip.has_value());
    EXPECT_EQ(tip->source, "operator");
    EXPECT_DOUBLE_EQ(tip->tip.position.y(), 30.0);
    EXPECT_NEAR(tip->tip.angle_rad, 1.5, 1e-12);
    EXPECT_EQ(reader.events(0.5, 0.91).size(), 4U);
}

TEST(SessionRoundTrip, FramesComeBackWithTimestampsAndTheirPicture) {
    ScratchDir dir;
    const auto file = dir / "a.nsession.sqlite";
    writeExampleSession(file);
    SessionReader reader(file);
    ASSERT_TRUE(reader.hasFrames());
    const auto index = reader.frameIndex();
    ASSERT_EQ(index.size(), 60U);
    for (int f = 0; f < 60; ++f) {
        EXPECT_DOUBLE_EQ(index[static_cast<std::size_t>(f)].t_s, f / 30.0);
        EXPECT_EQ(index[static_cast<std::size_t>(f)].frame_index, 1000 + f);
        EXPECT_EQ(index[static_cast<std::size_t>(f)].width, 320);
    }
    // Seek: the frame on screen at t is the last one captured at or before t.
    const auto at = reader.frameAt(10.5 / 30.0);
    ASSERT_TRUE(at.has_value());
    EXPECT_EQ(at->frame_index, 1010);
    const cv::Mat picture = decodeFrame(*at);
    ASSERT_FALSE(picture.empty());
    EXPECT_EQ(picture.cols, 320);
    EXPECT_EQ(picture.rows, 180);
    EXPECT_NEAR(needleLength(picture), needleLength(makeFrame(10)), 1);
    EXPECT_NE(needleLength(picture), needleLength(makeFrame(11)));
    EXPECT_EQ(reader.frameAt(-5.0)->frame_index, 1000);
    EXPECT_EQ(reader.frameAt(100.0)->frame_index, 1059);
    int streamed = 0;
    reader.forEachFrame([&](const EncodedFrame& frame) {
        EXPECT_FALSE(frame.data.empty());
        ++streamed;
    });
    EXPECT_EQ(streamed, 60);
}

TEST(SessionRoundTrip, MetaKeepsScenarioCalibrationAndVersion) {
    ScratchDir dir;
    const auto file = dir / "a.nsession.sqlite";
    writeExampleSession(file);
    SessionReader reader(file);
    const SessionInfo& info = reader.info();
    EXPECT_EQ(info.state, SessionState::Complete);
    EXPECT_EQ(info.schema_version, 1);
    EXPECT_EQ(info.software_version, kVersion);
    EXPECT_EQ(info.source, "test");
    EXPECT_EQ(info.scenario_name, "paper-single-arc");
    EXPECT_EQ(info.scenario_json, exampleSetup().scenario_json);
    EXPECT_EQ(info.calibration_json, exampleSetup().calibration_json);
    EXPECT_DOUBLE_EQ(info.pixels_per_mm, 4.0);
    EXPECT_EQ(info.end_reason, "end of plan");
    ASSERT_TRUE(info.final_error_mm.has_value());
    EXPECT_DOUBLE_EQ(*info.final_error_mm, 2.75);
    EXPECT_EQ(info.created_utc.size(), 20U);  // 2024-05-01T12:34:56Z
    EXPECT_TRUE(reader.warnings().empty());
    // A complete session is one file: the WAL was folded in and removed.
    EXPECT_FALSE(std::filesystem::exists(file.string() + "-wal"));
    EXPECT_FALSE(std::filesystem::exists(file.string() + "-lock"));
}

TEST(SessionRoundTrip, SummaryCountsUpdatesReplansAndFaults) {
    ScratchDir dir;
    const auto file = dir / "a.nsession.sqlite";
    writeExampleSession(file);
    SessionReader reader(file);
    const SessionSummary s = reader.summary();
    EXPECT_EQ(s.state, SessionState::Complete);
    EXPECT_EQ(s.telemetry_samples, 2000U);
    EXPECT_EQ(s.frames, 60U);
    EXPECT_EQ(s.events, 15U);
    EXPECT_EQ(s.plans, 1);
    EXPECT_EQ(s.replans, 2);
    EXPECT_EQ(s.updates, 2);
    EXPECT_EQ(s.operator_updates, 1);
    EXPECT_EQ(s.faults, 1);
    EXPECT_DOUBLE_EQ(s.start_s, 0.0);
    EXPECT_DOUBLE_EQ(s.end_s, 1.999);
    EXPECT_DOUBLE_EQ(s.duration_s, 1.999);
    ASSERT_TRUE(s.final_error_mm.has_value());
    EXPECT_DOUBLE_EQ(*s.final_error_mm, 2.75);
    ASSERT_TRUE(s.final_depth_mm.has_value());
    EXPECT_DOUBLE_EQ(*s.final_depth_mm, 0.002 * 1999);
    EXPECT_EQ(s.telemetry_dropped, 0U);
}

TEST(SessionWriter, RefusesToOverwriteAnExistingFile) {
    ScratchDir dir;
    const auto file = dir / "a.nsession.sqlite";
    { std::ofstream(file) << "precious"; }
    try {
        SessionWriter writer(file, exampleSetup());
        FAIL() << "an existing file was opened for writing";
    } catch (const SessionError& e) {
        EXPECT_NE(std::string(e.what()).find("already exists"), std::string::npos) << e.what();
    }
    EXPECT_EQ(readText(file), "precious");
}

TEST(SessionWriter, ALiveWriterReadsAsRecordingAndADroppedOneAsInterrupted) {
    ScratchDir dir;
    const auto file = dir / "a.nsession.sqlite";
    {
        SessionWriter writer(file, exampleSetup());
        for (int i = 0; i < 100; ++i) {
            writer.writeTelemetry(makeSample(i));
        }
        writer.commitBatch(RecordingCounts{100, 0, 0, 3, 0, 0});
        SessionReader live(file);
        EXPECT_EQ(live.info().state, SessionState::Recording);
        EXPECT_EQ(live.telemetryCount(), 100U);
        writer.writeTelemetry(makeSample(100));  // in the open batch, not yet committed
        EXPECT_EQ(live.telemetryCount(), 100U);
    }
    SessionReader after(file);
    EXPECT_EQ(after.info().state, SessionState::Interrupted);
    // The writer was dropped without finish(): its open batch is kept, and the last batch
    // record tells what was dropped until then.
    EXPECT_EQ(after.telemetryCount(), 101U);
    EXPECT_EQ(after.summary().telemetry_dropped, 3U);
    ASSERT_EQ(after.warnings().size(), 1U);
    EXPECT_NE(after.warnings()[0].find("interrupted"), std::string::npos);
}

}  // namespace
}  // namespace needlesteer
