#pragma once

#include <string>
#include <vector>

#include "hw/link/message_types.h"

// Packs OpenIGTLink version 2 messages with the library's message classes (header, body
// and CRC-64 by igtl::MessageBase::Pack), stamped with the sender's clock. A device name
// that is not 1 to 20 printable characters is a programming error: std::invalid_argument.
namespace needlesteer::link {

Bytes encodeString(const std::string& device, const std::string& text);
Bytes encodeStatus(const std::string& device, const StatusBody& status);
Bytes encodeTransform(const std::string& device, const Eigen::Matrix4d& transform);
Bytes encodeSensor(const std::string& device, const std::vector<double>& values);  // <= 255
Bytes encodePoints(const std::string& device, const std::vector<PointElement>& points);
Bytes encodeImage(const std::string& device, const ImageBody& image);
Bytes encodeGetStatus(const std::string& device);

}  // namespace needlesteer::link
