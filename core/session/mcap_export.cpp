#include "core/session/mcap_export.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/common/version.h"
#include "core/session/base64.h"
#include "core/session/csv_export.h"
#include "core/session/mcap_writer.h"
#include "core/session/telemetry_columns.h"

namespace needlesteer {

namespace {

using nlohmann::json;

std::uint64_t nanoseconds(double t_s) {
    return t_s <= 0.0 ? 0 : static_cast<std::uint64_t>(std::llround(t_s * 1e9));
}

std::string telemetrySchema() {
    json properties = json::object();
    for (const auto& column : telemetryColumns()) {
        std::string description = column.description;
        if (*column.unit) {
            description += std::string(" [") + column.unit + "]";
        }
        properties[column.name] = {{"type", column.type == ColumnType::Real ? "number" : "integer"},
                                   {"description", description}};
    }
    return json{{"title", "needlesteer.Telemetry"},
                {"description", "one control-cycle sample of the duty-cycle needle steering"},
                {"type", "object"},
                {"properties", properties}}
        .dump();
}

std::string eventSchema() {
    json kinds = json::array();
    for (int k = 0; k <= static_cast<int>(EventKind::Unknown); ++k) {
        kinds.push_back(eventKindName(static_cast<EventKind>(k)));
    }
    return json{{"title", "needlesteer.Event"},
                {"type", "object"},
                {"properties",
                 {{"t_s", {{"type", "number"}, {"description", "session time [s]"}}},
                  {"kind", {{"type", "string"}, {"enum", kinds}}},
                  {"payload",
                   {{"type", "object"}, {"description", "details, see docs/session-format.md"}}}}}}
        .dump();
}

// The schema Foxglove's Image panel understands for JPEG frames.
std::string compressedImageSchema() {
    return json{
        {"title", "foxglove.CompressedImage"},
        {"type", "object"},
        {"properties",
         {{"timestamp",
           {{"type", "object"},
            {"properties", {{"sec", {{"type", "integer"}}}, {"nsec", {{"type", "integer"}}}}}}},
          {"frame_id", {{"type", "string"}}},
          {"data", {{"type", "string"}, {"contentEncoding", "base64"}}},
          {"format", {{"type", "string"}}}}}}
        .dump();
}

std::string telemetryMessage(const TelemetrySample& sample) {
    std::string text = "{";
    bool first = true;
    for (const auto& column : telemetryColumns()) {
        text += first ? "\"" : ",\"";
        text += column.name;
        text += "\":";
        const double v = column.get(sample);
        text += std::isfinite(v) ? exactNumber(v) : "null";  // JSON has no NaN
        first = false;
    }
    return text + "}";
}

std::string eventMessage(const SessionEvent& event) {
    json payload = json::parse(event.payload_json, nullptr, false);
    if (payload.is_discarded() || !payload.is_object()) {
        payload = json{{"unparsed", event.payload_json}};
    }
    return json{{"t_s", event.t_s}, {"kind", eventKindName(event.kind)}, {"payload", payload}}
        .dump();
}

std::string imageMessage(const EncodedFrame& frame) {
    const std::uint64_t ns = nanoseconds(frame.t_s);
    std::string text = "{\"timestamp\":{\"sec\":" + std::to_string(ns / 1000000000ULL) +
                       ",\"nsec\":" + std::to_string(ns % 1000000000ULL) +
                       "},\"frame_id\":\"camera\",\"format\":\"jpeg\",\"data\":\"";
    text += base64Encode(frame.data.data(), frame.data.size());
    return text + "\"}";
}

}  // namespace

McapExportCounts exportMcap(SessionReader& reader, const std::filesystem::path& file) {
    McapWriter writer(file, "", std::string("needlesteer ") + kVersion);
    const std::uint16_t telemetry_channel = writer.addChannel(
        writer.addSchema("needlesteer.Telemetry", "jsonschema", telemetrySchema()), kTelemetryTopic,
        "json");
    const std::uint16_t events_channel = writer.addChannel(
        writer.addSchema("needlesteer.Event", "jsonschema", eventSchema()), kEventsTopic, "json");
    const std::uint16_t camera_channel = writer.addChannel(
        writer.addSchema("foxglove.CompressedImage", "jsonschema", compressedImageSchema()),
        kCameraTopic, "json");
    std::map<std::string, std::string> meta = reader.info().meta;
    meta["state"] = toString(reader.info().state);
    writer.addMetadata("session", meta);

    McapExportCounts counts;
    const std::vector<SessionEvent> events = reader.events();
    const std::vector<FrameEntry> frames = reader.frameIndex();
    std::size_t next_event = 0, next_frame = 0;
    // Everything of the other streams up to time t, so the file is in time order.
    const auto until = [&](double t) {
        for (;;) {
            const bool event_due = next_event < events.size() && events[next_event].t_s <= t;
            const bool frame_due = next_frame < frames.size() && frames[next_frame].t_s <= t;
            if (!event_due && !frame_due) {
                return;
            }
            if (event_due && (!frame_due || events[next_event].t_s <= frames[next_frame].t_s)) {
                const SessionEvent& e = events[next_event++];
                writer.write(events_channel, nanoseconds(e.t_s), eventMessage(e));
                ++counts.events;
            } else {
                const FrameEntry& entry = frames[next_frame++];
                if (auto frame = reader.frameById(entry.id); frame && !frame->data.empty()) {
                    writer.write(camera_channel, nanoseconds(frame->t_s), imageMessage(*frame));
                    ++counts.frames;
                }
            }
        }
    };
    reader.forEachTelemetry(
        -SessionReader::kAll, SessionReader::kAll, [&](const TelemetrySample& sample) {
            until(sample.t_s);
            writer.write(telemetry_channel, nanoseconds(sample.t_s), telemetryMessage(sample));
            ++counts.telemetry;
        });
    until(SessionReader::kAll);
    writer.close();
    return counts;
}

}  // namespace needlesteer
