#include "core/session/csv_export.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/session/session_error.h"
#include "core/session/telemetry_columns.h"

namespace needlesteer {

namespace {

std::ofstream openOutput(const std::filesystem::path& path) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) {
        throw SessionError(path.string() + ": cannot be written");
    }
    return out;
}

void finishOutput(std::ofstream& out, const std::filesystem::path& path) {
    out.flush();
    if (!out) {
        throw SessionError(path.string() + ": writing failed (disk full?)");
    }
}

}  // namespace

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) {
        return text;
    }
    std::string quoted = "\"";
    for (const char c : text) {
        quoted += c;
        if (c == '"') {
            quoted += '"';
        }
    }
    return quoted + "\"";
}

std::string exactNumber(double value) {
    if (!std::isfinite(value)) {
        return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
    }
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);
    return std::string(text, result.ptr);
}

CsvExportCounts exportCsv(SessionReader& reader, const std::filesystem::path& dir,
                          bool write_frames) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir)) {
        throw SessionError(dir.string() + ": cannot create the export folder");
    }
    CsvExportCounts counts;
    const auto& columns = telemetryColumns();

    const auto telemetry_path = dir / "telemetry.csv";
    std::ofstream telemetry = openOutput(telemetry_path);
    for (std::size_t i = 0; i < columns.size(); ++i) {
        telemetry << (i ? "," : "") << columns[i].name;
    }
    telemetry << "\n";
    std::string line;
    reader.forEachTelemetry(-SessionReader::kAll, SessionReader::kAll,
                            [&](const TelemetrySample& sample) {
                                line.clear();
                                for (std::size_t i = 0; i < columns.size(); ++i) {
                                    if (i) {
                                        line += ',';
                                    }
                                    line += exactNumber(columns[i].get(sample));
                                }
                                line += '\n';
                                telemetry << line;
                                ++counts.telemetry_rows;
                            });
    finishOutput(telemetry, telemetry_path);

    const auto events_path = dir / "events.csv";
    std::ofstream events = openOutput(events_path);
    events << "t_s,kind,payload_json\n";
    for (const SessionEvent& event : reader.events()) {
        events << exactNumber(event.t_s) << "," << eventKindName(event.kind) << ","
               << csvField(event.payload_json) << "\n";
        ++counts.event_rows;
    }
    finishOutput(events, events_path);

    const auto frames_path = dir / "frames.csv";
    std::ofstream frames = openOutput(frames_path);
    frames << "t_s,frame_index,width_px,height_px,jpeg_bytes,file\n";
    if (write_frames) {
        std::filesystem::create_directories(dir / "frames", ec);
    }
    const auto write_row = [&](const EncodedFrame& frame) {
        std::string name;
        if (write_frames) {
            char file_name[40];
            std::snprintf(file_name, sizeof file_name, "frames/%08lld.jpg",
                          static_cast<long long>(frame.frame_index));
            name = file_name;
            std::ofstream image = openOutput(dir / name);
            image.write(reinterpret_cast<const char*>(frame.data.data()),
                        static_cast<std::streamsize>(frame.data.size()));
            finishOutput(image, dir / name);
        }
        frames << exactNumber(frame.t_s) << "," << frame.frame_index << "," << frame.width << ","
               << frame.height << "," << frame.data.size() << "," << name << "\n";
        ++counts.frame_rows;
    };
    reader.forEachFrame(write_row);
    finishOutput(frames, frames_path);

    const auto meta_path = dir / "session.json";
    std::ofstream meta = openOutput(meta_path);
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [key, value] : reader.info().meta) {
        j[key] = value;
    }
    j["state"] = toString(reader.info().state);
    meta << j.dump(2) << "\n";
    finishOutput(meta, meta_path);
    return counts;
}

}  // namespace needlesteer
