#include "hw/camera/pinhole_camera.h"

#include <Eigen/Geometry>

#include "core/common/angles.h"

namespace needlesteer::camera {

Eigen::Matrix3d PinholeCamera::intrinsics() const {
    const double f = focalLengthPx();
    Eigen::Matrix3d k;
    k << f, 0.0, 0.5 * (image_size.width - 1), 0.0, f, 0.5 * (image_size.height - 1), 0.0, 0.0, 1.0;
    return k;
}

Eigen::Matrix3d PinholeCamera::worldToCameraRotation() const {
    // Camera axes start aligned with the plane frame (image x right, y down, optical axis
    // +z into the plane) and are tilted/rolled in the camera's own frame.
    const Eigen::Matrix3d camera_to_world =
        (Eigen::AngleAxisd(degToRad(tilt_y_deg), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(degToRad(tilt_x_deg), Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(degToRad(roll_deg), Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    return camera_to_world.transpose();
}

Eigen::Vector3d PinholeCamera::centreOfProjection() const {
    const Eigen::Vector3d axis = worldToCameraRotation().transpose() * Eigen::Vector3d::UnitZ();
    return Eigen::Vector3d(look_at_mm.x(), look_at_mm.y(), 0.0) - distance_mm * axis;
}

Eigen::Matrix3d PinholeCamera::planeToImage() const {
    const Eigen::Matrix3d r = worldToCameraRotation();
    const Eigen::Vector3d t = -r * centreOfProjection();
    Eigen::Matrix3d rt;
    rt.col(0) = r.col(0);
    rt.col(1) = r.col(1);
    rt.col(2) = t;
    Eigen::Matrix3d h = intrinsics() * rt;
    return h / h(2, 2);
}

}  // namespace needlesteer::camera
