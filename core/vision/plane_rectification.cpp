#include "core/vision/plane_rectification.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

namespace needlesteer::vision {
namespace {

Eigen::Vector2d applyHomography(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) {
    const Eigen::Vector3d q = h * p.homogeneous();
    return q.hnormalized();
}

}  // namespace

PlaneRectification::PlaneRectification(const Eigen::Matrix3d& image_to_plane, cv::Size image_size,
                                       double px_per_mm, const Eigen::Vector2d& rectified_size_mm)
    : image_to_plane_(image_to_plane),
      image_size_(image_size),
      px_per_mm_(px_per_mm),
      rectified_size_mm_(rectified_size_mm) {
    if (!image_to_plane.allFinite() ||
        Eigen::FullPivLU<Eigen::Matrix3d>(image_to_plane).rank() < 3) {
        throw std::invalid_argument("the rectification homography is singular or not finite");
    }
    if (!(px_per_mm > 0.0) || !std::isfinite(px_per_mm)) {
        throw std::invalid_argument("the rectified resolution must be a positive px/mm");
    }
    if (!(rectified_size_mm.x() > 0.0) || !(rectified_size_mm.y() > 0.0) ||
        !rectified_size_mm.allFinite()) {
        throw std::invalid_argument("the rectified area must have a positive size in mm");
    }
    if (image_size.width <= 0 || image_size.height <= 0) {
        throw std::invalid_argument("the camera image size must be positive");
    }
    plane_to_image_ = image_to_plane.inverse();
}

cv::Size PlaneRectification::rectifiedSize() const {
    return {static_cast<int>(std::lround(rectified_size_mm_.x() * px_per_mm_)),
            static_cast<int>(std::lround(rectified_size_mm_.y() * px_per_mm_))};
}

Eigen::Vector2d PlaneRectification::imageToPlane(const Eigen::Vector2d& image_px) const {
    return applyHomography(image_to_plane_, image_px);
}

Eigen::Vector2d PlaneRectification::planeToImage(const Eigen::Vector2d& plane_mm) const {
    return applyHomography(plane_to_image_, plane_mm);
}

Eigen::Matrix3d PlaneRectification::rectifiedToImageHomography() const {
    // Rectified pixel (c, r) -> plane ((c + 0.5) / p, (r + 0.5) / p) -> image.
    Eigen::Matrix3d rectified_to_plane;
    rectified_to_plane << 1.0 / px_per_mm_, 0.0, 0.5 / px_per_mm_,  //
        0.0, 1.0 / px_per_mm_, 0.5 / px_per_mm_,                    //
        0.0, 0.0, 1.0;
    return plane_to_image_ * rectified_to_plane;
}

Rectifier::Rectifier(const PlaneRectification& rectification) : rectification_(rectification) {
    const cv::Size size = rectification.rectifiedSize();
    if (size.width <= 0 || size.height <= 0) {
        throw std::invalid_argument("the rectified image would be empty");
    }
    const Eigen::Matrix3d m = rectification.rectifiedToImageHomography();
    cv::Mat map_x(size, CV_32FC1);
    cv::Mat map_y(size, CV_32FC1);
    for (int r = 0; r < size.height; ++r) {
        auto* mx = map_x.ptr<float>(r);
        auto* my = map_y.ptr<float>(r);
        for (int c = 0; c < size.width; ++c) {
            const Eigen::Vector3d q = m * Eigen::Vector3d(c, r, 1.0);
            // Points behind the camera's horizon get an out-of-image source: black.
            if (q.z() <= 0.0) {
                mx[c] = -1e4F;
                my[c] = -1e4F;
            } else {
                mx[c] = static_cast<float>(q.x() / q.z());
                my[c] = static_cast<float>(q.y() / q.z());
            }
        }
    }
    // The fixed-point form makes cv::remap several times faster than float maps.
    cv::convertMaps(map_x, map_y, map_xy_, map_frac_, CV_16SC2);
}

void Rectifier::rectify(const cv::Mat& frame, cv::Mat& rectified) const {
    if (frame.size() != rectification_.imageSize()) {
        const cv::Size want = rectification_.imageSize();
        throw std::invalid_argument("frame of " + std::to_string(frame.cols) + "x" +
                                    std::to_string(frame.rows) +
                                    " pixels, but the calibration was made for " +
                                    std::to_string(want.width) + "x" + std::to_string(want.height));
    }
    cv::remap(frame, rectified, map_xy_, map_frac_, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
              cv::Scalar::all(0));
}

}  // namespace needlesteer::vision
