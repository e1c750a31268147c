#include "core/session/frame_codec.h"

#include <algorithm>

#include <opencv2/imgcodecs.hpp>

#include "core/session/session_error.h"

namespace needlesteer {

EncodedFrame encodeFrame(const cv::Mat& image, double t_s, std::int64_t frame_index, int quality) {
    if (image.empty() || image.depth() != CV_8U ||
        (image.channels() != 3 && image.channels() != 1)) {
        throw SessionError("frame " + std::to_string(frame_index) +
                           ": expected a non-empty 8-bit BGR or grey image");
    }
    EncodedFrame frame;
    frame.t_s = t_s;
    frame.frame_index = frame_index;
    frame.width = image.cols;
    frame.height = image.rows;
    const std::vector<int> params = {cv::IMWRITE_JPEG_QUALITY, std::clamp(quality, 1, 100)};
    if (!cv::imencode(".jpg", image, frame.data, params)) {
        throw SessionError("frame " + std::to_string(frame_index) + ": JPEG encoding failed");
    }
    return frame;
}

cv::Mat decodeFrame(const EncodedFrame& frame) {
    if (frame.data.empty() || frame.encoding != "jpeg") {
        return {};
    }
    try {
        return cv::imdecode(frame.data, cv::IMREAD_COLOR);
    } catch (const cv::Exception&) {
        return {};
    }
}

}  // namespace needlesteer
