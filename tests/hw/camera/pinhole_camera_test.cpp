#include "hw/camera/pinhole_camera.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace needlesteer::camera {
namespace {

Eigen::Vector2d project(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) {
    return (h * p.homogeneous()).hnormalized();
}

TEST(PinholeCamera, TheFrontoParallelWebcamSeesThePlaneAtFocalLengthOverDistance) {
    PinholeCamera camera;
    camera.tilt_x_deg = camera.tilt_y_deg = camera.roll_deg = 0.0;
    // The paper's webcam: 4.21 mm lens, 3 um pixels -> 1403.3 px; at 380 mm, 3.693 px/mm.
    EXPECT_NEAR(camera.focalLengthPx(), 1403.33, 0.01);
    const Eigen::Matrix3d h = camera.planeToImage();
    const Eigen::Vector2d centre = project(h, camera.look_at_mm);
    EXPECT_NEAR(centre.x(), 639.5, 1e-9);
    EXPECT_NEAR(centre.y(), 359.5, 1e-9);
    const Eigen::Vector2d right = project(h, camera.look_at_mm + Eigen::Vector2d(10.0, 0.0));
    const Eigen::Vector2d down = project(h, camera.look_at_mm + Eigen::Vector2d(0.0, 10.0));
    EXPECT_NEAR((right - centre).x(), 10.0 * 1403.333 / 380.0, 1e-3);
    EXPECT_NEAR((down - centre).y(), 10.0 * 1403.333 / 380.0, 1e-3);
    EXPECT_NEAR((right - centre).y(), 0.0, 1e-9);
}

TEST(PinholeCamera, ATiltMakesTheScaleVaryAcrossTheImage) {
    PinholeCamera camera;
    camera.tilt_x_deg = 5.0;
    camera.tilt_y_deg = 0.0;
    camera.roll_deg = 0.0;
    const Eigen::Matrix3d h = camera.planeToImage();
    // The look-at point still projects to the principal point.
    EXPECT_TRUE(project(h, camera.look_at_mm).isApprox(Eigen::Vector2d(639.5, 359.5), 1e-9));
    const auto scale_at = [&](double y) {
        return (project(h, {50.0, y + 1.0}) - project(h, {50.0, y})).norm();
    };
    // One side of the plane is nearer the camera than the other: perspective.
    EXPECT_GT(std::abs(scale_at(10.0) - scale_at(140.0)), 0.05);
    // The centre of projection is `distance_mm` from the look-at point, in front (z < 0).
    EXPECT_NEAR((camera.centreOfProjection() - Eigen::Vector3d(50.0, 75.0, 0.0)).norm(), 380.0,
                1e-9);
    EXPECT_LT(camera.centreOfProjection().z(), 0.0);
}

}  // namespace
}  // namespace needlesteer::camera
