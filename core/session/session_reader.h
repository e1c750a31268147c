#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/control/telemetry.h"
#include "core/session/frame_codec.h"
#include "core/session/session_event.h"

// Reads a session database (docs/session-format.md) back: its meta, the telemetry by time
// range, the events, the frames (seeking to the frame of an instant through the time
// index) and a summary. Anything it cannot read is a SessionError with a message naming the
// file and what was wrong; a damaged part that does not make the rest unusable (no frames)
// is a warning instead. One thread per reader.
namespace needlesteer {

class SqliteDatabase;
class SqliteStatement;

enum class SessionState {
    Recording,    // a recorder is writing it right now
    Complete,     // closed cleanly
    Interrupted,  // the recorder died (crash, kill -9, power cut): readable up to its last batch
};
const char* toString(SessionState state);

struct SessionInfo {
    std::filesystem::path file;
    int schema_version = 0;
    std::string software_version;
    std::string created_utc;
    std::string ended_utc;  // empty unless complete
    std::string source;
    std::string scenario_name;
    std::string scenario_json;
    std::string calibration_json;
    std::string end_reason;
    double pixels_per_mm = 0.0;
    double control_rate_hz = 0.0;
    SessionState state = SessionState::Interrupted;
    std::optional<double> final_error_mm;
    std::map<std::string, std::string> meta;  // every key, as stored
};

// A frame's place in the session, without its bytes.
struct FrameEntry {
    std::int64_t id = 0;
    double t_s = 0.0;
    std::int64_t frame_index = 0;
    int width = 0;
    int height = 0;
};

struct SessionSummary {
    SessionState state = SessionState::Interrupted;
    double start_s = 0.0;  // earliest time of any stream
    double end_s = 0.0;    // latest time of any stream
    double duration_s = 0.0;
    std::uint64_t telemetry_samples = 0;
    std::uint64_t frames = 0;
    std::uint64_t events = 0;
    int plans = 0;
    int replans = 0;
    int updates = 0;           // tip updates fed to the replanning, any source
    int operator_updates = 0;  // of which the operator's clicks
    int faults = 0;
    std::optional<double> final_error_mm;  // as the producer recorded it
    std::optional<double> final_depth_mm;  // insertion depth of the last sample
    std::uint64_t telemetry_dropped = 0, frames_dropped = 0, events_dropped = 0;
};

class SessionReader {
  public:
    static constexpr double kAll = std::numeric_limits<double>::infinity();

    // Opens read-only and validates: an SQLite file, a needlesteer session, a schema version
    // this build reads, the required tables and columns. `verify` also runs SQLite's
    // quick_check over every page (slower; finds a truncated or corrupt file up front).
    explicit SessionReader(const std::filesystem::path& file, bool verify = false);
    ~SessionReader();
    SessionReader(const SessionReader&) = delete;
    SessionReader& operator=(const SessionReader&) = delete;

    const SessionInfo& info() const { return info_; }
    // What is degraded but not fatal, one sentence each ("no frames recorded ...").
    const std::vector<std::string>& warnings() const { return warnings_; }

    // Throws SessionError when SQLite's quick_check finds damage.
    void verifyIntegrity();

    std::uint64_t telemetryCount();
    // Every sample with from_s <= t_s <= to_s, in time order, streamed to `sink`.
    void forEachTelemetry(double from_s, double to_s,
                          const std::function<void(const TelemetrySample&)>& sink);
    std::vector<TelemetrySample> telemetry(double from_s = -kAll, double to_s = kAll);
    // A few telemetry columns of every sample, in time order: `sink(values)` gets them in the
    // order of `columns` (names from telemetryColumns(); SessionError for another name).
    // Much cheaper than whole samples when only some signals are needed (plots).
    void forEachTelemetryColumns(const std::vector<std::string>& columns,
                                 const std::function<void(const std::vector<double>&)>& sink);
    // The last sample at or before t_s (the first one when t_s is before it).
    std::optional<TelemetrySample> telemetryAt(double t_s);

    std::vector<SessionEvent> events(double from_s = -kAll, double to_s = kAll);

    bool hasFrames() const { return has_frames_; }
    std::uint64_t frameCount();
    std::vector<FrameEntry> frameIndex();
    // The frame on screen at t_s: the last captured at or before it (the first one when t_s
    // is before it). Its data is empty when the bytes are missing from the file.
    std::optional<EncodedFrame> frameAt(double t_s);
    std::optional<EncodedFrame> frameById(std::int64_t id);
    void forEachFrame(const std::function<void(const EncodedFrame&)>& sink);

    SessionSummary summary();

  private:
    void validate();
    void readMeta();
    std::optional<EncodedFrame> frameFromEntry(const FrameEntry& entry);

    std::unique_ptr<SqliteDatabase> db_;
    std::unique_ptr<SqliteStatement> telemetry_at_, telemetry_first_, frame_at_, frame_first_,
        frame_data_;
    SessionInfo info_;
    std::vector<std::string> warnings_;
    bool has_frames_ = false;
};

}  // namespace needlesteer
