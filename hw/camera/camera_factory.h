#pragma once

#include <memory>
#include <string>

#include "hw/camera/camera_source.h"
#include "hw/camera/device_camera.h"
#include "hw/camera/simulated_camera.h"

// Opens the camera an operator or a command names: "sim" (the simulated camera), a device
// index ("0") or path ("/dev/video2"), or a recording (a video file or a directory of
// images). The one place that chooses a backend.
namespace needlesteer::camera {

struct CameraOpenOptions {
    cv::Size image_size{1280, 720};  // requested of a live device
    double fps = 30.0;               // requested of a live device; dates an image sequence
    double device_latency_ms = 0.0;  // a live device's exposure-to-delivery delay
    SimulatedCameraConfig simulated;
    PhantomScene simulated_scene;
};

enum class CameraKind { Simulated, Device, Recording };

// What `spec` names, without opening it.
CameraKind cameraKindOf(const std::string& spec);

// Throws CameraError naming `spec` when it cannot be opened.
std::unique_ptr<CameraSource> openCamera(const std::string& spec,
                                         const CameraOpenOptions& options = {});

}  // namespace needlesteer::camera
