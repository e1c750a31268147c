#include "hw/link/message_writer.h"

#include <igtlImageMessage.h>
#include <igtlPointMessage.h>
#include <igtlSensorMessage.h>
#include <igtlStatusMessage.h>
#include <igtlStringMessage.h>
#include <igtlTimeStamp.h>
#include <igtlTransformMessage.h>

#include <cstring>
#include <stdexcept>

#include "hw/link/message_reader.h"

namespace needlesteer::link {

namespace {

template <typename Message>
typename Message::Pointer create(const std::string& device) {
    if (!isValidDeviceName(device)) {
        throw std::invalid_argument("OpenIGTLink device name '" + device +
                                    "' is not 1 to 20 printable ASCII characters");
    }
    auto message = Message::New();
    message->SetDeviceName(device.c_str());
    auto now = igtl::TimeStamp::New();
    now->GetTime();
    message->SetTimeStamp(now);
    return message;
}

template <typename Pointer>
Bytes packed(const Pointer& message) {
    message->Pack();
    const auto* begin = static_cast<const std::uint8_t*>(message->GetPackPointer());
    return Bytes(begin, begin + message->GetPackSize());
}

}  // namespace

Bytes encodeString(const std::string& device, const std::string& text) {
    if (text.size() > 65535) {
        throw std::invalid_argument("STRING text of " + std::to_string(text.size()) +
                                    " bytes; at most 65535 fit its length field");
    }
    auto message = create<igtl::StringMessage>(device);
    message->SetEncoding(106);  // UTF-8 (IANA MIBenum); JSON is UTF-8
    message->SetString(text.c_str());
    return packed(message);
}

Bytes encodeStatus(const std::string& device, const StatusBody& status) {
    auto message = create<igtl::StatusMessage>(device);
    message->SetCode(status.code);
    message->SetSubCode(status.subcode);
    message->SetErrorName(status.error_name.substr(0, 19).c_str());
    message->SetStatusString(status.text.c_str());
    return packed(message);
}

Bytes encodeTransform(const std::string& device, const Eigen::Matrix4d& transform) {
    auto message = create<igtl::TransformMessage>(device);
    igtl::Matrix4x4 matrix;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
            matrix[r][c] = static_cast<float>(transform(r, c));
        }
    }
    message->SetMatrix(matrix);
    return packed(message);
}

Bytes encodeSensor(const std::string& device, const std::vector<double>& values) {
    if (values.size() > 255) {
        throw std::invalid_argument("SENSOR of " + std::to_string(values.size()) +
                                    " values; at most 255 fit one message");
    }
    auto message = create<igtl::SensorMessage>(device);
    message->SetLength(static_cast<unsigned int>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) {
        message->SetValue(static_cast<unsigned int>(i), values[i]);
    }
    return packed(message);
}

Bytes encodePoints(const std::string& device, const std::vector<PointElement>& points) {
    auto message = create<igtl::PointMessage>(device);
    for (const PointElement& p : points) {
        auto element = igtl::PointElement::New();
        element->SetName(p.name.substr(0, 63).c_str());
        element->SetGroupName(p.group.substr(0, 31).c_str());
        element->SetRGBA(p.rgba[0], p.rgba[1], p.rgba[2], p.rgba[3]);
        element->SetPosition(p.position.x(), p.position.y(), p.position.z());
        element->SetRadius(p.radius);
        element->SetOwner(p.owner.substr(0, 19).c_str());
        message->AddPointElement(element);
    }
    return packed(message);
}

Bytes encodeImage(const std::string& device, const ImageBody& image) {
    const std::size_t expected =
        static_cast<std::size_t>(image.size[0]) * image.size[1] * image.size[2] * image.components;
    if (image.size[0] <= 0 || image.size[1] <= 0 || image.size[2] <= 0 || image.size[0] > 65535 ||
        image.size[1] > 65535 || image.size[2] > 65535 || image.components < 1 ||
        image.components > 255 || image.voxels.size() != expected) {
        throw std::invalid_argument("IMAGE of " + std::to_string(image.voxels.size()) +
                                    " bytes does not match its size and components");
    }
    auto message = create<igtl::ImageMessage>(device);
    int size[3] = {image.size[0], image.size[1], image.size[2]};
    message->SetDimensions(size);
    message->SetSpacing(image.spacing.x(), image.spacing.y(), image.spacing.z());
    message->SetScalarTypeToUint8();
    message->SetNumComponents(image.components);
    message->SetCoordinateSystem(igtl::ImageMessage::COORDINATE_RAS);
    float t[3], s[3], n[3];
    for (int r = 0; r < 3; ++r) {
        t[r] = image.orientation(r, 0);
        s[r] = image.orientation(r, 1);
        n[r] = image.orientation(r, 2);
    }
    message->SetNormals(t, s, n);
    message->SetOrigin(image.origin.x(), image.origin.y(), image.origin.z());
    message->AllocateScalars();
    std::memcpy(message->GetScalarPointer(), image.voxels.data(), image.voxels.size());
    return packed(message);
}

Bytes encodeGetStatus(const std::string& device) {
    return packed(create<igtl::GetStatusMessage>(device));
}

}  // namespace needlesteer::link
