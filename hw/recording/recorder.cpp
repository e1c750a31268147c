#include "hw/recording/recorder.h"

#include <pthread.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/control/faults.h"
#include "core/session/event_payloads.h"
#include "core/session/frame_codec.h"
#include "core/session/session_error.h"

namespace needlesteer {

namespace {

double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string hexFlags(std::uint32_t flags) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%08x", flags);
    return text;
}

std::string faultNamesOrNone(std::uint32_t flags) {
    const std::string names = faultNames(flags);
    return names.empty() ? "none" : names;
}

}  // namespace

Recorder::Recorder(const std::filesystem::path& file, const SessionSetup& setup,
                   const RecorderSettings& settings)
    : file_(file),
      settings_(settings),
      writer_(std::make_unique<SessionWriter>(file, setup)),
      telemetry_(std::make_unique<SpscChannel<TelemetrySample, kTelemetryCapacity>>()) {
    frame_batch_.reserve(settings_.max_pending_frames);
    event_batch_.reserve(256);
    thread_ = std::thread([this] { run(); });
}

Recorder::~Recorder() {
    stop();
}

bool Recorder::pushTelemetry(const TelemetrySample& sample) noexcept {
    return telemetry_->tryPush(sample);
}

bool Recorder::pushEvent(SessionEvent event) {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    if (!accepting_.load(std::memory_order_relaxed) ||
        events_.size() >= settings_.max_pending_events) {
        events_dropped_.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    events_.push_back(std::move(event));
    return true;
}

bool Recorder::pushFrame(const cv::Mat& image, double t_s, std::int64_t frame_index) {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    if (!accepting_.load(std::memory_order_relaxed) ||
        frames_.size() >= settings_.max_pending_frames) {
        frames_dropped_.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    frames_.push_back(PendingFrame{image, t_s, frame_index});
    return true;
}

void Recorder::setOutcome(const SessionOutcome& outcome) {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    outcome_ = outcome;
}

void Recorder::stop() {
    if (!thread_.joinable()) {
        return;
    }
    {
        std::lock_guard<std::mutex> lock(wake_mutex_);
        stop_requested_.store(true);
    }
    wake_.notify_all();
    // The final drain is bounded by the queues' capacities (at most a few seconds of data),
    // so the join is bounded too.
    thread_.join();
    writer_.reset();  // closes the database and releases the writer lock
}

RecorderStats Recorder::stats() const {
    RecorderStats s;
    s.telemetry_written = telemetry_written_.load();
    s.telemetry_committed = telemetry_committed_.load();
    s.telemetry_dropped = telemetry_->dropped() + telemetry_lost_after_failure_.load();
    s.frames_written = frames_written_.load();
    s.frames_committed = frames_committed_.load();
    s.frames_dropped = frames_dropped_.load();
    s.events_written = events_written_.load();
    s.events_committed = events_committed_.load();
    s.events_dropped = events_dropped_.load();
    s.batches = batches_.load();
    s.recorder_cpu_s = cpu_s_.load();
    s.max_commit_ms = max_commit_ms_.load();
    s.max_telemetry_backlog = max_backlog_.load();
    s.failed = failed_.load();
    if (s.failed) {
        std::lock_guard<std::mutex> lock(error_mutex_);
        s.error = error_;
    }
    return s;
}

void Recorder::run() {
    pthread_setname_np(pthread_self(), "recorder");
    using Clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration<double>(settings_.wake_period_s);
    const auto batch_interval = std::chrono::duration<double>(settings_.batch_interval_s);
    auto last_commit = Clock::now();
    while (!stop_requested_.load()) {
        {
            std::unique_lock<std::mutex> lock(wake_mutex_);
            wake_.wait_for(lock, period, [this] { return stop_requested_.load(); });
        }
        drain();
        if (Clock::now() - last_commit >= batch_interval) {
            commit();
            last_commit = Clock::now();
        }
        cpu_s_.store(threadCpuSeconds());
    }
    {
        std::lock_guard<std::mutex> lock(queue_mutex_);
        accepting_.store(false);
    }
    drain();
    if (!failed_.load()) {
        SessionOutcome outcome;
        {
            std::lock_guard<std::mutex> lock(queue_mutex_);
            outcome = outcome_;
        }
        try {
            const RecorderStats s = stats();
            writer_->finish(
                outcome, RecordingCounts{s.telemetry_written, s.frames_written, s.events_written,
                                         s.telemetry_dropped, s.frames_dropped, s.events_dropped});
            telemetry_committed_.store(telemetry_written_.load());
            frames_committed_.store(frames_written_.load());
            events_committed_.store(events_written_.load());
            batches_.fetch_add(1);
        } catch (const SessionError& e) {
            fail(e.what());
        }
    }
    cpu_s_.store(threadCpuSeconds());
}

void Recorder::drain() {
    max_backlog_.store(std::max(max_backlog_.load(), telemetry_->sizeApprox()));
    {
        std::lock_guard<std::mutex> lock(queue_mutex_);
        for (auto& e : events_) {
            event_batch_.push_back(std::move(e));
        }
        events_.clear();
        for (auto& f : frames_) {
            frame_batch_.push_back(std::move(f));
        }
        frames_.clear();
    }
    if (failed_.load()) {
        // Nothing can be written any more; keep the producers' queues moving and count.
        telemetry_lost_after_failure_.fetch_add(telemetry_->drain([](const TelemetrySample&) {}));
        events_dropped_.fetch_add(event_batch_.size());
        frames_dropped_.fetch_add(frame_batch_.size());
        event_batch_.clear();
        frame_batch_.clear();
        return;
    }
    try {
        telemetry_->drain([this](const TelemetrySample& sample) {
            writer_->writeTelemetry(sample);
            telemetry_written_.fetch_add(1, std::memory_order_relaxed);
            writeFaultTransition(sample);
        });
        for (const auto& event : event_batch_) {
            writer_->writeEvent(event);
            events_written_.fetch_add(1, std::memory_order_relaxed);
        }
        event_batch_.clear();
        for (const auto& pending : frame_batch_) {
            EncodedFrame frame;
            try {
                frame = encodeFrame(pending.image, pending.t_s, pending.frame_index,
                                    settings_.jpeg_quality);
            } catch (const SessionError& e) {
                // One unusable image is a dropped frame with a log line, not a failed session.
                frames_dropped_.fetch_add(1);
                writer_->writeEvent(logEvent(pending.t_s, "warning",
                                             std::string("frame not recorded: ") + e.what()));
                events_written_.fetch_add(1);
                continue;
            }
            writer_->writeFrame(frame);
            frames_written_.fetch_add(1, std::memory_order_relaxed);
        }
        frame_batch_.clear();
    } catch (const SessionError& e) {
        event_batch_.clear();
        frame_batch_.clear();
        fail(e.what());
    }
}

void Recorder::writeFaultTransition(const TelemetrySample& sample) {
    // Faults raised on the control thread arrive only as telemetry bits (it cannot push an
    // event without allocating); each change of the bit set becomes a fault event here.
    if (seen_sample_ && sample.fault_flags != last_fault_flags_) {
        const std::uint32_t raised = sample.fault_flags & ~last_fault_flags_;
        const std::uint32_t cleared = last_fault_flags_ & ~sample.fault_flags;
        std::string message = "control faults " + hexFlags(sample.fault_flags) + ":";
        if (raised) {
            message += " raised " + faultNamesOrNone(raised) + ";";
        }
        if (cleared) {
            message += " cleared " + faultNamesOrNone(cleared) + ";";
        }
        writer_->writeEvent(faultEvent(sample.t_s, "fault_flags", message));
        events_written_.fetch_add(1, std::memory_order_relaxed);
    } else if (!seen_sample_ && sample.fault_flags != 0) {
        writer_->writeEvent(
            faultEvent(sample.t_s, "fault_flags",
                       "control faults active at start: " + hexFlags(sample.fault_flags)));
        events_written_.fetch_add(1, std::memory_order_relaxed);
    }
    seen_sample_ = true;
    last_fault_flags_ = sample.fault_flags;
}

void Recorder::commit() {
    if (failed_.load()) {
        return;
    }
    try {
        const RecorderStats s = stats();
        const auto start = std::chrono::steady_clock::now();
        writer_->commitBatch(RecordingCounts{s.telemetry_written, s.frames_written,
                                             s.events_written, s.telemetry_dropped,
                                             s.frames_dropped, s.events_dropped});
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        max_commit_ms_.store(std::max(max_commit_ms_.load(), ms));
        telemetry_committed_.store(s.telemetry_written);
        frames_committed_.store(s.frames_written);
        events_committed_.store(s.events_written);
        batches_.fetch_add(1);
    } catch (const SessionError& e) {
        fail(e.what());
    }
}

void Recorder::fail(const std::string& what) {
    {
        std::lock_guard<std::mutex> lock(error_mutex_);
        if (error_.empty()) {
            error_ = what;
        }
    }
    failed_.store(true);
}

}  // namespace needlesteer
