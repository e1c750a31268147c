#include "core/vision/plane_rectification.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace needlesteer::vision {
namespace {

// Image px -> plane mm for a camera at 4 px/mm whose image origin sees plane (-10, -5).
Eigen::Matrix3d simpleImageToPlane() {
    Eigen::Matrix3d h;
    h << 0.25, 0.0, -10.0, 0.0, 0.25, -5.0, 0.0, 0.0, 1.0;
    return h;
}

TEST(PlaneRectification, MapsBetweenImageAndPlaneBothWays) {
    const PlaneRectification r(simpleImageToPlane(), {640, 480}, 2.0, {100.0, 80.0});
    EXPECT_TRUE(r.imageToPlane({40.0, 20.0}).isApprox(Eigen::Vector2d(0.0, 0.0)));
    EXPECT_TRUE(r.planeToImage({10.0, 10.0}).isApprox(Eigen::Vector2d(80.0, 60.0)));
    EXPECT_EQ(r.rectifiedSize(), cv::Size(200, 160));
    // Rectified pixel (c, r) covers plane [c, c + 1) / px_per_mm: its centre is half a
    // pixel in.
    EXPECT_TRUE(r.rectifiedPixelToPlane({0.0, 0.0}).isApprox(Eigen::Vector2d(0.25, 0.25)));
    EXPECT_TRUE(r.planeToRectifiedPixel({5.25, 1.25}).isApprox(Eigen::Vector2d(10.0, 2.0)));
}

TEST(PlaneRectification, RefusesNonsense) {
    EXPECT_THROW(PlaneRectification(Eigen::Matrix3d::Zero(), {640, 480}, 2.0, {10, 10}),
                 std::invalid_argument);
    EXPECT_THROW(PlaneRectification(simpleImageToPlane(), {640, 480}, 0.0, {10, 10}),
                 std::invalid_argument);
    EXPECT_THROW(PlaneRectification(simpleImageToPlane(), {640, 480}, 2.0, {0, 10}),
                 std::invalid_argument);
}

TEST(Rectifier, ResamplesTheFrameOntoThePlaneGrid) {
    const PlaneRectification r(simpleImageToPlane(), {640, 480}, 2.0, {100.0, 80.0});
    const Rectifier rectifier(r);
    cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(200, 200, 200));
    // A dark square covering plane [20, 30] x [10, 20] mm: image px [120, 160) x [60, 100).
    cv::rectangle(frame, cv::Rect(120, 60, 40, 40), cv::Scalar(10, 20, 30), cv::FILLED);
    cv::Mat out;
    rectifier.rectify(frame, out);
    ASSERT_EQ(out.size(), cv::Size(200, 160));
    ASSERT_EQ(out.type(), CV_8UC3);
    // Inside the square at plane (25, 15) mm = rectified (49.5, 29.5); outside at (35, 15).
    EXPECT_EQ(out.at<cv::Vec3b>(29, 49), cv::Vec3b(10, 20, 30));
    EXPECT_EQ(out.at<cv::Vec3b>(29, 70), cv::Vec3b(200, 200, 200));
    // Plane x < 0... is not in the rectified image; what the camera does not see is black:
    // plane (95, 75) is image (420, 320), seen; the image ends at plane x = 150.
    EXPECT_EQ(out.at<cv::Vec3b>(150, 190), cv::Vec3b(200, 200, 200));
}

TEST(Rectifier, RefusesAFrameOfAnotherSize) {
    const Rectifier rectifier(PlaneRectification(simpleImageToPlane(), {640, 480}, 2.0, {50, 50}));
    cv::Mat out;
    try {
        rectifier.rectify(cv::Mat(720, 1280, CV_8UC3), out);
        FAIL() << "a 1280x720 frame passed a 640x480 calibration";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("1280x720"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("640x480"), std::string::npos);
    }
}

}  // namespace
}  // namespace needlesteer::vision
