#include "core/vision/plane_rectification.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace needlesteer::vision {
namespace {

Eigen::Vector2d applyHomography(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) {
    const Eigen::Vector3d q = h * p.homogeneous();
    return q.hnormalized();
}

}  // namespace

PlaneRectification::PlaneRectification(const Eigen::Matrix3d& image_to_plane, cv::Size image_size,
                                       double px_per_mm, const Eigen::Vector2d& rectified_size_mm,
                                       const CameraModel& camera)
    : image_to_plane_(image_to_plane),
      image_size_(image_size),
      px_per_mm_(px_per_mm),
      rectified_size_mm_(rectified_size_mm),
      camera_(camera) {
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
    if (const std::string why = camera.invalidReason(cv::Size()); !why.empty()) {
        throw std::invalid_argument(why);
    }
    plane_to_image_ = image_to_plane.inverse();
    // The lens model must be one-to-one over the part of the image the rectified area
    // shows (a model fitted on the workspace may fold back beyond it, where it is unused).
    for (int j = 0; j <= 8; ++j) {
        for (int i = 0; i <= 8; ++i) {
            const Eigen::Vector3d q =
                plane_to_image_ * Eigen::Vector3d(rectified_size_mm.x() * i / 8.0,
                                                  rectified_size_mm.y() * j / 8.0, 1.0);
            if (q.z() <= 0.0) {
                continue;
            }
            const Eigen::Vector2d ideal = q.hnormalized();
            const bool in_image = ideal.x() >= 0.0 && ideal.y() >= 0.0 &&
                                  ideal.x() <= image_size.width - 1.0 &&
                                  ideal.y() <= image_size.height - 1.0;
            if (in_image && !camera.oneToOneAtIdealPixel(ideal)) {
                throw std::invalid_argument(
                    "the camera model's distortion folds back inside the rectified area");
            }
        }
    }
}

cv::Size PlaneRectification::rectifiedSize() const {
    return {static_cast<int>(std::lround(rectified_size_mm_.x() * px_per_mm_)),
            static_cast<int>(std::lround(rectified_size_mm_.y() * px_per_mm_))};
}

Eigen::Vector2d PlaneRectification::imageToPlane(const Eigen::Vector2d& image_px) const {
    return applyHomography(image_to_plane_, camera_.undistortPixel(image_px));
}

Eigen::Vector2d PlaneRectification::planeToImage(const Eigen::Vector2d& plane_mm) const {
    return camera_.distortPixel(applyHomography(plane_to_image_, plane_mm));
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
    // initUndistortRectifyMap maps each output pixel u through inv(P R) to normalised ideal
    // coordinates, distorts them and applies K. With R = I and P = G^-1 K, where G maps
    // rectified pixels to undistorted image pixels, inv(P) = K^-1 G: the output is the
    // rectified image, undistorted and rectified in one table.
    const CameraModel& camera = rectification.camera();
    const Eigen::Matrix3d g = rectification.rectifiedToImageHomography();
    Eigen::Matrix3d k;
    k << camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0;
    const Eigen::Matrix3d p = g.inverse() * k;
    cv::Matx33d new_camera;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            new_camera(r, c) = p(r, c);
        }
    }
    cv::Mat map_x, map_y;
    cv::initUndistortRectifyMap(camera.cameraMatrix(), camera.distortionCoefficients(),
                                cv::Matx33d::eye(), new_camera, size, CV_32FC1, map_x, map_y);
    // Points behind the camera's horizon, or beyond the radius where the distortion
    // polynomial folds back (it would show the image a second time), get an out-of-image
    // source: black.
    const Eigen::Matrix3d to_normalised = k.inverse() * g;
    const double max_r2 = camera.hasDistortion() ? camera.validRadius2(rectification.imageSize())
                                                 : std::numeric_limits<double>::infinity();
    for (int r = 0; r < size.height; ++r) {
        auto* mx = map_x.ptr<float>(r);
        auto* my = map_y.ptr<float>(r);
        for (int c = 0; c < size.width; ++c) {
            const Eigen::Vector3d q = to_normalised * Eigen::Vector3d(c, r, 1.0);
            if (q.z() <= 0.0 || q.head<2>().squaredNorm() > max_r2 * q.z() * q.z()) {
                mx[c] = -1e4F;
                my[c] = -1e4F;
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

void Rectifier::rectify(const cv::Mat& frame, cv::Mat& rectified, const cv::Rect& region) const {
    if (frame.size() != rectification_.imageSize()) {
        rectify(frame, rectified);  // refuses it, with the sizes
        return;
    }
    rectified.create(map_xy_.size(), frame.type());
    const cv::Rect part = region & cv::Rect(cv::Point(0, 0), map_xy_.size());
    if (part.empty()) {
        return;
    }
    // cv::remap computes each output pixel from its own table entry alone: the region's
    // tables give the region's pixels of the whole image.
    cv::Mat out = rectified(part);
    cv::remap(frame, out, map_xy_(part), map_frac_(part), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
              cv::Scalar::all(0));
}

cv::Rect Rectifier::sourceRegion(const cv::Rect& region) const {
    const cv::Size image = rectification_.imageSize();
    const cv::Rect part = region & cv::Rect(cv::Point(0, 0), map_xy_.size());
    int x0 = image.width, y0 = image.height, x1 = -1, y1 = -1;
    for (int r = part.y; r < part.y + part.height; ++r) {
        const auto* xy = map_xy_.ptr<cv::Vec2s>(r);
        for (int c = part.x; c < part.x + part.width; ++c) {
            const int x = xy[c][0], y = xy[c][1];
            if (x + 1 < 0 || y + 1 < 0 || x >= image.width || y >= image.height) {
                continue;  // all four neighbours outside: the border value, nothing read
            }
            x0 = std::min(x0, x);
            y0 = std::min(y0, y);
            x1 = std::max(x1, x + 1);
            y1 = std::max(y1, y + 1);
        }
    }
    if (x1 < 0) {
        return {};
    }
    return cv::Rect(cv::Point(x0, y0), cv::Point(x1 + 1, y1 + 1)) &
           cv::Rect(cv::Point(0, 0), image);
}

}  // namespace needlesteer::vision
