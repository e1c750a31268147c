#include "hw/camera/recorded_camera.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "hw/camera/camera_factory.h"

namespace needlesteer::camera {
namespace {

namespace fs = std::filesystem;

fs::path freshDirectory(const std::string& name) {
    const fs::path dir = fs::path(::testing::TempDir()) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

cv::Mat numbered(int k, cv::Size size = {64, 48}) {
    return cv::Mat(size, CV_8UC3, cv::Scalar(10 * k, 20, 30));
}

TEST(RecordedCamera, PlaysAnImageSequenceInFileNameOrder) {
    const fs::path dir = freshDirectory("needlesteer_sequence");
    for (int k : {2, 0, 1}) {
        cv::imwrite((dir / ("frame_" + std::to_string(1000 + k) + ".png")).string(), numbered(k));
    }
    std::ofstream(dir / "notes.txt") << "not an image";
    RecordedCamera camera(dir.string(), 10.0);
    EXPECT_TRUE(camera.isImageSequence());
    EXPECT_EQ(camera.frameCount(), 3);
    EXPECT_EQ(camera.imageSize(), cv::Size(64, 48));
    for (int k = 0; k < 3; ++k) {
        const GrabResult g = camera.grab();
        ASSERT_TRUE(g.ok()) << g.message;
        EXPECT_EQ(g.frame.index, k);
        EXPECT_DOUBLE_EQ(g.frame.t_s, k / 10.0);
        EXPECT_EQ(g.frame.image.at<cv::Vec3b>(0, 0)[0], 10 * k);
    }
    EXPECT_EQ(camera.grab().status, GrabStatus::EndOfStream);
}

TEST(RecordedCamera, ReportsAFrameOfTheWrongSizeAsAFailure) {
    const fs::path dir = freshDirectory("needlesteer_sequence_sizes");
    cv::imwrite((dir / "a.png").string(), numbered(0));
    cv::imwrite((dir / "b.png").string(), numbered(1, {32, 32}));
    RecordedCamera camera(dir.string());
    EXPECT_TRUE(camera.grab().ok());
    const GrabResult bad = camera.grab();
    EXPECT_EQ(bad.status, GrabStatus::Failed);
    EXPECT_NE(bad.message.find("b.png"), std::string::npos);
    EXPECT_NE(bad.message.find("32x32"), std::string::npos);
}

TEST(RecordedCamera, PlaysAVideoFile) {
    const fs::path dir = freshDirectory("needlesteer_video");
    const std::string path = (dir / "clip.avi").string();
    {
        cv::VideoWriter writer(path, cv::CAP_OPENCV_MJPEG,
                               cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 20.0, cv::Size(64, 48));
        ASSERT_TRUE(writer.isOpened());
        for (int k = 0; k < 5; ++k) {
            writer.write(numbered(k * 2));
        }
    }
    RecordedCamera camera(path);
    EXPECT_FALSE(camera.isImageSequence());
    EXPECT_EQ(camera.imageSize(), cv::Size(64, 48));
    EXPECT_DOUBLE_EQ(camera.framesPerSecond(), 20.0);
    int frames = 0;
    for (GrabResult g = camera.grab(); g.ok(); g = camera.grab()) {
        EXPECT_EQ(g.frame.index, frames);
        EXPECT_NEAR(g.frame.t_s, frames / 20.0, 1e-6);
        ++frames;
    }
    EXPECT_EQ(frames, 5);
}

TEST(RecordedCamera, RefusesWhatItCannotPlayNamingThePath) {
    const auto message = [](const std::string& path) {
        try {
            RecordedCamera camera(path);
        } catch (const CameraError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(message("/nonexistent/clip.avi").find("/nonexistent/clip.avi: no such file"),
              std::string::npos);
    const fs::path empty = freshDirectory("needlesteer_empty_sequence");
    EXPECT_NE(message(empty.string()).find("holds no image"), std::string::npos);
    const fs::path text = empty / "clip.avi";
    std::ofstream(text) << "this is not a video";
    EXPECT_NE(message(text.string()).find("not a video file"), std::string::npos);
}

TEST(CameraFactory, ChoosesTheBackendFromTheName) {
    EXPECT_EQ(cameraKindOf("sim"), CameraKind::Simulated);
    EXPECT_EQ(cameraKindOf("0"), CameraKind::Device);
    EXPECT_EQ(cameraKindOf("/dev/video2"), CameraKind::Device);
    EXPECT_EQ(cameraKindOf("recordings/run1"), CameraKind::Recording);
    EXPECT_EQ(cameraKindOf("clip.mp4"), CameraKind::Recording);
    const auto sim = openCamera("sim");
    EXPECT_EQ(sim->id(), "sim");
    EXPECT_TRUE(sim->grab().ok());
    EXPECT_THROW(openCamera(""), CameraError);
}

}  // namespace
}  // namespace needlesteer::camera
