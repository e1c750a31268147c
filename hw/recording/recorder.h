#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <opencv2/core.hpp>

#include "core/control/telemetry.h"
#include "core/session/session_event.h"
#include "core/session/session_writer.h"
#include "hw/rt/spsc_channel.h"

// The session recorder: a thread named "recorder" that takes telemetry, events and camera
// frames from their producers and writes them to one session database in batched
// transactions (docs/architecture.md, "Threads"). The producers never wait on the disk:
//  - the control thread pushes telemetry into a fixed-size lock-free SPSC channel (no lock,
//    no allocation; a full channel counts a drop);
//  - events (GUI, planner worker, simulator) and frames (camera thread) go through small
//    bounded queues behind a mutex held for a push only, never by the control thread;
//  - JPEG encoding and every SQLite call happen on the recorder thread.
// A batch is committed every `batch_interval_s`, so a crash loses at most that much.
namespace needlesteer {

struct RecorderSettings {
    double batch_interval_s = 0.5;
    int jpeg_quality = 85;
    std::size_t max_pending_frames = 60;  // 2 s of camera at 30 fps
    std::size_t max_pending_events = 4096;
    double wake_period_s = 0.01;  // how often the recorder drains the queues
};

struct RecorderStats {
    std::uint64_t telemetry_written = 0, telemetry_committed = 0, telemetry_dropped = 0;
    std::uint64_t frames_written = 0, frames_committed = 0, frames_dropped = 0;
    std::uint64_t events_written = 0, events_committed = 0, events_dropped = 0;
    std::uint64_t batches = 0;
    double recorder_cpu_s = 0.0;            // CPU time used by the recorder thread so far
    double max_commit_ms = 0.0;             // longest single COMMIT
    std::size_t max_telemetry_backlog = 0;  // fullest the telemetry channel was seen
    bool failed = false;  // a write failed (disk full, ...): recording has stopped
    std::string error;    // what failed, when `failed`
};

class Recorder {
  public:
    // 16 s of telemetry at 1 kHz: room for any commit or checkpoint stall.
    static constexpr std::size_t kTelemetryCapacity = std::size_t{1} << 14;

    // Creates the session file (SessionError if it cannot) and starts the thread.
    Recorder(const std::filesystem::path& file, const SessionSetup& setup,
             const RecorderSettings& settings = {});
    // Stops (drains, finishes the session as complete) and joins.
    ~Recorder();
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;

    // Control thread only (the one producer of the channel): lock-free, allocation-free,
    // never waits. False when the channel is full (counted as a drop).
    bool pushTelemetry(const TelemetrySample& sample) noexcept;

    // Any thread but the control thread. False when the queue is full or the recorder has
    // stopped (counted as a drop).
    bool pushEvent(SessionEvent event);
    // The camera thread: `image` (8-bit BGR or grey) is kept by reference count until it is
    // encoded, so the producer must not write into it afterwards (hand over a fresh Mat or
    // a clone). `t_s` is the capture time on the session clock.
    bool pushFrame(const cv::Mat& image, double t_s, std::int64_t frame_index);

    // How the session ended; written when it is finished.
    void setOutcome(const SessionOutcome& outcome);

    // Drains every queue, marks the session complete and joins the thread. Idempotent.
    void stop();

    RecorderStats stats() const;
    const std::filesystem::path& file() const { return file_; }

  private:
    struct PendingFrame {
        cv::Mat image;
        double t_s;
        std::int64_t frame_index;
    };

    void run();
    void drain();
    void commit();
    void fail(const std::string& what);
    void writeFaultTransition(const TelemetrySample& sample);

    std::filesystem::path file_;
    RecorderSettings settings_;
    std::unique_ptr<SessionWriter> writer_;  // used by the recorder thread only
    std::unique_ptr<SpscChannel<TelemetrySample, kTelemetryCapacity>> telemetry_;

    mutable std::mutex queue_mutex_;  // guards the three members below, never the disk
    std::deque<SessionEvent> events_;
    std::deque<PendingFrame> frames_;
    SessionOutcome outcome_;

    std::mutex wake_mutex_;
    std::condition_variable wake_;
    std::atomic<bool> stop_requested_{false};
    std::atomic<bool> accepting_{true};

    // Statistics: written by the recorder thread (drops also by producers), read anywhere.
    std::atomic<std::uint64_t> telemetry_written_{0}, telemetry_committed_{0};
    std::atomic<std::uint64_t> frames_written_{0}, frames_committed_{0}, frames_dropped_{0};
    std::atomic<std::uint64_t> events_written_{0}, events_committed_{0}, events_dropped_{0};
    std::atomic<std::uint64_t> batches_{0};
    std::atomic<std::uint64_t> telemetry_lost_after_failure_{0};
    std::atomic<double> cpu_s_{0.0}, max_commit_ms_{0.0};
    std::atomic<std::size_t> max_backlog_{0};
    std::atomic<bool> failed_{false};
    mutable std::mutex error_mutex_;
    std::string error_;

    // Recorder-thread state.
    std::uint32_t last_fault_flags_ = 0;
    bool seen_sample_ = false;
    std::vector<PendingFrame> frame_batch_;
    std::vector<SessionEvent> event_batch_;

    std::thread thread_;
};

}  // namespace needlesteer
