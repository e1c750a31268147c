#pragma once

#include <cstdint>
#include <limits>

#include <opencv2/core.hpp>

// One camera image as every camera source delivers it (hw/camera) and the vision code
// consumes it. A value type, so the GUI and the tests can use frames without a device.
namespace needlesteer::vision {

struct CameraFrame {
    cv::Mat image;           // 8-bit BGR, the camera's own image size
    double t_s = 0.0;        // capture time: the source's clock, seconds from its start
    std::int64_t index = 0;  // 0, 1, 2, ... in capture order
    // The capture instant on std::chrono::steady_clock (seconds since its epoch), the clock
    // the robot's telemetry history is kept on: where the source knows it (a live camera, the
    // simulated one in real time), NaN otherwise (a recording).
    double steady_s = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace needlesteer::vision
