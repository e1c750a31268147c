#include "hw/camera/camera_factory.h"

#include <cctype>

#include "hw/camera/recorded_camera.h"

namespace needlesteer::camera {

CameraKind cameraKindOf(const std::string& spec) {
    if (spec == "sim") {
        return CameraKind::Simulated;
    }
    if (spec.rfind("/dev/", 0) == 0) {
        return CameraKind::Device;
    }
    bool digits = !spec.empty() && spec.size() <= 3;
    for (char c : spec) {
        digits = digits && std::isdigit(static_cast<unsigned char>(c)) != 0;
    }
    return digits ? CameraKind::Device : CameraKind::Recording;
}

std::unique_ptr<CameraSource> openCamera(const std::string& spec,
                                         const CameraOpenOptions& options) {
    if (spec.empty()) {
        throw CameraError(
            "camera: no camera named (expected sim, an index, /dev/videoN or a "
            "recording)");
    }
    switch (cameraKindOf(spec)) {
        case CameraKind::Simulated:
            return std::make_unique<SimulatedCamera>(options.simulated, options.simulated_scene);
        case CameraKind::Device:
            return std::make_unique<DeviceCamera>(DeviceCameraRequest{
                spec, options.image_size, options.fps, options.device_latency_ms});
        case CameraKind::Recording:
            return std::make_unique<RecordedCamera>(spec, options.fps);
    }
    throw CameraError("camera " + spec + ": unknown kind");
}

}  // namespace needlesteer::camera
