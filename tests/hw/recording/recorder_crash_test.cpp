#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <thread>

#include "core/session/event_payloads.h"
#include "core/session/session_reader.h"
#include "hw/recording/recorder.h"
#include "tests/core/session/session_test_support.h"

// Crash safety: a child process records, reports what it has committed, and is killed with
// SIGKILL mid-recording. Everything committed must be readable, as an interrupted session.
namespace needlesteer {
namespace {

using test::makeFrame;
using test::makeSample;
using test::ScratchDir;

struct Committed {
    std::uint64_t telemetry = 0, frames = 0, events = 0;
};

[[noreturn]] void recordUntilKilled(const std::filesystem::path& file, int report_fd) {
    SessionSetup setup;
    setup.source = "crash-test";
    setup.scenario_name = "crash";
    RecorderSettings settings;
    settings.batch_interval_s = 0.1;
    settings.wake_period_s = 0.005;
    Recorder recorder(file, setup, settings);
    recorder.pushEvent(runEvent(0.0, EventKind::Start, "crash test"));
    Committed reported;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0;; ++i) {
        // Four simulated milliseconds per real millisecond: a 1 kHz loop sped up.
        std::this_thread::sleep_until(start + std::chrono::microseconds(250) * i);
        recorder.pushTelemetry(makeSample(i));
        if (i % 33 == 0) {
            recorder.pushFrame(makeFrame(i / 33), i * 0.001, i / 33);
        }
        if (i % 100 == 0) {
            recorder.pushEvent(logEvent(i * 0.001, "info", "sample " + std::to_string(i)));
        }
        const RecorderStats s = recorder.stats();
        if (s.telemetry_committed != reported.telemetry) {
            reported = Committed{s.telemetry_committed, s.frames_committed, s.events_committed};
            if (write(report_fd, &reported, sizeof reported) != sizeof reported) {
                _exit(3);
            }
        }
    }
}

TEST(RecorderCrash, AKilledRecorderLeavesAReadableInterruptedSession) {
    ScratchDir dir;
    const auto file = dir / "killed.nsession.sqlite";
    std::array<int, 2> pipe_fds{};
    ASSERT_EQ(pipe(pipe_fds.data()), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        close(pipe_fds[0]);
        recordUntilKilled(file, pipe_fds[1]);
    }
    close(pipe_fds[1]);

    // Wait for the child to have committed at least 1.5 s of telemetry and 40 frames in
    // several batches, then kill it in the middle of the next one. Frames are JPEG-encoded
    // first, so they can trail the telemetry (under ThreadSanitizer 35 frames had been
    // committed with the 1500th sample).
    Committed committed;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while ((committed.telemetry < 1500 || committed.frames < 40) &&
           std::chrono::steady_clock::now() < deadline) {
        pollfd pfd{pipe_fds[0], POLLIN, 0};
        if (poll(&pfd, 1, 1000) > 0) {
            Committed next;
            if (read(pipe_fds[0], &next, sizeof next) != sizeof next) {
                break;
            }
            committed = next;
        }
    }
    ASSERT_EQ(kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    close(pipe_fds[0]);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "child status " << status;
    ASSERT_GE(committed.telemetry, 1500U) << "the child did not commit in time";

    SessionReader reader(file, /*verify=*/true);
    EXPECT_EQ(reader.info().state, SessionState::Interrupted);
    EXPECT_EQ(reader.info().source, "crash-test");
    // Everything reported committed is there, as an unbroken prefix of what was pushed.
    const auto samples = reader.telemetry();
    ASSERT_GE(samples.size(), committed.telemetry);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        ASSERT_DOUBLE_EQ(samples[i].t_s, makeSample(static_cast<int>(i)).t_s) << i;
        ASSERT_DOUBLE_EQ(samples[i].insertion_depth_mm,
                         makeSample(static_cast<int>(i)).insertion_depth_mm);
    }
    EXPECT_GE(reader.frameIndex().size(), committed.frames);
    EXPECT_GE(reader.events().size(), committed.events);
    EXPECT_GE(committed.frames, 40U);
    EXPECT_EQ(reader.events().front().kind, EventKind::Start);
    const SessionSummary summary = reader.summary();
    EXPECT_EQ(summary.state, SessionState::Interrupted);
    EXPECT_GE(summary.duration_s, 1.499);
    EXPECT_EQ(summary.telemetry_dropped, 0U);
}

}  // namespace
}  // namespace needlesteer
