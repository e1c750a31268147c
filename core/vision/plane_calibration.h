#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/vision/chessboard.h"

// Camera-to-plane calibration from chessboard views (section VI-A): the metric
// rectification homography [14], the image resolution by least squares, and the
// reprojection error in millimetres, with a refusal and its reason when the views cannot
// give a trustworthy calibration.
namespace needlesteer::vision {

struct PlaneCalibrationOptions {
    // Plane position of the first view's first inner corner: lets the operator (or the
    // simulated rig) put the board at a known place so that the plane frame, whose origin
    // is the rectified image's top-left corner, is the frame the scenario uses.
    Eigen::Vector2d board_origin_mm{0.0, 0.0};
    double max_rms_mm = 0.5;  // refuse a calibration whose RMS error is above this
    // Rectified output resolution; 0 picks the camera's own, rounded to 0.5 px/mm.
    double px_per_mm = 0.0;
    // Rectified area [0, w] x [0, h] mm; zeros take the camera image's footprint.
    Eigen::Vector2d rectified_size_mm{0.0, 0.0};
};

enum class CalibrationRefusal {
    None,
    BoardNotFound,  // no view with the board
    TooFewCorners,  // fewer corners than a homography needs robustly
    Degenerate,     // board too small, seen edge-on, or the plane's horizon in the image
    RmsTooHigh,     // the fit leaves more error than max_rms_mm
};

const char* toString(CalibrationRefusal refusal);

struct PlaneCalibration {
    CalibrationRefusal refusal = CalibrationRefusal::None;
    std::string reason;     // empty when accepted
    int refused_view = -1;  // the view a per-view refusal is about, -1 otherwise

    Eigen::Matrix3d image_to_plane = Eigen::Matrix3d::Identity();  // normalised: h33 = 1
    double resolution_mm_per_px = 0.0;  // of the camera image, by least squares
    double rms_error_mm = 0.0;          // corners mapped to the plane vs the board model
    int views_used = 0;
    std::vector<double> view_rms_mm;
    // In-plane board pose of every view (x_mm, y_mm, angle_rad); view 0 is the reference.
    std::vector<Eigen::Vector3d> view_pose;
    double px_per_mm = 0.0;
    Eigen::Vector2d rectified_size_mm{0.0, 0.0};

    bool accepted() const { return refusal == CalibrationRefusal::None; }
};

// Calibrates from the detected corners of one or more views (each in the canonical order
// of detectChessboard). The camera is fixed; the board may be moved within the plane
// between views to cover more of the image: view 0 fixes the plane frame and every other
// view's in-plane pose is estimated together with the homography. The homography starts
// from the direct linear solution (cv::findHomography) and is refined by Levenberg-
// Marquardt (Eigen) on the transfer error in millimetres.
PlaneCalibration calibratePlane(const std::vector<std::vector<cv::Point2f>>& views,
                                const ChessboardSpec& spec, cv::Size image_size,
                                const PlaneCalibrationOptions& options = {});

// The camera's resolution (mm per pixel) by least squares over the distances between
// neighbouring corners: argmin_r sum (square_mm - r d_px)^2, as the paper did.
double resolutionByLeastSquares(const std::vector<std::vector<cv::Point2f>>& views,
                                const ChessboardSpec& spec);

}  // namespace needlesteer::vision
