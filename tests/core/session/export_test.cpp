#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/session/base64.h"
#include "core/session/csv_export.h"
#include "core/session/event_payloads.h"
#include "core/session/frame_codec.h"
#include "core/session/mcap_export.h"
#include "core/session/mcap_reader.h"
#include "core/session/session_error.h"
#include "core/session/session_writer.h"
#include "core/session/telemetry_columns.h"
#include "tests/core/session/session_test_support.h"

namespace needlesteer {
namespace {

using test::makeFrame;
using test::makeSample;
using test::needleLength;
using test::ScratchDir;

constexpr int kSamples = 1234;
constexpr int kFrames = 17;

void writeSession(const std::filesystem::path& file) {
    SessionSetup setup;
    setup.scenario_name = "export-test";
    setup.scenario_json = R"({"format": "needlesteer.scenario/1", "name": "export-test"})";
    SessionWriter writer(file, setup);
    RecordingCounts counts;
    for (int i = 0; i < kSamples; ++i) {
        writer.writeTelemetry(makeSample(i));
        ++counts.telemetry;
    }
    for (int f = 0; f < kFrames; ++f) {
        writer.writeFrame(encodeFrame(makeFrame(f), f * 0.07, 500 + f, 90));
        ++counts.frames;
    }
    Configuration tip{{41.0, 30.0}, 1.5};
    writer.writeEvent(runEvent(0.0, EventKind::Start, "operator"));
    writer.writeEvent(tipUpdateEvent(0.3, tip, "operator"));
    writer.writeEvent(logEvent(0.4, "info", "a \"quoted\", comma, line"));
    writer.writeEvent(faultEvent(0.5, "x", "y"));
    writer.writeEvent(runEvent(1.2, EventKind::Stop, "operator", 2.5));
    counts.events = 5;
    writer.finish(SessionOutcome{"operator", 2.5}, counts);
}

// Splits CSV text into records of fields (RFC 4180 quoting; no newlines inside fields here).
std::vector<std::vector<std::string>> parseCsv(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> fields(1);
        bool quoted = false;
        for (std::size_t i = 0; i < line.size(); ++i) {
            const char c = line[i];
            if (quoted) {
                if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                    fields.back() += '"';
                    ++i;
                } else if (c == '"') {
                    quoted = false;
                } else {
                    fields.back() += c;
                }
            } else if (c == '"') {
                quoted = true;
            } else if (c == ',') {
                fields.emplace_back();
            } else {
                fields.back() += c;
            }
        }
        rows.push_back(fields);
    }
    return rows;
}

TEST(CsvExport, OneFilePerStreamWithUnitsAndTheRightRowCounts) {
    ScratchDir dir;
    const auto file = dir / "s.nsession.sqlite";
    writeSession(file);
    SessionReader reader(file);
    const CsvExportCounts counts = exportCsv(reader, dir / "csv", /*write_frames=*/true);
    EXPECT_EQ(counts.telemetry_rows, static_cast<std::uint64_t>(kSamples));
    EXPECT_EQ(counts.frame_rows, static_cast<std::uint64_t>(kFrames));
    EXPECT_EQ(counts.event_rows, 5U);

    const auto telemetry = parseCsv(dir / "csv" / "telemetry.csv");
    ASSERT_EQ(telemetry.size(), static_cast<std::size_t>(kSamples) + 1);  // header + rows
    const auto& header = telemetry[0];
    ASSERT_EQ(header.size(), kTelemetryColumnCount);
    EXPECT_EQ(header[0], "t_s");
    EXPECT_EQ(header[13], "beta_rad");
    EXPECT_EQ(header[16], "nu_m_s");
    EXPECT_EQ(header[25], "nu_mm_s");
    EXPECT_EQ(header[26], "insertion_depth_mm");
    // Values read back exactly (shortest round-trip text).
    for (const int i : {0, 1, 617, kSamples - 1}) {
        const auto& row = telemetry[static_cast<std::size_t>(i) + 1];
        ASSERT_EQ(row.size(), kTelemetryColumnCount);
        for (std::size_t c = 0; c < kTelemetryColumnCount; ++c) {
            EXPECT_EQ(std::stod(row[c]), telemetryColumns()[c].get(makeSample(i)))
                << header[c] << " of row " << i;
        }
    }

    const auto events = parseCsv(dir / "csv" / "events.csv");
    ASSERT_EQ(events.size(), 6U);
    EXPECT_EQ(events[0], (std::vector<std::string>{"t_s", "kind", "payload_json"}));
    EXPECT_EQ(events[3][1], "log");
    EXPECT_EQ(nlohmann::json::parse(events[3][2])["message"], "a \"quoted\", comma, line");

    const auto frames = parseCsv(dir / "csv" / "frames.csv");
    ASSERT_EQ(frames.size(), static_cast<std::size_t>(kFrames) + 1);
    EXPECT_EQ(frames[0][0], "t_s");
    EXPECT_EQ(frames[3][1], "502");
    EXPECT_EQ(frames[3][5], "frames/00000502.jpg");
    EXPECT_TRUE(std::filesystem::exists(dir / "csv" / "frames" / "00000502.jpg"));

    std::ifstream meta_file(dir / "csv" / "session.json");
    const auto meta = nlohmann::json::parse(meta_file);
    EXPECT_EQ(meta["scenario_name"], "export-test");
    EXPECT_EQ(meta["state"], "complete");
}

TEST(CsvExport, FieldsAreQuotedOnlyWhenNeeded) {
    EXPECT_EQ(csvField("plain"), "plain");
    EXPECT_EQ(csvField("a,b"), "\"a,b\"");
    EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(exactNumber(0.1), "0.1");
    EXPECT_EQ(std::stod(exactNumber(1.0 / 3.0)), 1.0 / 3.0);
}

TEST(McapExport, TheFileReadsBackRecordByRecord) {
    ScratchDir dir;
    const auto file = dir / "s.nsession.sqlite";
    writeSession(file);
    SessionReader reader(file);
    const auto mcap = dir / "s.mcap";
    const McapExportCounts counts = exportMcap(reader, mcap);
    EXPECT_EQ(counts.telemetry, static_cast<std::uint64_t>(kSamples));
    EXPECT_EQ(counts.frames, static_cast<std::uint64_t>(kFrames));
    EXPECT_EQ(counts.events, 5U);

    const McapContents contents = readMcap(mcap);
    EXPECT_NE(contents.library.find("needlesteer"), std::string::npos);
    ASSERT_EQ(contents.channels.size(), 3U);
    std::map<std::string, std::uint16_t> channel_of;
    for (const auto& [id, channel] : contents.channels) {
        channel_of[channel.topic] = id;
        EXPECT_EQ(channel.message_encoding, "json");
        const McapSchema& schema = contents.schemas.at(channel.schema_id);
        EXPECT_EQ(schema.encoding, "jsonschema");
        EXPECT_TRUE(nlohmann::json::parse(schema.data).is_object()) << schema.name;
    }
    ASSERT_EQ(channel_of.count(kTelemetryTopic), 1U);
    ASSERT_EQ(channel_of.count(kCameraTopic), 1U);
    EXPECT_EQ(contents.schemas.at(contents.channels.at(channel_of[kCameraTopic]).schema_id).name,
              "foxglove.CompressedImage");

    // Structure: header first, footer last, chunked messages all indexed, a summary.
    EXPECT_EQ(contents.opcodes.front(), 0x01);
    EXPECT_EQ(contents.opcodes.back(), 0x02);
    EXPECT_GE(contents.chunk_count, 2U);  // ~1.3 MB of messages in 1 MB chunks
    EXPECT_EQ(contents.chunk_index_count, contents.chunk_count);
    const std::size_t total = kSamples + kFrames + 5;
    ASSERT_EQ(contents.messages.size(), total);
    EXPECT_EQ(contents.message_index_entries, total);
    ASSERT_TRUE(contents.has_statistics);
    EXPECT_EQ(contents.statistics.message_count, total);
    EXPECT_EQ(contents.statistics.channel_message_counts.at(channel_of[kTelemetryTopic]),
              static_cast<std::uint64_t>(kSamples));
    EXPECT_EQ(contents.statistics.chunk_count, contents.chunk_count);
    EXPECT_EQ(contents.statistics.message_end_time, 1233000000U);  // the last sample, 1.233 s
    EXPECT_EQ(contents.metadata.at("session").at("scenario_name"), "export-test");

    // Messages in time order, telemetry values exact, the frames' pictures intact.
    std::uint64_t previous = 0;
    int telemetry_seen = 0;
    int frames_seen = 0;
    for (const McapMessage& m : contents.messages) {
        EXPECT_GE(m.log_time, previous);
        previous = m.log_time;
        const auto j = nlohmann::json::parse(m.data);
        if (m.channel_id == channel_of[kTelemetryTopic]) {
            const TelemetrySample expected = makeSample(telemetry_seen++);
            EXPECT_EQ(j["t_s"].get<double>(), expected.t_s);
            EXPECT_EQ(j["insertion_depth_mm"].get<double>(), expected.insertion_depth_mm);
            EXPECT_EQ(j["fsm_state"].get<int>(), static_cast<int>(expected.fsm_state));
        } else if (m.channel_id == channel_of[kCameraTopic]) {
            EXPECT_EQ(j["format"], "jpeg");
            const auto bytes = base64Decode(j["data"].get<std::string>());
            ASSERT_TRUE(bytes.has_value());
            EncodedFrame frame;
            frame.data = *bytes;
            const cv::Mat picture = decodeFrame(frame);
            ASSERT_FALSE(picture.empty());
            EXPECT_NEAR(needleLength(picture), needleLength(makeFrame(frames_seen)), 1);
            EXPECT_EQ(j["timestamp"]["sec"].get<std::uint64_t>() * 1000000000ULL +
                          j["timestamp"]["nsec"].get<std::uint64_t>(),
                      m.log_time);
            ++frames_seen;
        } else {
            EXPECT_TRUE(j["payload"].is_object());
        }
    }
    EXPECT_EQ(telemetry_seen, kSamples);
    EXPECT_EQ(frames_seen, kFrames);
}

TEST(McapReader, RefusesATruncatedOrDamagedFile) {
    ScratchDir dir;
    const auto file = dir / "s.nsession.sqlite";
    writeSession(file);
    SessionReader reader(file);
    const auto mcap = dir / "s.mcap";
    exportMcap(reader, mcap);
    const auto size = std::filesystem::file_size(mcap);

    const auto cut = dir / "cut.mcap";
    std::filesystem::copy_file(mcap, cut);
    std::filesystem::resize_file(cut, size / 2);
    EXPECT_THROW(readMcap(cut), SessionError);

    // A Footer pointing its summary into the middle of a record.
    const auto bad = dir / "bad.mcap";
    std::filesystem::copy_file(mcap, bad);
    {
        std::fstream io(bad, std::ios::in | std::ios::out | std::ios::binary);
        io.seekp(static_cast<std::streamoff>(size - 8 - 20));  // footer summary_start
        io.put('\x07');
    }
    EXPECT_THROW(readMcap(bad), SessionError);
    EXPECT_THROW(readMcap(dir / "missing.mcap"), SessionError);
}

TEST(Base64, RoundTripsEveryLengthAndRefusesGarbage) {
    std::vector<std::uint8_t> data;
    for (int n = 0; n < 10; ++n) {
        const std::string text = base64Encode(data.data(), data.size());
        EXPECT_EQ(text.size() % 4, 0U);
        EXPECT_EQ(base64Decode(text).value(), data);
        data.push_back(static_cast<std::uint8_t>(n * 37 + 200));
    }
    const std::uint8_t man[] = {'M', 'a', 'n'};
    EXPECT_EQ(base64Encode(man, 3), "TWFu");
    EXPECT_FALSE(base64Decode("TWF").has_value());
    EXPECT_FALSE(base64Decode("T*Fu").has_value());
}

}  // namespace
}  // namespace needlesteer
