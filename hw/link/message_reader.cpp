#include "hw/link/message_reader.h"

#include <igtlImageMessage.h>
#include <igtlMessageHeader.h>
#include <igtlPointMessage.h>
#include <igtlSensorMessage.h>
#include <igtlStatusMessage.h>
#include <igtlStringMessage.h>
#include <igtlTransformMessage.h>

#include <cmath>
#include <cstring>
#include <optional>

namespace needlesteer::link {

const char* typeName(MessageKind kind) {
    switch (kind) {
        case MessageKind::String:
            return "STRING";
        case MessageKind::Status:
            return "STATUS";
        case MessageKind::Transform:
            return "TRANSFORM";
        case MessageKind::Sensor:
            return "SENSOR";
        case MessageKind::Point:
            return "POINT";
        case MessageKind::Image:
            return "IMAGE";
        case MessageKind::GetStatus:
            return "GET_STATUS";
    }
    return "?";
}

namespace {

// Body layouts of the OpenIGTLink v2 specification (igtl_*.h), checked before unpacking.
constexpr std::size_t kStringHeader = 4;  // encoding, length
constexpr std::size_t kStatusFixed = 30;  // code, subcode, error name[20]
constexpr std::size_t kStatusMaxText = 4096;
constexpr std::size_t kTransformBody = 48;  // 12 float32
constexpr std::size_t kSensorHeader = 10;   // larray, status, unit
constexpr std::size_t kPointElement = 136;
constexpr std::size_t kMaxPoints = 256;
constexpr std::size_t kImageHeader = 72;
constexpr std::uint16_t kEncodingAscii = 3;   // IANA MIBenum US-ASCII
constexpr std::uint16_t kEncodingUtf8 = 106;  // IANA MIBenum UTF-8

std::uint64_t readBigEndian(const std::uint8_t* p, int bytes) {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) {
        v = (v << 8) | p[i];
    }
    return v;
}

std::optional<MessageKind> kindOf(const std::string& type) {
    for (const MessageKind k :
         {MessageKind::String, MessageKind::Status, MessageKind::Transform, MessageKind::Sensor,
          MessageKind::Point, MessageKind::Image, MessageKind::GetStatus}) {
        if (type == typeName(k)) {
            return k;
        }
    }
    return std::nullopt;
}

// A fixed-width, NUL-padded header field: the text before the first NUL, and whether only
// NULs follow it and every character passes `allowed`.
bool readPaddedField(const std::uint8_t* p, std::size_t width, bool (*allowed)(std::uint8_t),
                     std::string& text) {
    text.clear();
    std::size_t i = 0;
    for (; i < width && p[i] != 0; ++i) {
        if (!allowed(p[i])) {
            return false;
        }
        text.push_back(static_cast<char>(p[i]));
    }
    for (; i < width; ++i) {
        if (p[i] != 0) {
            return false;
        }
    }
    return true;
}

bool typeChar(std::uint8_t c) {
    return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}
bool printableChar(std::uint8_t c) {
    return c >= 0x20 && c <= 0x7e;
}

bool hasNul(const std::uint8_t* p, std::size_t width) {
    return std::memchr(p, 0, width) != nullptr;
}

std::size_t maxBody(MessageKind kind, const ReaderPolicy& policy) {
    switch (kind) {
        case MessageKind::String:
            return kStringHeader + policy.max_string_bytes;
        case MessageKind::Status:
            return kStatusFixed + kStatusMaxText;
        case MessageKind::Transform:
            return kTransformBody;
        case MessageKind::Sensor:
            return kSensorHeader + 255 * 8;
        case MessageKind::Point:
            return kPointElement * kMaxPoints;
        case MessageKind::Image:
            return kImageHeader + policy.max_image_bytes;
        case MessageKind::GetStatus:
            return 0;
    }
    return 0;
}

// The body's own structure, so that the library's UnpackBody never reads past the body.
std::string bodyProblem(MessageKind kind, const std::uint8_t* b, std::size_t n) {
    switch (kind) {
        case MessageKind::String: {
            if (n < kStringHeader) {
                return "STRING body of " + std::to_string(n) + " bytes; expected at least 4";
            }
            const auto encoding = readBigEndian(b, 2);
            const auto length = readBigEndian(b + 2, 2);
            if (encoding != kEncodingAscii && encoding != kEncodingUtf8) {
                return "STRING encoding " + std::to_string(encoding) +
                       "; expected 3 (US-ASCII) or 106 (UTF-8)";
            }
            if (length != n - kStringHeader) {
                return "STRING length field " + std::to_string(length) + " but " +
                       std::to_string(n - kStringHeader) + " bytes follow";
            }
            return "";
        }
        case MessageKind::Status:
            if (n < kStatusFixed + 1 || b[n - 1] != 0 || !hasNul(b + 10, 20)) {
                return "STATUS body is not code, subcode, a 20-byte error name and a "
                       "NUL-terminated text";
            }
            return "";
        case MessageKind::Transform:
            return n == kTransformBody
                       ? ""
                       : "TRANSFORM body of " + std::to_string(n) + " bytes; expected 48";
        case MessageKind::Sensor:
            if (n < kSensorHeader || n != kSensorHeader + 8 * std::size_t{b[0]}) {
                return "SENSOR body of " + std::to_string(n) + " bytes does not hold its " +
                       (n ? std::to_string(b[0]) : std::string("?")) + " values";
            }
            return "";
        case MessageKind::Point:
            if (n % kPointElement != 0) {
                return "POINT body of " + std::to_string(n) + " bytes; expected a multiple of 136";
            }
            for (std::size_t off = 0; off < n; off += kPointElement) {
                if (!hasNul(b + off, 64) || !hasNul(b + off + 64, 32) ||
                    !hasNul(b + off + 116, 20)) {
                    return "POINT element names are not NUL-terminated";
                }
            }
            return "";
        case MessageKind::Image: {
            if (n < kImageHeader) {
                return "IMAGE body of " + std::to_string(n) + " bytes; expected at least 72";
            }
            const std::uint8_t components = b[2];
            const std::uint8_t scalar = b[3];
            if (readBigEndian(b, 2) != 1 || components == 0 || scalar != 3) {
                return "IMAGE header is not version 1 with 8-bit unsigned voxels";
            }
            std::uint64_t voxels = 1;
            for (int axis = 0; axis < 3; ++axis) {
                const auto size = readBigEndian(b + 6 + 2 * axis, 2);
                const auto offset = readBigEndian(b + 60 + 2 * axis, 2);
                const auto sub = readBigEndian(b + 66 + 2 * axis, 2);
                if (sub == 0 || offset + sub > size) {
                    return "IMAGE sub-volume lies outside the volume";
                }
                voxels *= sub;
            }
            if (n != kImageHeader + voxels * components) {
                return "IMAGE body of " + std::to_string(n) + " bytes; its header announces " +
                       std::to_string(kImageHeader + voxels * components);
            }
            return "";
        }
        case MessageKind::GetStatus:
            return n == 0 ? "" : "GET_STATUS carries a body";
    }
    return "unknown message kind";
}

template <typename Message>
typename Message::Pointer unpackWithCrc(const igtl::MessageHeader::Pointer& header,
                                        const std::uint8_t* body) {
    auto message = Message::New();
    message->SetMessageHeader(header);
    message->AllocatePack();
    std::memcpy(message->GetPackBodyPointer(), body, message->GetPackBodySize());
    if ((message->Unpack(1) & igtl::MessageHeader::UNPACK_BODY) == 0) {
        return nullptr;  // the body's CRC-64 does not match the header's
    }
    return message;
}

ReadResult refused(std::string reason, StatusCode code, const std::string& type,
                   const std::string& device) {
    ReadResult r;
    r.kind = ReadResult::Kind::Rejected;
    r.reason = std::move(reason);
    r.code = code;
    r.type = type;
    r.device = device;
    return r;
}

}  // namespace

bool isValidDeviceName(const std::string& name) {
    if (name.empty() || name.size() > kDeviceNameLength) {
        return false;
    }
    for (const char c : name) {
        if (!printableChar(static_cast<std::uint8_t>(c))) {
            return false;
        }
    }
    return true;
}

MessageReader::MessageReader(ReaderPolicy policy) : policy_(std::move(policy)) {}

void MessageReader::feed(const std::uint8_t* data, std::size_t size) {
    if (failed_ || size == 0) {
        return;
    }
    if (consumed_ > 0) {
        // Drops what was decoded, so the buffer holds at most one partial message plus
        // the new bytes however long the stream runs.
        buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(consumed_));
        consumed_ = 0;
    }
    buffer_.insert(buffer_.end(), data, data + size);
}

ReadResult MessageReader::next() {
    ReadResult result;
    if (failed_) {
        result.kind = ReadResult::Kind::Fatal;
        result.reason = failure_;
        return result;
    }
    if (buffered() < kHeaderSize) {
        return result;
    }
    const std::uint8_t* h = buffer_.data() + consumed_;
    auto fail = [&](std::string reason) {
        failed_ = true;
        failure_ = std::move(reason);
        buffer_.clear();
        consumed_ = 0;
        result.kind = ReadResult::Kind::Fatal;
        result.reason = failure_;
        result.code = StatusCode::UnknownInstruction;
        return result;
    };

    const auto version = readBigEndian(h, 2);
    if (version != 1 && !(version == 2 && policy_.allow_header_version_2)) {
        return fail("header version " + std::to_string(version) +
                    "; expected 1 (OpenIGTLink protocol version 2)");
    }
    std::string type;
    if (!readPaddedField(h + 2, kTypeNameLength, typeChar, type) || type.empty()) {
        return fail("the header's type name is not 1 to 12 characters of A-Z, 0-9, _");
    }
    result.type = type;
    std::string device;
    const bool device_ok =
        readPaddedField(h + 14, kDeviceNameLength, printableChar, device) && !device.empty();
    result.device = device;
    const std::uint64_t body_size = readBigEndian(h + 42, 8);
    const auto kind = kindOf(type);
    const bool decodable = kind && version == 1 && policy_.accepted.count(*kind) != 0;
    const std::size_t limit =
        decodable ? maxBody(*kind, policy_)
                  : std::max(policy_.max_skipped_body, kind ? maxBody(*kind, policy_) : 0);
    if (body_size > limit) {
        return fail(type + " header announces a body of " + std::to_string(body_size) +
                    " bytes; at most " + std::to_string(limit) + " expected");
    }
    if (buffered() < kHeaderSize + body_size) {
        return result;  // wait for the rest of the body
    }
    const std::uint8_t* body = h + kHeaderSize;
    consumed_ += kHeaderSize + body_size;

    if (!decodable) {
        return refused("message type " + type + " is not accepted here",
                       StatusCode::UnknownInstruction, type, device);
    }
    if (!device_ok) {
        return refused("device name is not 1 to 20 printable ASCII characters",
                       StatusCode::ConfigError, type, device);
    }
    if (const std::string problem = bodyProblem(*kind, body, body_size); !problem.empty()) {
        return refused(problem, StatusCode::ConfigError, type, device);
    }
    return decode(h, body, body_size, *kind, type, device);
}

ReadResult MessageReader::decode(const std::uint8_t* header_bytes, const std::uint8_t* body,
                                 std::size_t body_size, MessageKind kind, const std::string& type,
                                 const std::string& device) {
    auto header = igtl::MessageHeader::New();
    header->InitPack();
    std::memcpy(header->GetPackPointer(), header_bytes, kHeaderSize);
    header->Unpack();

    ReadResult result;
    result.kind = ReadResult::Kind::Message;
    result.type = type;
    result.device = device;
    DecodedMessage& m = result.message;
    m.kind = kind;
    m.device = device;
    unsigned int sec = 0;
    unsigned int frac = 0;
    header->GetTimeStamp(&sec, &frac);
    m.timestamp_s = sec + frac / 4294967296.0;

    const ReadResult bad_crc =
        refused(type + " body fails its CRC-64 check", StatusCode::ChecksumError, type, device);
    auto finite = [](double v) { return std::isfinite(v); };
    switch (kind) {
        case MessageKind::String: {
            auto s = unpackWithCrc<igtl::StringMessage>(header, body);
            if (!s) {
                return bad_crc;
            }
            m.text = s->GetString();
            break;
        }
        case MessageKind::Status: {
            auto s = unpackWithCrc<igtl::StatusMessage>(header, body);
            if (!s) {
                return bad_crc;
            }
            m.status.code = s->GetCode();
            m.status.subcode = s->GetSubCode();
            m.status.error_name = s->GetErrorName();
            m.status.text = s->GetStatusString();
            break;
        }
        case MessageKind::Transform: {
            auto t = unpackWithCrc<igtl::TransformMessage>(header, body);
            if (!t) {
                return bad_crc;
            }
            igtl::Matrix4x4 matrix;
            t->GetMatrix(matrix);
            for (int r = 0; r < 4; ++r) {
                for (int c = 0; c < 4; ++c) {
                    m.transform(r, c) = matrix[r][c];
                }
            }
            if (!m.transform.allFinite()) {
                return refused("TRANSFORM holds a non-finite value", StatusCode::ConfigError, type,
                               device);
            }
            break;
        }
        case MessageKind::Sensor: {
            auto s = unpackWithCrc<igtl::SensorMessage>(header, body);
            if (!s) {
                return bad_crc;
            }
            m.values.resize(s->GetLength());
            for (unsigned int i = 0; i < s->GetLength(); ++i) {
                m.values[i] = s->GetValue(i);
                if (!finite(m.values[i])) {
                    return refused("SENSOR holds a non-finite value", StatusCode::ConfigError, type,
                                   device);
                }
            }
            break;
        }
        case MessageKind::Point: {
            auto p = unpackWithCrc<igtl::PointMessage>(header, body);
            if (!p) {
                return bad_crc;
            }
            for (int i = 0; i < p->GetNumberOfPointElement(); ++i) {
                igtl::PointElement::Pointer e;
                p->GetPointElement(i, e);
                PointElement out;
                out.name = e->GetName();
                out.group = e->GetGroupName();
                e->GetRGBA(out.rgba.data());
                e->GetPosition(out.position.data());
                out.radius = e->GetRadius();
                out.owner = e->GetOwner();
                if (!out.position.allFinite() || !std::isfinite(out.radius)) {
                    return refused("POINT holds a non-finite value", StatusCode::ConfigError, type,
                                   device);
                }
                m.points.push_back(out);
            }
            break;
        }
        case MessageKind::Image: {
            auto img = unpackWithCrc<igtl::ImageMessage>(header, body);
            if (!img) {
                return bad_crc;
            }
            ImageBody& out = m.image;
            img->GetDimensions(out.size.data());
            img->GetSpacing(out.spacing.data());
            img->GetOrigin(out.origin.data());
            float t[3], s[3], n[3];
            img->GetNormals(t, s, n);
            for (int r = 0; r < 3; ++r) {
                out.orientation(r, 0) = t[r];
                out.orientation(r, 1) = s[r];
                out.orientation(r, 2) = n[r];
            }
            out.components = img->GetNumComponents();
            const auto* voxels = static_cast<const std::uint8_t*>(img->GetScalarPointer());
            out.voxels.assign(voxels, voxels + (body_size - kImageHeader));
            break;
        }
        case MessageKind::GetStatus:
            break;
    }
    return result;
}

}  // namespace needlesteer::link
