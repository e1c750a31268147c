#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

// Camera frames as the session stores them: JPEG bytes (OpenCV's codec, libjpeg-turbo on
// Debian) with the frame's session time and the camera's own frame index.
namespace needlesteer {

struct EncodedFrame {
    double t_s = 0.0;              // capture time on the session clock
    std::int64_t frame_index = 0;  // the camera's running frame number
    int width = 0;
    int height = 0;
    std::string encoding = "jpeg";
    std::vector<std::uint8_t> data;
};

// Encodes an 8-bit BGR (or grey) image; throws SessionError for an empty or unsupported
// image. `quality` is libjpeg's 1..100.
EncodedFrame encodeFrame(const cv::Mat& image, double t_s, std::int64_t frame_index, int quality);

// Decodes to BGR; an empty Mat when the bytes are not a readable image (a damaged blob
// degrades the review to "no frame", never crashes it).
cv::Mat decodeFrame(const EncodedFrame& frame);

}  // namespace needlesteer
