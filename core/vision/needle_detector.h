#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/geometry/configuration.h"

// Finds the needle in one rectified frame by following it: the needle is a thin dark curve
// (a ridge of darkness) that starts where the follower is put on it — the entry point, or a
// point on the shaft behind the predicted tip — and its tip is where the ridge ends. Each
// step looks sideways for the ridge centre; the darkness is measured relative to the two
// sides of the curve, so shadows, lighting gradients and tinted obstacles (broad, or
// edges with one dark side) do not look like a needle, and the needle stays visible when
// it enters a shadow. The tip is located to sub-pixel accuracy where the darkness along
// the axis falls to half its value on the shaft.
namespace needlesteer::vision {

struct NeedleDetectorConfig {
    double needle_diameter_mm = 0.8;
    double step_mm = 0.5;                // ridge-following step
    double lateral_search_mm = 0.6;      // sideways search of each step, once on the needle
    double start_search_mm = 2.0;        // sideways search at the start point
    double min_contrast = 0.12;          // relative darkness below which there is no needle
    double gap_tolerance_mm = 1.0;       // a shorter break in the ridge is bridged...
    double confirm_after_gap_mm = 1.5;   // ...when this much needle follows it (not a bubble)
    double min_visible_length_mm = 3.0;  // a shorter dark streak is not a needle
    double heading_fit_mm = 5.0;         // needle length the tip orientation is fitted on
    double curvature_fit_mm = 16.0;      // needle length the local curvature is fitted on
    double max_length_mm = 300.0;
};

enum class DetectionFailure {
    None,
    NoNeedleAtStart,  // nothing needle-like where the follower was put
    TooShort,         // a dark streak shorter than min_visible_length_mm
    LeavesImage,      // the needle runs out of the rectified image: its tip is not seen
    BadInput,         // empty image, bad start
};

const char* toString(DetectionFailure failure);

struct NeedleDetection {
    DetectionFailure failure = DetectionFailure::NoNeedleAtStart;
    Configuration tip;               // plane mm, radians
    double contrast = 0.0;           // median relative darkness along the shaft, 0..1
    double end_sharpness = 0.0;      // 1: the darkness stops at the tip; 0: fades out
    double visible_length_mm = 0.0;  // followed length
    // Signed curvature of the last curvature_fit_mm of needle (NaN when less is visible
    // than half of that): the image's own estimate, independent of the prior.
    double measured_curvature_per_mm = 0.0;
    std::vector<Eigen::Vector2d> centreline_mm;  // followed ridge centres, start to tip

    bool found() const { return failure == DetectionFailure::None; }
};

class NeedleDetector {
  public:
    NeedleDetector(const NeedleDetectorConfig& config, double px_per_mm);

    const NeedleDetectorConfig& config() const { return config_; }
    double pxPerMm() const { return px_per_mm_; }

    // Follows the needle in `gray` (8-bit, the rectified image) from `start` (plane mm,
    // heading along the needle towards its tip). `curvature_per_mm` is the expected signed
    // curvature: it steers the follower, and it corrects the orientation fitted over the
    // last millimetres to the orientation at the tip itself when too little needle is
    // visible to measure the curvature in the image. Only the pixels inside `region` (of
    // `gray`; empty: all of it) are read: a needle running out of it leaves the image.
    NeedleDetection follow(const cv::Mat& gray, const Configuration& start, double curvature_per_mm,
                           const cv::Rect& region = {}) const;

  private:
    struct Ridge {
        bool found = false;
        Eigen::Vector2d centre_px;
        double contrast = 0.0;
    };
    double ridgeResponse(const cv::Mat& gray, const Eigen::Vector2d& p,
                         const Eigen::Vector2d& tangent) const;
    Ridge searchAcross(const cv::Mat& gray, const cv::Rect& region, const Eigen::Vector2d& p,
                       const Eigen::Vector2d& tangent, double half_width_px) const;
    // Whether every sample ridgeResponse takes around `p` lies inside `region`.
    bool insideImage(const cv::Rect& region, const Eigen::Vector2d& p) const;

    NeedleDetectorConfig config_;
    double px_per_mm_;
    double side_offset_px_;  // where the background beside the needle is read
};

}  // namespace needlesteer::vision
