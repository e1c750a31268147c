#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/vision/camera_model.h"

// The metric rectification of section VI-A: the lens model that undistorts camera pixels,
// the homography that maps undistorted pixels to plane millimetres, and the rectified image
// the console shows, a metric view of the phantom plane at a chosen px/mm whose top-left
// corner is the plane frame's origin (docs/architecture.md, "Frames and units"). Every
// pixel-to-plane mapping of the project goes through this class, so the lens model is
// applied everywhere or nowhere.
namespace needlesteer::vision {

// Pixel convention: OpenCV's, pixel centres at integer coordinates, so rectified pixel
// (c, r) covers plane [c, c + 1) / px_per_mm x [r, r + 1) / px_per_mm and its centre is
// plane ((c + 0.5) / px_per_mm, (r + 0.5) / px_per_mm).
class PlaneRectification {
  public:
    PlaneRectification() = default;
    // `image_to_plane` maps homogeneous undistorted image pixels (of `camera`; with the
    // default model, which has no distortion, the camera's own pixels) to homogeneous plane
    // millimetres. Throws std::invalid_argument for a singular homography, a non-positive
    // px/mm or size, or an unusable camera model.
    PlaneRectification(const Eigen::Matrix3d& image_to_plane, cv::Size image_size, double px_per_mm,
                       const Eigen::Vector2d& rectified_size_mm, const CameraModel& camera = {});

    const CameraModel& camera() const { return camera_; }

    const Eigen::Matrix3d& imageToPlaneHomography() const { return image_to_plane_; }
    const Eigen::Matrix3d& planeToImageHomography() const { return plane_to_image_; }
    cv::Size imageSize() const { return image_size_; }
    double pxPerMm() const { return px_per_mm_; }
    const Eigen::Vector2d& rectifiedSizeMm() const { return rectified_size_mm_; }
    cv::Size rectifiedSize() const;

    // Camera pixel (as the camera delivers it, distorted) to plane mm and back.
    Eigen::Vector2d imageToPlane(const Eigen::Vector2d& image_px) const;
    Eigen::Vector2d planeToImage(const Eigen::Vector2d& plane_mm) const;
    Eigen::Vector2d rectifiedPixelToPlane(const Eigen::Vector2d& rectified_px) const {
        return (rectified_px.array() + 0.5).matrix() / px_per_mm_;
    }
    Eigen::Vector2d planeToRectifiedPixel(const Eigen::Vector2d& plane_mm) const {
        return ((plane_mm * px_per_mm_).array() - 0.5).matrix();
    }
    // Maps homogeneous rectified pixels to homogeneous undistorted camera image pixels.
    Eigen::Matrix3d rectifiedToImageHomography() const;

  private:
    Eigen::Matrix3d image_to_plane_ = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d plane_to_image_ = Eigen::Matrix3d::Identity();
    cv::Size image_size_{0, 0};
    double px_per_mm_ = 1.0;
    Eigen::Vector2d rectified_size_mm_{0.0, 0.0};
    CameraModel camera_;
};

// Rectifies camera frames: the look-up tables are built once from the lens model and the
// homography together (cv::initUndistortRectifyMap with the rectified image as its "new
// camera"), so a frame costs one cv::remap (bilinear) and is undistorted on the way. Safe to call
// from several threads (const, no hidden state).
class Rectifier {
  public:
    explicit Rectifier(const PlaneRectification& rectification);

    const PlaneRectification& rectification() const { return rectification_; }

    // Writes the rectified image into `rectified` (reallocated only when its size or type
    // differs). Throws std::invalid_argument when the frame's size is not the calibrated
    // camera image size: a calibration is only valid for the image size it was made at.
    void rectify(const cv::Mat& frame, cv::Mat& rectified) const;

    // Rectifies `region` of the rectified image only: `rectified` is (re)allocated at the
    // rectified size, its pixels inside `region` are those rectify() writes there, the rest
    // is left as it was. They are computed from the frame's pixels inside
    // sourceRegion(region) alone, so a frame need only be valid there.
    void rectify(const cv::Mat& frame, cv::Mat& rectified, const cv::Rect& region) const;
    // The camera pixels that rectifying `region` reads (each output pixel reads the 2 x 2
    // pixels around its source; empty when the region shows nothing of the frame).
    cv::Rect sourceRegion(const cv::Rect& region) const;

  private:
    PlaneRectification rectification_;
    cv::Mat map_xy_;    // CV_16SC2: integer source pixel
    cv::Mat map_frac_;  // CV_16UC1: interpolation table index
};

}  // namespace needlesteer::vision
