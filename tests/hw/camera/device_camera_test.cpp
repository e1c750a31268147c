#include "hw/camera/device_camera.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hw/camera/camera_factory.h"

// There is no camera on the test machines: what can be tested of the live backend is that
// an absent or wrong device is refused with a message naming it, never a crash or a hang.
namespace needlesteer::camera {
namespace {

std::string openError(const DeviceCameraRequest& request) {
    try {
        DeviceCamera camera(request);
    } catch (const CameraError& e) {
        return e.what();
    }
    return "";
}

TEST(DeviceCamera, RefusesADevicePathThatDoesNotExist) {
    const std::string message = openError({"/dev/video97", {1280, 720}, 30.0});
    EXPECT_NE(message.find("camera /dev/video97"), std::string::npos) << message;
    EXPECT_NE(message.find("no such device"), std::string::npos) << message;
}

TEST(DeviceCamera, RefusesAnIndexWithoutACamera) {
    if (std::filesystem::exists("/dev/video63")) {
        GTEST_SKIP() << "this machine has a /dev/video63";
    }
    const std::string message = openError({"63", {1280, 720}, 30.0});
    EXPECT_NE(message.find("camera 63: no such camera (/dev/video63 does not exist"),
              std::string::npos)
        << message;
}

TEST(DeviceCamera, RefusesSomethingThatIsNotADevice) {
    const std::string path = ::testing::TempDir() + "needlesteer_not_a_camera";
    std::ofstream(path) << "x";
    // Named as a device path through the factory's rules.
    const std::string message = openError({path, {1280, 720}, 30.0});
    EXPECT_NE(message.find("not a camera device"), std::string::npos) << message;
    std::filesystem::remove(path);
}

TEST(DeviceCamera, RefusesANonsenseRequest) {
    EXPECT_NE(openError({"0", {0, 720}, 30.0}).find("must be positive"), std::string::npos);
    EXPECT_NE(openError({"0", {1280, 720}, 0.0}).find("must be positive"), std::string::npos);
}

TEST(DeviceCamera, TheFactoryPassesTheErrorOn) {
    EXPECT_THROW(openCamera("/dev/video98"), CameraError);
}

}  // namespace
}  // namespace needlesteer::camera
