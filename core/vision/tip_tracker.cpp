#include "core/vision/tip_tracker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "core/common/angles.h"

namespace needlesteer::vision {

const char* toString(TrackState state) {
    switch (state) {
        case TrackState::Searching:
            return "searching";
        case TrackState::Tracking:
            return "tracking";
        case TrackState::Lost:
            return "lost";
    }
    return "?";
}

TipTracker::TipTracker(const TipTrackerConfig& config, double px_per_mm, const Configuration& entry)
    : config_(config),
      detector_(config.detector, px_per_mm),
      filter_(config.filter),
      entry_(entry) {
    reset(entry);
}

void TipTracker::reset(const Configuration& entry) {
    entry_ = entry;
    state_ = TrackState::Searching;
    misses_ = 0;
    speed_known_ = false;
    speed_mm_per_frame_ = 0.0;
    frames_since_accepted_ = 0;
    last_detection_ = NeedleDetection{};
    const double sigma = config_.entry_sigma_mm;
    const double sigma_angle = degToRad(config_.entry_sigma_deg);
    filter_.reset(
        entry,
        Eigen::Vector3d(sigma * sigma, sigma * sigma, sigma_angle * sigma_angle).asDiagonal());
    last_accepted_ = entry;
    path_min_mm_ = entry.position;
    path_max_mm_ = entry.position;
}

std::pair<double, double> TipTracker::predictionStep(const InsertionPrior& prior) const {
    if (std::isfinite(prior.depth_increment_mm)) {
        return {prior.depth_increment_mm, -1.0};
    }
    const double ds = speed_known_ ? speed_mm_per_frame_ : 0.0;
    return {ds, speed_known_ ? 0.5 * std::abs(ds) + 0.3 : 1.0};
}

cv::Rect TipTracker::regionOfInterest(const InsertionPrior& prior, cv::Size size) const {
    const cv::Rect whole(0, 0, size.width, size.height);
    if (state_ != TrackState::Tracking) {
        return whole;  // the needle may be anywhere along its way from the entry
    }
    // The prediction update() makes, on a copy of the filter.
    TipKalmanFilter predicted = filter_;
    const auto [ds, sigma_ds] = predictionStep(prior);
    predicted.predict(ds, std::isfinite(prior.curvature_per_mm) ? prior.curvature_per_mm : 0.0,
                      sigma_ds);
    const Eigen::Vector2d tip = predicted.state().position;
    const Eigen::Matrix2d spread = predicted.covariance().topLeftCorner<2, 2>();
    const double sigma = std::sqrt(std::max(spread(0, 0), spread(1, 1)));
    const double margin = config_.region_margin_mm + 3.0 * (std::isfinite(sigma) ? sigma : 1e3);
    const Eigen::Vector2d lo = path_min_mm_.cwiseMin(tip).array() - margin;
    const Eigen::Vector2d hi = path_max_mm_.cwiseMax(tip).array() + margin;
    if (!lo.allFinite() || !hi.allFinite()) {
        return whole;
    }
    // Rectified pixel centres sit at (mm * px/mm - 0.5); clamped before the conversion to int.
    const double ppm = detector_.pxPerMm();
    const auto px = [&](double mm, int limit) {
        return std::clamp(mm * ppm - 0.5, 0.0, static_cast<double>(limit));
    };
    const cv::Point from(static_cast<int>(std::floor(px(lo.x(), size.width))),
                         static_cast<int>(std::floor(px(lo.y(), size.height))));
    const cv::Point to(static_cast<int>(std::ceil(px(hi.x(), size.width))) + 1,
                       static_cast<int>(std::ceil(px(hi.y(), size.height))) + 1);
    return cv::Rect(from, to) & whole;
}

double TipTracker::confidenceOf(const NeedleDetection& d) const {
    const double threshold = config_.detector.min_contrast;
    const double min_length = config_.detector.min_visible_length_mm;
    // Contrast well above the detection threshold, a tip where the darkness stops rather
    // than fades, and enough needle seen: each in [0, 1].
    const double contrast = std::clamp((d.contrast - threshold) / threshold, 0.0, 1.0);
    const double sharpness = 0.5 + 0.5 * d.end_sharpness;
    const double length =
        std::clamp(0.5 + 0.5 * (d.visible_length_mm - min_length) / min_length, 0.0, 1.0);
    return contrast * sharpness * length;
}

Eigen::Matrix3d TipTracker::measurementCovariance(const NeedleDetection& d,
                                                  double confidence) const {
    const double weak = 1.0 / std::max(confidence, 0.3);
    const double fitted = std::clamp(d.visible_length_mm, 0.5, config_.detector.heading_fit_mm);
    const double sigma_mm = config_.measurement_sigma_mm * weak;
    const double sigma_angle = degToRad(config_.measurement_sigma_deg) * weak *
                               std::sqrt(config_.detector.heading_fit_mm / fitted);
    return Eigen::Vector3d(sigma_mm * sigma_mm, sigma_mm * sigma_mm, sigma_angle * sigma_angle)
        .asDiagonal();
}

Configuration TipTracker::shaftPointBehind(const Configuration& tip, double kappa,
                                           double back_mm) const {
    // The needle follows its tip through the tissue, so the shaft lies on the path the tip
    // came along: back along the arc of the expected curvature, never before the entry.
    const double to_entry = (tip.position - entry_.position).norm();
    const double back = std::min(back_mm, to_entry - 0.5);
    if (back < 1.0) {
        return entry_;
    }
    Configuration q;
    q.angle_rad = tip.angle_rad - kappa * back;
    if (std::abs(kappa * back) < 1e-9) {
        q.position = tip.position - back * tip.heading();
    } else {
        q.position =
            tip.position - Eigen::Vector2d(std::sin(tip.angle_rad) - std::sin(q.angle_rad),
                                           std::cos(q.angle_rad) - std::cos(tip.angle_rad)) /
                               kappa;
    }
    return q;
}

namespace {

void toGray(const cv::Mat& image, cv::Mat& gray) {
    if (image.channels() == 3) {
        cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
    } else if (image.channels() == 4) {
        cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
    } else {
        image.copyTo(gray);
    }
}

}  // namespace

bool TipTracker::addReferenceFrame(const cv::Mat& rectified) {
    if (rectified.empty() || rectified.depth() != CV_8U ||
        (!reference_sum_.empty() && rectified.size() != reference_sum_.size())) {
        return false;
    }
    cv::Mat gray;
    toGray(rectified, gray);
    if (reference_sum_.empty()) {
        reference_sum_ = cv::Mat::zeros(gray.size(), CV_32FC1);
    }
    cv::accumulate(gray, reference_sum_);
    ++reference_frames_;
    const cv::Mat mean = reference_sum_ / reference_frames_;
    reference_level_ = mean;
    // Too dark to divide by (the room around the phantom, the black outside the image):
    // those pixels keep a neutral ratio.
    reference_mask_ = mean > 24.0;
    cv::Mat safe = cv::max(mean, 24.0);
    cv::divide(128.0, safe, reference_inverse_);
    return true;
}

void TipTracker::clearReference() {
    reference_sum_.release();
    reference_level_.release();
    reference_inverse_.release();
    reference_mask_.release();
    reference_frames_ = 0;
}

TipEstimate TipTracker::update(const cv::Mat& rectified, const InsertionPrior& prior) {
    TipEstimate out;
    if (rectified.empty()) {
        out.state = state_;
        out.reason = "empty frame";
        return out;
    }
    // Everything below reads the frame inside this region only.
    const cv::Rect roi = regionOfInterest(prior, rectified.size());
    out.region = roi;
    const cv::Mat* gray = &rectified;
    if (rectified.channels() == 3 || rectified.channels() == 4) {
        gray_.create(rectified.size(), CV_8UC1);
        cv::Mat part = gray_(roi);
        cv::cvtColor(rectified(roi), part,
                     rectified.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
        gray = &gray_;
    }
    if (hasReference() && gray->size() == reference_inverse_.size() && gray->depth() == CV_8U) {
        // 128 I / (g R): the frame relative to the empty phantom, g its exposure relative to
        // the reference's over the region (the needle covers too little of it to bias the
        // mean much, and a ratio the detector reads does not change with g).
        const cv::Mat mask = reference_mask_(roi);
        const double frame_mean = cv::mean((*gray)(roi), mask)[0];
        const double reference_mean = cv::mean(reference_level_(roi), mask)[0];
        const double gain = frame_mean > 1.0 ? reference_mean / frame_mean : 1.0;
        (*gray)(roi).convertTo(gray_float_, CV_32FC1);
        cv::multiply(gray_float_, reference_inverse_(roi), gray_float_, gain);
        normalised_.create(gray->size(), CV_8UC1);
        cv::Mat out = normalised_(roi);
        gray_float_.convertTo(out, CV_8UC1);
        out.setTo(128, ~mask);
        gray = &normalised_;
    }
    const double kappa = std::isfinite(prior.curvature_per_mm) ? prior.curvature_per_mm : 0.0;
    ++frames_since_accepted_;

    NeedleDetection detection;
    bool gated = false;
    if (state_ == TrackState::Tracking) {
        const auto [ds, sigma_ds] = predictionStep(prior);
        filter_.predict(ds, kappa, sigma_ds);
        const Configuration predicted = filter_.state();
        detection = detector_.follow(
            *gray, shaftPointBehind(predicted, kappa, config_.shaft_back_mm), kappa, roi);
        if (!detection.found() && detection.failure != DetectionFailure::LeavesImage) {
            // Off the shaft (a poor prediction): follow the whole needle from the entry.
            NeedleDetection from_entry = detector_.follow(*gray, entry_, kappa, roi);
            if (from_entry.found() || from_entry.failure == DetectionFailure::LeavesImage) {
                detection = std::move(from_entry);
            }
        }
        gated = true;
    } else {
        detection = detector_.follow(*gray, entry_, kappa, roi);
    }

    if (detection.found()) {
        out.measured = detection.tip;
        out.confidence = confidenceOf(detection);
        const Eigen::Matrix3d r = measurementCovariance(detection, out.confidence);
        const double d2 = gated ? filter_.mahalanobis2(detection.tip, r) : 0.0;
        if (out.confidence < config_.min_confidence) {
            char text[96];
            std::snprintf(text, sizeof text, "detection too uncertain (confidence %.2f)",
                          out.confidence);
            out.reason = text;
        } else if (d2 > config_.gate_chi2) {
            char text[128];
            std::snprintf(text, sizeof text,
                          "detection inconsistent with the insertion model (Mahalanobis^2 %.1f)",
                          d2);
            out.reason = text;
        } else {
            if (gated) {
                filter_.update(detection.tip, r);
            } else {
                // (Re)acquired: the filter starts from the measurement itself.
                filter_.reset(detection.tip, 4.0 * r);
                speed_known_ = false;
            }
            const Configuration now = filter_.state();
            if (state_ == TrackState::Tracking) {
                const double progress =
                    (now.position - last_accepted_.position).dot(now.heading()) /
                    frames_since_accepted_;
                speed_mm_per_frame_ =
                    speed_known_ ? 0.7 * speed_mm_per_frame_ + 0.3 * progress : progress;
                speed_known_ = true;
            }
            last_accepted_ = now;
            frames_since_accepted_ = 0;
            state_ = TrackState::Tracking;
            misses_ = 0;
            out.found = true;
        }
    } else {
        out.reason = toString(detection.failure);
    }

    if (!out.found && state_ == TrackState::Tracking && ++misses_ > config_.misses_before_lost) {
        state_ = TrackState::Lost;
    }
    out.state = state_;
    out.tip = filter_.state();
    if (state_ == TrackState::Tracking && out.tip.position.allFinite()) {
        path_min_mm_ = path_min_mm_.cwiseMin(out.tip.position);
        path_max_mm_ = path_max_mm_.cwiseMax(out.tip.position);
    }
    out.covariance = filter_.covariance();
    out.curvature_per_mm = kappa + filter_.curvatureError();
    last_detection_ = std::move(detection);
    return out;
}

}  // namespace needlesteer::vision
