#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

// The simulated camera's geometry: an ideal pinhole (no lens distortion) looking at the
// phantom plane from in front, a few degrees off perpendicular, as section VI-A's webcam
// ("4.21 mm focal length and 1280x720 video resolution") that "is not exactly parallel"
// to the phantom. The plane frame is the scenario's: millimetres, x right, y down, z = x
// cross y pointing away from the camera.
namespace needlesteer::camera {

struct PinholeCamera {
    cv::Size image_size{1280, 720};
    double focal_length_mm = 4.21;
    double pixel_pitch_mm = 0.003;  // a 1/4" 720p sensor: 3 um pixels
    // Pose: the optical axis passes through `look_at_mm` on the plane, the centre of
    // projection is `distance_mm` from it; the camera is then tilted about its own x axis
    // (image rows) and y axis (image columns) and rolled about the optical axis.
    Eigen::Vector2d look_at_mm{50.0, 75.0};
    double distance_mm = 380.0;
    double tilt_x_deg = 3.0;
    double tilt_y_deg = -2.0;
    double roll_deg = 0.5;

    double focalLengthPx() const { return focal_length_mm / pixel_pitch_mm; }
    Eigen::Matrix3d intrinsics() const;
    // World (plane frame, z = 0 on the plane) to camera rotation and camera centre.
    Eigen::Matrix3d worldToCameraRotation() const;
    Eigen::Vector3d centreOfProjection() const;
    // Homography of plane millimetres to image pixels (OpenCV convention: pixel centres at
    // integer coordinates): K [r1 r2 t].
    Eigen::Matrix3d planeToImage() const;
};

}  // namespace needlesteer::camera
