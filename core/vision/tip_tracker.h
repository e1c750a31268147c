#pragma once

#include <limits>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/geometry/configuration.h"
#include "core/vision/needle_detector.h"
#include "core/vision/tip_kalman_filter.h"

// Automatic tip tracking, the paper's stated future work (section IV-B: "this interface
// could be replaced by an image processing module with object tracking"): from each
// rectified frame, the tip configuration q_tip in plane millimetres with a confidence, for
// the adaptive replanning exactly as an operator click. It combines the needle detector
// (one frame) with a Kalman filter whose prior is the insertion model, fed by the caller
// with the predicted motion since the last frame — never with the simulated truth. When
// the needle cannot be seen it says so (found = false, then state Lost) rather than
// guessing.
namespace needlesteer::vision {

// What the insertion model predicts since the previous frame: the depth the robot inserted
// and the curvature the plan expects (kappa = kappa_max (1 - DC), (2), signed). A NaN depth
// means "not known" (e.g. offline video): the tracker then uses its own estimate of the
// insertion speed with a wide uncertainty.
struct InsertionPrior {
    double depth_increment_mm = std::numeric_limits<double>::quiet_NaN();
    double curvature_per_mm = 0.0;
};

enum class TrackState {
    Searching,  // not seen since the start: waiting for the needle to enter at the entry
    Tracking,   // following it (possibly coasting a few frames without a measurement)
    Lost,       // no good measurement for too long: searching again from the entry
};

const char* toString(TrackState state);

struct TipTrackerConfig {
    NeedleDetectorConfig detector;
    TipFilterNoise filter;
    double measurement_sigma_mm = 0.1;
    double measurement_sigma_deg = 0.6;
    double entry_sigma_mm = 1.5;  // how well the entry point is known
    double entry_sigma_deg = 4.0;
    double shaft_back_mm = 20.0;  // tracking puts the follower this far behind the prediction
    double gate_chi2 = 16.27;     // 3 dof, 99.9 %
    double min_confidence = 0.5;
    int misses_before_lost = 6;
    // Once tracking, a frame is read only around the needle: the box of the entry, the path
    // the tip was tracked along and its prediction, widened by this much (the detector's
    // start and tip searches reach 2 mm) and by three standard deviations of the prediction.
    double region_margin_mm = 8.0;
};

struct TipEstimate {
    TrackState state = TrackState::Searching;
    bool found = false;  // a measurement was accepted in this frame
    Configuration tip;   // filtered q_tip (plane mm, rad); meaningful when found
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
    // The curvature the needle is following: the prior's plus the filter's learnt error.
    double curvature_per_mm = 0.0;
    double confidence = 0.0;  // 0..1, of this frame's measurement
    Configuration measured;   // this frame's raw detection (when a detection was made)
    cv::Rect region;          // the part of the frame update() read (regionOfInterest)
    std::string reason;       // why not found
};

class TipTracker {
  public:
    // `px_per_mm` of the rectified frames; `entry` is q_init, where the needle enters.
    TipTracker(const TipTrackerConfig& config, double px_per_mm, const Configuration& entry);

    // Restarts from the entry (a new insertion). The reference image is kept.
    void reset(const Configuration& entry);

    // A rectified frame of the empty phantom (before the needle enters), averaged over the
    // frames given. With a reference, the needle is looked for in the ratio of each frame
    // to it, scaled by the frame's overall exposure: what was there before the insertion —
    // old needle tracks, bubbles, obstacles, shadows — cancels, and so do the camera's
    // exposure and white-balance changes. Frames of another size than the first are refused
    // (false).
    bool addReferenceFrame(const cv::Mat& rectified_empty_phantom);
    void clearReference();
    bool hasReference() const { return reference_frames_ > 0; }

    // One rectified frame (8-bit BGR or grey) and the insertion model's prediction since
    // the previous frame. Only the pixels inside regionOfInterest(prior, its size) are read.
    TipEstimate update(const cv::Mat& rectified, const InsertionPrior& prior);

    // The part of a rectified frame of `size` that the next update() with `prior` reads:
    // all of it until the needle is tracked (and when it is lost), then the box around the
    // needle that config().region_margin_mm describes. A camera that can deliver a region
    // (or a simulated one that renders it) need give only this.
    cv::Rect regionOfInterest(const InsertionPrior& prior, cv::Size size) const;

    const TipTrackerConfig& config() const { return config_; }

    TrackState state() const { return state_; }
    const NeedleDetection& lastDetection() const { return last_detection_; }

  private:
    // The depth increment the filter's prediction uses and its uncertainty (negative: the
    // filter's default), from the prior or, without a depth, the tracker's own speed.
    std::pair<double, double> predictionStep(const InsertionPrior& prior) const;
    double confidenceOf(const NeedleDetection& detection) const;
    Eigen::Matrix3d measurementCovariance(const NeedleDetection& detection,
                                          double confidence) const;
    Configuration shaftPointBehind(const Configuration& tip, double curvature,
                                   double back_mm) const;

    TipTrackerConfig config_;
    NeedleDetector detector_;
    TipKalmanFilter filter_;
    Configuration entry_;
    TrackState state_ = TrackState::Searching;
    int misses_ = 0;
    double speed_mm_per_frame_ = 0.0;  // own estimate, for a prior without depth
    bool speed_known_ = false;
    Configuration last_accepted_;
    // The box (plane mm) of the entry and of every tip the filter held while tracking.
    Eigen::Vector2d path_min_mm_ = Eigen::Vector2d::Zero();
    Eigen::Vector2d path_max_mm_ = Eigen::Vector2d::Zero();
    int frames_since_accepted_ = 0;
    NeedleDetection last_detection_;
    cv::Mat gray_;
    // The reference: the running sum of the grey frames, their mean, its inverse scaled to
    // 128, and the mask of where it is bright enough to divide by.
    cv::Mat reference_sum_;
    cv::Mat reference_level_;
    cv::Mat reference_inverse_;
    cv::Mat reference_mask_;
    int reference_frames_ = 0;
    cv::Mat gray_float_, normalised_;
};

}  // namespace needlesteer::vision
