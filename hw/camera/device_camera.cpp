#include "hw/camera/device_camera.h"

#include <sys/stat.h>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace needlesteer::camera {
namespace {

bool isIndex(const std::string& device) {
    if (device.empty() || device.size() > 3) {
        return false;
    }
    for (char c : device) {
        if (c < '0' || c > '9') {
            return false;
        }
    }
    return true;
}

}  // namespace

DeviceCamera::DeviceCamera(const DeviceCameraRequest& request) : request_(request) {
    const std::string name = "camera " + request.device;
    if (request.image_size.width <= 0 || request.image_size.height <= 0 || !(request.fps > 0.0)) {
        throw CameraError(name + ": the requested size and frame rate must be positive");
    }
    bool opened = false;
    if (isIndex(request.device)) {
        const int index = std::atoi(request.device.c_str());
        // V4L2 names the device; checking it first gives a clear message instead of
        // OpenCV's warning when no camera is attached.
        const std::string path = "/dev/video" + request.device;
        struct stat info {};
        if (::stat(path.c_str(), &info) != 0) {
            throw CameraError(name + ": no such camera (" + path +
                              " does not exist; is the camera connected?)");
        }
        opened = capture_.open(index, cv::CAP_V4L2);
    } else {
        struct stat info {};
        if (::stat(request.device.c_str(), &info) != 0) {
            throw CameraError(name + ": no such device (" + std::strerror(errno) + ")");
        }
        if (!S_ISCHR(info.st_mode)) {
            throw CameraError(name + ": not a camera device (expected a /dev/video* node)");
        }
        opened = capture_.open(request.device, cv::CAP_V4L2);
    }
    if (!opened || !capture_.isOpened()) {
        throw CameraError(name +
                          ": the device exists but could not be opened (in use by another "
                          "program, or no permission?)");
    }
    capture_.set(cv::CAP_PROP_FRAME_WIDTH, request.image_size.width);
    capture_.set(cv::CAP_PROP_FRAME_HEIGHT, request.image_size.height);
    capture_.set(cv::CAP_PROP_FPS, request.fps);
    cv::Mat probe;
    if (!capture_.read(probe) || probe.empty()) {
        throw CameraError(name + ": the device opened but delivered no frame");
    }
    // The driver may pick another size than the one requested: record the real one, so a
    // calibration made at another size is refused.
    actual_size_ = probe.size();
    actual_fps_ = capture_.get(cv::CAP_PROP_FPS);
    if (!(actual_fps_ > 0.0)) {
        actual_fps_ = request.fps;
    }
    start_ = std::chrono::steady_clock::now();
}

GrabResult DeviceCamera::grab() {
    GrabResult result;
    if (!capture_.read(result.frame.image) || result.frame.image.empty()) {
        result.status = GrabStatus::Failed;
        result.message = "camera " + request_.device + ": the device stopped delivering frames";
        return result;
    }
    result.status = GrabStatus::Frame;
    // V4L2 hands over a frame when it is complete: its exposure was the configured latency
    // before its arrival.
    const auto exposure = std::chrono::steady_clock::now() -
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double, std::milli>(request_.latency_ms));
    result.frame.t_s = std::chrono::duration<double>(exposure - start_).count();
    result.frame.steady_s = std::chrono::duration<double>(exposure.time_since_epoch()).count();
    result.frame.index = next_index_++;
    return result;
}

}  // namespace needlesteer::camera
