#include <gtest/gtest.h>

#include <Eigen/LU>

#include "core/common/angles.h"
#include "hw/link/slicer_geometry.h"

namespace needlesteer::link {
namespace {

TEST(SlicerGeometry, ThePlaneIsSlicersCoronalPlaneSeenFromTheFront) {
    const Eigen::Matrix3d m = planeToRas();
    EXPECT_NEAR(m.determinant(), 1.0, 1e-12);  // a rotation, not a mirror
    EXPECT_TRUE((m * m.transpose()).isIdentity(1e-12));
    EXPECT_TRUE(pointRas({10.0, 20.0}).isApprox(Eigen::Vector3d(10.0, 0.0, -20.0)));
}

TEST(SlicerGeometry, TipPoseCarriesTheHeadingAsItsXAxis) {
    Configuration q;
    q.position = {5.0, 7.0};
    q.angle_rad = degToRad(30.0);
    const Eigen::Matrix4d pose = tipPoseRas(q);
    // heading (cos 30, sin 30) in the plane: R = cos 30, S = -sin 30
    EXPECT_NEAR(pose(0, 0), std::cos(degToRad(30.0)), 1e-12);
    EXPECT_NEAR(pose(2, 0), -0.5, 1e-12);
    EXPECT_NEAR(pose(1, 2), 1.0, 1e-12);  // the plane normal is anterior
    const Eigen::Vector3d origin = pose.block<3, 1>(0, 3);
    EXPECT_TRUE(origin.isApprox(Eigen::Vector3d(5.0, 0.0, -7.0)));
}

TEST(SlicerGeometry, FrameOriginIsTheCentreOfTheImageAndBadFramesAreRefused) {
    PlaneFrame frame;
    frame.width = 640;
    frame.height = 480;
    frame.channels = 3;
    frame.pixels.resize(640 * 480 * 3);
    frame.mm_per_pixel = 0.25;
    frame.first_pixel_mm = {-10.0, 4.0};
    const ImageBody image = toImage(frame);
    EXPECT_EQ(image.components, 3);
    EXPECT_FLOAT_EQ(image.spacing.x(), 0.25F);
    // centre: x = -10 + 0.25 * 639 / 2 = 69.875, y = 4 + 0.25 * 479 / 2 = 63.875
    EXPECT_NEAR(image.origin.x(), 69.875F, 1e-4);
    EXPECT_NEAR(image.origin.z(), -63.875F, 1e-4);
    EXPECT_NEAR(image.orientation(2, 1), -1.0F, 1e-6);  // rows run inferior

    frame.pixels.pop_back();
    EXPECT_THROW(toImage(frame), std::invalid_argument);
    frame.pixels.push_back(0);
    frame.mm_per_pixel = 0.0;
    EXPECT_THROW(toImage(frame), std::invalid_argument);
}

}  // namespace
}  // namespace needlesteer::link
