#pragma once

#include <cstdint>
#include <filesystem>

#include "core/session/session_reader.h"

// `needlesteer export SESSION --mcap FILE`: the session as an uncompressed MCAP file with
// JSON-encoded messages and JSON schemas, one channel per stream, so that it opens in
// Foxglove and PlotJuggler:
//   /telemetry     needlesteer.Telemetry: every field of a sample, named as in the CSV
//   /events        needlesteer.Event: t_s, kind, payload (the event's JSON object)
//   /camera/image  foxglove.CompressedImage: the JPEG frame, base64 in `data`
// and a Metadata record "session" with the session's meta. Log times are the session clock
// in nanoseconds; messages are written in time order across the channels.
namespace needlesteer {

struct McapExportCounts {
    std::uint64_t telemetry = 0, events = 0, frames = 0;
};

inline constexpr const char* kTelemetryTopic = "/telemetry";
inline constexpr const char* kEventsTopic = "/events";
inline constexpr const char* kCameraTopic = "/camera/image";

// Throws SessionError when the session cannot be read or the file cannot be written.
McapExportCounts exportMcap(SessionReader& reader, const std::filesystem::path& file);

}  // namespace needlesteer
