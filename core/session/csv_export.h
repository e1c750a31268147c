#pragma once

#include <cstdint>
#include <filesystem>

#include "core/session/session_reader.h"

// `needlesteer export SESSION --csv DIR`: one CSV file per stream, with a header row whose
// names carry their units (t_s, beta_rad, nu_mm_s, ...; docs/session-format.md):
//   telemetry.csv  every telemetry sample, one column per field
//   events.csv     t_s, kind, payload_json
//   frames.csv     t_s, frame_index, width_px, height_px, jpeg_bytes, file
//   session.json   the session's meta (scenario, calibration, version, state)
// and, with `write_frames`, every frame as DIR/frames/<frame_index>.jpg.
namespace needlesteer {

struct CsvExportCounts {
    std::uint64_t telemetry_rows = 0;
    std::uint64_t event_rows = 0;
    std::uint64_t frame_rows = 0;
};

// Writes into `dir` (created if missing). Throws SessionError when the session cannot be
// read or a file cannot be written.
CsvExportCounts exportCsv(SessionReader& reader, const std::filesystem::path& dir,
                          bool write_frames);

// A field quoted for CSV when it needs it (RFC 4180: quotes doubled).
std::string csvField(const std::string& text);
// The shortest text that reads back as exactly `value`.
std::string exactNumber(double value);

}  // namespace needlesteer
