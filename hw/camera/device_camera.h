#pragma once

#include <chrono>
#include <string>

#include <opencv2/videoio.hpp>

#include "hw/camera/camera_source.h"

// A live camera through OpenCV's VideoCapture (V4L2 on Linux), opened by index ("0") or by
// device path ("/dev/video2"). The paper's webcam is 1280x720; that is the default request.
namespace needlesteer::camera {

struct DeviceCameraRequest {
    std::string device = "0";  // index or /dev/video path
    cv::Size image_size{1280, 720};
    double fps = 30.0;
    double latency_ms = 0.0;  // exposure to delivery: subtracted from the arrival time
};

class DeviceCamera final : public CameraSource {
  public:
    // Throws CameraError when the device does not exist or cannot be opened or delivers
    // no frame; the message names the device.
    explicit DeviceCamera(const DeviceCameraRequest& request);

    std::string id() const override { return request_.device; }
    cv::Size imageSize() const override { return actual_size_; }
    double framesPerSecond() const override { return actual_fps_; }
    GrabResult grab() override;

  private:
    DeviceCameraRequest request_;
    cv::VideoCapture capture_;
    cv::Size actual_size_;
    double actual_fps_ = 0.0;
    std::int64_t next_index_ = 0;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace needlesteer::camera
