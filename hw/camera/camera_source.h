#pragma once

#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include "core/vision/camera_frame.h"

// The one camera interface (docs/architecture.md, "Libraries"): a live device, a recorded video or
// image sequence, and the simulated camera are interchangeable implementations, chosen at
// start-up (camera_factory.h). A source is opened by its constructor — which throws
// CameraError with a message naming the device and what went wrong — and closed by its
// destructor. grab() blocks until the next frame (a live or real-time paced source) and is
// called from one thread, the camera thread.
namespace needlesteer::camera {

class CameraError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

enum class GrabStatus {
    Frame,        // `frame` holds the next image
    EndOfStream,  // a recording has no more frames
    Failed,       // the device stopped delivering: `message` says why
};

struct GrabResult {
    GrabStatus status = GrabStatus::Failed;
    vision::CameraFrame frame;
    std::string message;

    bool ok() const { return status == GrabStatus::Frame; }
};

class CameraSource {
  public:
    virtual ~CameraSource() = default;

    // What the calibration file records as the camera ("sim", "/dev/video0", a path).
    virtual std::string id() const = 0;
    // The size of the frames grab() delivers (the device's actual size, which may differ
    // from the one requested).
    virtual cv::Size imageSize() const = 0;
    virtual double framesPerSecond() const = 0;

    virtual GrabResult grab() = 0;
};

}  // namespace needlesteer::camera
