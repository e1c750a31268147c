#include "hw/link/slicer_geometry.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace needlesteer::link {

Eigen::Matrix3d planeToRas() {
    Eigen::Matrix3d m;
    // columns: where the plane's x, y and z axes point in RAS
    m << 1.0, 0.0, 0.0,  //
        0.0, 0.0, 1.0,   //
        0.0, -1.0, 0.0;
    return m;
}

Eigen::Vector3d pointRas(const Eigen::Vector2d& plane_mm) {
    return planeToRas() * Eigen::Vector3d(plane_mm.x(), plane_mm.y(), 0.0);
}

Eigen::Matrix4d tipPoseRas(const Configuration& tip) {
    const double c = std::cos(tip.angle_rad);
    const double s = std::sin(tip.angle_rad);
    Eigen::Matrix3d in_plane;
    in_plane << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;  // rotation by phi about the normal
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose.block<3, 3>(0, 0) = planeToRas() * in_plane;
    pose.block<3, 1>(0, 3) = pointRas(tip.position);
    return pose;
}

ImageBody toImage(const PlaneFrame& frame) {
    if (frame.width <= 0 || frame.height <= 0 || (frame.channels != 1 && frame.channels != 3) ||
        frame.pixels.size() !=
            static_cast<std::size_t>(frame.width) * frame.height * frame.channels ||
        !(frame.mm_per_pixel > 0.0) || !std::isfinite(frame.mm_per_pixel)) {
        throw std::invalid_argument("frame of " + std::to_string(frame.width) + "x" +
                                    std::to_string(frame.height) + "x" +
                                    std::to_string(frame.channels) +
                                    " does not match its pixel buffer, channels (1 or 3) or "
                                    "resolution (> 0 mm per pixel)");
    }
    ImageBody image;
    image.size = {frame.width, frame.height, 1};
    const auto spacing = static_cast<float>(frame.mm_per_pixel);
    image.spacing = {spacing, spacing, spacing};
    image.orientation = planeToRas().cast<float>();
    const Eigen::Vector2d centre =
        frame.first_pixel_mm +
        frame.mm_per_pixel * Eigen::Vector2d(frame.width - 1, frame.height - 1) / 2.0;
    image.origin = pointRas(centre).cast<float>();
    image.components = frame.channels;
    image.voxels = frame.pixels;
    return image;
}

}  // namespace needlesteer::link
