#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/configuration.h"
#include "hw/link/message_types.h"

// Where the insertion plane lies in 3D Slicer's patient frame (RAS, mm). The plane frame
// is the rectified image (x right, y down, z = x cross y away from the camera); it is
// shown as Slicer's coronal plane, seen from the front:
//     R = x,   A = z,   S = -y,
// a proper rotation, so the image appears upright in the Coronal view and the needle tip,
// the target and the frame overlay in 3D. docs/slicer.md explains how to view them.
namespace needlesteer::link {

// The rotation taking plane-frame vectors to RAS.
Eigen::Matrix3d planeToRas();

// The tip configuration q = (x, y, phi) as a RAS pose: its x axis is the needle heading,
// its z axis the plane normal, its origin the tip.
Eigen::Matrix4d tipPoseRas(const Configuration& tip);
Eigen::Vector3d pointRas(const Eigen::Vector2d& plane_mm);

// A rectified camera frame: 8-bit grey (1 channel) or RGB (3 channels), rows top-down,
// with the plane-frame position of the centre of pixel (0, 0) and the resolution.
struct PlaneFrame {
    int width = 0;
    int height = 0;
    int channels = 1;
    std::vector<std::uint8_t> pixels;  // width * height * channels, row-major
    double mm_per_pixel = 1.0;
    Eigen::Vector2d first_pixel_mm{0.0, 0.0};
};

// The IMAGE body for a frame: i along the plane's x, j along its y (rows down), one slice;
// the OpenIGTLink origin is the centre of the volume.
ImageBody toImage(const PlaneFrame& frame);

}  // namespace needlesteer::link
