#include <gtest/gtest.h>

#include <random>

#include "hw/link/message_reader.h"
#include "hw/link/message_writer.h"

namespace needlesteer::link {
namespace {

ReaderPolicy everything() {
    ReaderPolicy p;
    p.accepted = {MessageKind::String,   MessageKind::Status, MessageKind::Transform,
                  MessageKind::Sensor,   MessageKind::Point,  MessageKind::Image,
                  MessageKind::GetStatus};
    return p;
}

ReadResult readOne(const Bytes& bytes, ReaderPolicy policy = everything()) {
    MessageReader reader(std::move(policy));
    reader.feed(bytes.data(), bytes.size());
    return reader.next();
}

void putBigEndian(Bytes& bytes, std::size_t offset, std::uint64_t value, int width) {
    for (int i = width - 1; i >= 0; --i) {
        bytes[offset + i] = static_cast<std::uint8_t>(value & 0xFF);
        value >>= 8;
    }
}

TEST(MessageCodec, StringRoundTripsThroughTheLibrary) {
    const Bytes bytes = encodeString("CMD_17", R"({"name":"start"})");
    ASSERT_EQ(bytes.size(), kHeaderSize + 4 + 16);
    const ReadResult r = readOne(bytes);
    ASSERT_EQ(r.kind, ReadResult::Kind::Message) << r.reason;
    EXPECT_EQ(r.message.kind, MessageKind::String);
    EXPECT_EQ(r.message.device, "CMD_17");
    EXPECT_EQ(r.message.text, R"({"name":"start"})");
    EXPECT_GT(r.message.timestamp_s, 1.6e9);  // stamped with the sender's wall clock
}

TEST(MessageCodec, StatusTransformSensorAndGetStatusRoundTrip) {
    StatusBody status{static_cast<int>(StatusCode::TimeOut), 42, "LINK_LOST", "no heartbeat"};
    ReadResult r = readOne(encodeStatus("Controller", status));
    ASSERT_EQ(r.kind, ReadResult::Kind::Message) << r.reason;
    EXPECT_EQ(r.message.status.code, 7);
    EXPECT_EQ(r.message.status.subcode, 42);
    EXPECT_EQ(r.message.status.error_name, "LINK_LOST");
    EXPECT_EQ(r.message.status.text, "no heartbeat");

    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    t.block<3, 3>(0, 0) << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    t.block<3, 1>(0, 3) << 12.5, -3.25, 40.0;
    r = readOne(encodeTransform("NeedleTip", t));
    ASSERT_EQ(r.kind, ReadResult::Kind::Message) << r.reason;
    EXPECT_TRUE(r.message.transform.isApprox(t, 1e-6)) << r.message.transform;

    r = readOne(encodeSensor("Telemetry", {1.5, -2.0, 1e-3}));
    ASSERT_EQ(r.kind, ReadResult::Kind::Message) << r.reason;
    ASSERT_EQ(r.message.values.size(), 3U);
    EXPECT_DOUBLE_EQ(r.message.values[0], 1.5);
    EXPECT_DOUBLE_EQ(r.message.values[2], 1e-3);

    r = readOne(encodeGetStatus("Controller"));
    ASSERT_EQ(r.kind, ReadResult::Kind::Message) << r.reason;
    EXPECT_EQ(r.message.kind, MessageKind::GetStatus);
}

TEST(MessageCodec, PointAndImageRoundTrip) {
    PointElement target;
    target.name = "Target";
    target.group = "Planning";
    target.rgba = {255, 0, 0, 255};
    target.position = {30.0F, 0.0F, -55.5F};
    target.radius = 2.0F;
    ReadResult r = readOne(encodePoints("Target", {target}));
    ASSERT_EQ(r.kind, ReadResult::Kind::Message) << r.reason;
    ASSERT_EQ(r.message.points.size(), 1U);
    EXPECT_EQ(r.message.points[0].name, "Target");
    EXPECT_EQ(r.message.points[0].group, "Planning");
    EXPECT_FLOAT_EQ(r.message.points[0].position.z(), -55.5F);
    EXPECT_FLOAT_EQ(r.message.points[0].radius, 2.0F);

    ImageBody image;
    image.size = {4, 3, 1};
    image.spacing = {0.5F, 0.5F, 1.0F};
    image.origin = {1.0F, 0.0F, -0.5F};
    image.voxels.resize(12);
    for (int i = 0; i < 12; ++i) {
        image.voxels[i] = static_cast<std::uint8_t>(i * 20);
    }
    r = readOne(encodeImage("Frame", image));
    ASSERT_EQ(r.kind, ReadResult::Kind::Message) << r.reason;
    EXPECT_EQ(r.message.image.size, (std::array<int, 3>{4, 3, 1}));
    EXPECT_FLOAT_EQ(r.message.image.spacing.x(), 0.5F);
    EXPECT_TRUE(r.message.image.origin.isApprox(image.origin));
    EXPECT_EQ(r.message.image.voxels, image.voxels);
}

TEST(MessageCodec, ReassemblesMessagesFedOneByteAtATime) {
    Bytes stream = encodeString("CMD_1", "first");
    const Bytes second = encodeStatus("Heartbeat", StatusBody{});
    stream.insert(stream.end(), second.begin(), second.end());
    MessageReader reader(everything());
    std::vector<std::string> devices;
    for (const std::uint8_t byte : stream) {
        reader.feed(&byte, 1);
        const ReadResult r = reader.next();
        ASSERT_NE(r.kind, ReadResult::Kind::Fatal) << r.reason;
        if (r.kind == ReadResult::Kind::Message) {
            devices.push_back(r.message.device);
        }
    }
    EXPECT_EQ(devices, (std::vector<std::string>{"CMD_1", "Heartbeat"}));
    EXPECT_EQ(reader.buffered(), 0U);
}

TEST(MessageCodec, WrongCrcIsRefusedAndTheStreamGoesOn) {
    Bytes bad = encodeString("CMD_2", R"({"name":"stop"})");
    bad[kHeaderSize + 6] ^= 0x20;  // one flipped bit in the text, CRC left as it was
    const Bytes good = encodeString("CMD_3", R"({"name":"stop"})");
    MessageReader reader(everything());
    reader.feed(bad.data(), bad.size());
    reader.feed(good.data(), good.size());
    const ReadResult first = reader.next();
    EXPECT_EQ(first.kind, ReadResult::Kind::Rejected);
    EXPECT_EQ(first.code, StatusCode::ChecksumError);
    EXPECT_NE(first.reason.find("CRC"), std::string::npos) << first.reason;
    const ReadResult second = reader.next();
    ASSERT_EQ(second.kind, ReadResult::Kind::Message) << second.reason;
    EXPECT_EQ(second.message.device, "CMD_3");
}

TEST(MessageCodec, OversizedHeaderIsFatalBeforeAnyBodyIsBuffered) {
    Bytes bytes = encodeString("CMD_4", "x");
    putBigEndian(bytes, 42, 1ULL << 40, 8);  // a terabyte body
    MessageReader reader(everything());
    reader.feed(bytes.data(), kHeaderSize);  // the header alone is enough to refuse
    const ReadResult r = reader.next();
    EXPECT_EQ(r.kind, ReadResult::Kind::Fatal);
    EXPECT_NE(r.reason.find("1099511627776"), std::string::npos) << r.reason;
    EXPECT_EQ(reader.buffered(), 0U);
    EXPECT_EQ(reader.next().kind, ReadResult::Kind::Fatal);  // stays failed

    Bytes transform = encodeTransform("NeedleTip", Eigen::Matrix4d::Identity());
    putBigEndian(transform, 42, 49, 8);  // one byte more than a TRANSFORM body
    EXPECT_EQ(readOne(transform).kind, ReadResult::Kind::Fatal);
}

TEST(MessageCodec, HeaderVersionAndTypeNameAreChecked) {
    Bytes v3 = encodeString("CMD_5", "x");
    putBigEndian(v3, 0, 3, 2);
    ReadResult r = readOne(v3);
    EXPECT_EQ(r.kind, ReadResult::Kind::Fatal);
    EXPECT_NE(r.reason.find("version 3"), std::string::npos) << r.reason;

    Bytes lower = encodeString("CMD_5", "x");
    lower[2] = 's';  // "sTRING"
    EXPECT_EQ(readOne(lower).kind, ReadResult::Kind::Fatal);
}

TEST(MessageCodec, UnknownTypesAndBadDeviceNamesAreSkippedNotDecoded) {
    ReaderPolicy only_strings;
    only_strings.accepted = {MessageKind::String};
    ReadResult r = readOne(encodeTransform("NeedleTip", Eigen::Matrix4d::Identity()), only_strings);
    EXPECT_EQ(r.kind, ReadResult::Kind::Rejected);
    EXPECT_EQ(r.code, StatusCode::UnknownInstruction);
    EXPECT_EQ(r.type, "TRANSFORM");

    Bytes odd = encodeString("CMD_6", "x");
    odd[14] = 0x07;  // a control character in the device name
    r = readOne(odd);
    EXPECT_EQ(r.kind, ReadResult::Kind::Rejected);
    EXPECT_NE(r.reason.find("device name"), std::string::npos) << r.reason;

    EXPECT_TRUE(isValidDeviceName("ACK_12345678"));
    EXPECT_FALSE(isValidDeviceName(""));
    EXPECT_FALSE(isValidDeviceName(std::string(21, 'A')));
    EXPECT_THROW(encodeString(std::string(21, 'A'), "x"), std::invalid_argument);
}

TEST(MessageCodec, MalformedBodiesWithValidFramingAreRefused) {
    Bytes lying = encodeString("CMD_7", "abc");
    putBigEndian(lying, kHeaderSize + 2, 60000, 2);  // length field claims 60000 bytes
    ReadResult r = readOne(lying);
    EXPECT_EQ(r.kind, ReadResult::Kind::Rejected);
    EXPECT_NE(r.reason.find("length field 60000"), std::string::npos) << r.reason;

    Bytes sensor = encodeSensor("Telemetry", {1.0, 2.0});
    sensor[kHeaderSize] = 9;  // claims nine values, carries two
    EXPECT_EQ(readOne(sensor).kind, ReadResult::Kind::Rejected);

    Bytes status = encodeStatus("Controller", StatusBody{1, 0, "OK", "fine"});
    status.back() = 'x';  // text no longer NUL-terminated
    EXPECT_EQ(readOne(status).kind, ReadResult::Kind::Rejected);
}

TEST(MessageCodec, NonFiniteValuesAreRefused) {
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    t(0, 3) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(readOne(encodeTransform("NeedleTip", t)).kind, ReadResult::Kind::Rejected);
    EXPECT_EQ(readOne(encodeSensor("Telemetry", {std::numeric_limits<double>::infinity()})).kind,
              ReadResult::Kind::Rejected);
}

TEST(MessageCodec, RandomBytesNeverDecodeAndNeverOverrunTheLimits) {
    std::mt19937 rng(20240611);
    std::uniform_int_distribution<int> byte(0, 255);
    int fatal = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        Bytes noise(kHeaderSize + 64);
        for (auto& b : noise) {
            b = static_cast<std::uint8_t>(byte(rng));
        }
        MessageReader reader(everything());
        reader.feed(noise.data(), noise.size());
        const ReadResult r = reader.next();
        EXPECT_NE(r.kind, ReadResult::Kind::Message);
        fatal += r.kind == ReadResult::Kind::Fatal ? 1 : 0;
        EXPECT_LE(reader.buffered(), noise.size());
    }
    EXPECT_EQ(fatal, 2000);  // a random header fails the version or type-name check
}

TEST(MessageCodec, ALongStreamKeepsOnlyOnePartialMessageBuffered) {
    const Bytes one = encodeStatus("Heartbeat", StatusBody{});
    MessageReader reader(everything());
    std::size_t decoded = 0;
    // Feeds 1.5 messages at a time for 10000 messages: a partial one is always pending.
    Bytes stream;
    for (int i = 0; i < 10000; ++i) {
        stream.insert(stream.end(), one.begin(), one.end());
    }
    const std::size_t chunk = one.size() * 3 / 2;
    for (std::size_t off = 0; off < stream.size(); off += chunk) {
        reader.feed(stream.data() + off, std::min(chunk, stream.size() - off));
        while (reader.next().kind == ReadResult::Kind::Message) {
            ++decoded;
        }
        EXPECT_LT(reader.buffered(), one.size());
        EXPECT_LE(reader.held(), one.size() + chunk);  // decoded bytes do not pile up
    }
    EXPECT_EQ(decoded, 10000U);
}

}  // namespace
}  // namespace needlesteer::link
