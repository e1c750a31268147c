#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/control/telemetry.h"
#include "core/session/frame_codec.h"
#include "core/session/session_event.h"
#include "core/session/session_lock.h"
#include "core/session/sqlite_handle.h"

// Writes one session database (docs/session-format.md). Single-threaded: the recorder
// thread (hw/recording) owns it. Rows go into the open batch (one SQLite transaction);
// commitBatch() makes them durable against a crash of the process. A writer destroyed
// without finish() leaves the session "running", which readers report as interrupted.
namespace needlesteer {

// What is in force when the recording starts.
struct SessionSetup {
    std::string source = "console";  // who records: "console", "simulate", "controller", ...
    std::string scenario_name;
    std::string scenario_json;     // the scenario in force, needlesteer.scenario/1 text
    std::string calibration_json;  // the camera calibration in force; empty when none
    double pixels_per_mm = 0.0;    // scale of the recorded rectified frames; 0 if unknown
    double control_rate_hz = 1000.0;
};

// How the recording ended.
struct SessionOutcome {
    std::string end_reason = "stopped";
    std::optional<double> final_error_mm;
};

// Running totals the recorder keeps; each batch row stores them, so an interrupted session
// still says what was lost up to its last batch.
struct RecordingCounts {
    std::uint64_t telemetry = 0, frames = 0, events = 0;
    std::uint64_t telemetry_dropped = 0, frames_dropped = 0, events_dropped = 0;
};

class SessionWriter {
  public:
    // Creates `file` (refusing an existing one) with the current schema, WAL journaling and
    // the meta of `setup`, state "running". Throws SessionError.
    SessionWriter(const std::filesystem::path& file, const SessionSetup& setup);
    ~SessionWriter();
    SessionWriter(const SessionWriter&) = delete;
    SessionWriter& operator=(const SessionWriter&) = delete;

    void writeTelemetry(const TelemetrySample& sample);
    void writeEvent(const SessionEvent& event);
    void writeFrame(const EncodedFrame& frame);
    void setMeta(const std::string& key, const std::string& value);

    // Ends the open batch: records `counts` in the batches table and commits.
    void commitBatch(const RecordingCounts& counts);
    bool batchOpen() const { return in_batch_; }

    // Clean close: final meta, state "complete", commit, checkpoint the WAL into the file.
    void finish(const SessionOutcome& outcome, const RecordingCounts& counts);

    const std::filesystem::path& file() const { return file_; }

  private:
    void beginIfNeeded();

    std::filesystem::path file_;
    std::unique_ptr<SessionWriterLock> lock_;
    std::unique_ptr<SqliteDatabase> db_;
    std::unique_ptr<SqliteStatement> insert_telemetry_, insert_event_, insert_frame_,
        insert_frame_data_, insert_meta_, insert_batch_;
    bool in_batch_ = false;
    bool finished_ = false;
    double last_t_s_ = 0.0;
    bool any_row_ = false;
};

// UTC now as ISO 8601 with seconds ("2024-05-01T12:34:56Z").
std::string utcNowIso8601();

}  // namespace needlesteer
