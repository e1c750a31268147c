#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

// The OpenIGTLink version 2 messages the link uses, as plain values (the wire form is the
// library's: message_reader.h unpacks, message_writer.h packs). Sizes follow the
// OpenIGTLink v2 specification: a 58-byte header (header version 1), then the body.
namespace needlesteer::link {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::size_t kHeaderSize = 58;        // IGTL_HEADER_SIZE
inline constexpr std::size_t kDeviceNameLength = 20;  // IGTL_HEADER_NAME_SIZE
inline constexpr std::size_t kTypeNameLength = 12;    // IGTL_HEADER_TYPE_SIZE

enum class MessageKind : std::uint8_t {
    String,
    Status,
    Transform,
    Sensor,
    Point,
    Image,
    GetStatus
};

const char* typeName(MessageKind kind);  // "STRING", "STATUS", ...

// STATUS body. `code` is one of igtl::StatusMessage's codes (StatusCode below).
struct StatusBody {
    int code = 1;
    std::int64_t subcode = 0;
    std::string error_name;  // at most 20 characters on the wire
    std::string text;
};

// The STATUS codes of the OpenIGTLink v2 specification that the link uses.
enum class StatusCode : int {
    Ok = 1,
    UnknownError = 2,
    Panic = 3,
    AccessDenied = 5,
    Busy = 6,
    TimeOut = 7,
    ChecksumError = 9,
    ConfigError = 10,
    UnknownInstruction = 12,
    NotReady = 13,
    HardwareFailure = 18,
    ShutDown = 19,
};

// One POINT element (the v2 POINT message holds a list of them).
struct PointElement {
    std::string name;   // at most 64 characters
    std::string group;  // at most 32 characters
    std::array<std::uint8_t, 4> rgba{255, 255, 255, 255};
    Eigen::Vector3f position{0.0F, 0.0F, 0.0F};  // mm
    float radius = 0.0F;                         // mm
    std::string owner;  // device name of the owner image, at most 20 characters
};

// An IMAGE body: one 2D or 3D block of 8-bit voxels with `components` channels
// (1 = grey, 3 = RGB), and the voxel-to-RAS geometry of the specification: the columns of
// `orientation` are the unit directions of i, j, k; `origin` is the centre of the volume.
struct ImageBody {
    std::array<int, 3> size{0, 0, 1};
    Eigen::Vector3f spacing{1.0F, 1.0F, 1.0F};  // mm per voxel
    Eigen::Matrix3f orientation = Eigen::Matrix3f::Identity();
    Eigen::Vector3f origin{0.0F, 0.0F, 0.0F};  // mm
    int components = 1;
    std::vector<std::uint8_t> voxels;  // size[0] * size[1] * size[2] * components bytes
};

// A message as received: the header's type, device name and time stamp, and the body of
// its kind (the other members stay empty).
struct DecodedMessage {
    MessageKind kind = MessageKind::String;
    std::string device;
    double timestamp_s = 0.0;  // the sender's clock, seconds since the epoch

    std::string text;                                         // STRING
    StatusBody status;                                        // STATUS
    Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();  // TRANSFORM (mm)
    std::vector<double> values;                               // SENSOR
    std::vector<PointElement> points;                         // POINT
    ImageBody image;                                          // IMAGE
};

}  // namespace needlesteer::link
