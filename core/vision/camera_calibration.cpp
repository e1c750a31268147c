#include "core/vision/camera_calibration.h"

#include <ctime>

namespace needlesteer::vision {

std::string imageSizeMismatch(const CameraCalibration& calibration, cv::Size frame_size) {
    if (calibration.image_size == frame_size) {
        return {};
    }
    return "the calibration was made for " + std::to_string(calibration.image_size.width) +
           "x" + std::to_string(calibration.image_size.height) + " images but the camera gives " +
           std::to_string(frame_size.width) + "x" + std::to_string(frame_size.height) +
           "; calibrate again at this resolution";
}

std::string currentUtcDate() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

}  // namespace needlesteer::vision
