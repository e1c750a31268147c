#include "core/vision/needle_detector.h"

#include <algorithm>
#include <cmath>

#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

namespace needlesteer::vision {
namespace {

// Bilinear grey level at a sub-pixel position (pixel centres at integers); the caller keeps
// the position one pixel inside the image.
float sampleAt(const cv::Mat& gray, double x, double y) {
    const int x0 = static_cast<int>(std::floor(x));
    const int y0 = static_cast<int>(std::floor(y));
    const float fx = static_cast<float>(x - x0);
    const float fy = static_cast<float>(y - y0);
    const std::uint8_t* r0 = gray.ptr<std::uint8_t>(y0) + x0;
    const std::uint8_t* r1 = gray.ptr<std::uint8_t>(y0 + 1) + x0;
    const float top = r0[0] + fx * (r0[1] - r0[0]);
    const float bottom = r1[0] + fx * (r1[1] - r1[0]);
    return top + fy * (bottom - top);
}

Eigen::Vector2d normalOf(const Eigen::Vector2d& tangent) {
    return {-tangent.y(), tangent.x()};
}

Eigen::Vector2d rotated(const Eigen::Vector2d& v, double angle) {
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

double median(std::vector<double> values) {
    if (values.empty()) {
        return 0.0;
    }
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
}

// Signed curvature of the last `fit_mm` of the followed centres: a least-squares parabola
// l = a + b s + c s^2 in the frame of `axis` (s along it, l towards its left normal, which
// is the direction of positive curvature, x towards y); kappa = 2c / (1 + b^2)^(3/2) at the
// stretch's middle. NaN when less than half of `fit_mm` is available.
double localCurvature(const std::vector<Eigen::Vector2d>& centres, const Eigen::Vector2d& axis,
                      double ppm, double fit_mm) {
    std::size_t first = centres.size() - 1;
    double length_px = 0.0;
    while (first > 0 && length_px < fit_mm * ppm) {
        length_px += (centres[first] - centres[first - 1]).norm();
        --first;
    }
    const std::size_t count = centres.size() - first;
    if (length_px < 0.5 * fit_mm * ppm || count < 6) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    const Eigen::Vector2d normal = normalOf(axis);
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (std::size_t i = first; i < centres.size(); ++i) {
        mean += centres[i];
    }
    mean /= static_cast<double>(count);
    Eigen::MatrixXd design(static_cast<Eigen::Index>(count), 3);
    Eigen::VectorXd lateral(static_cast<Eigen::Index>(count));
    for (std::size_t i = first; i < centres.size(); ++i) {
        const Eigen::Vector2d d = (centres[i] - mean) / ppm;  // mm
        const double s = d.dot(axis);
        const auto row = static_cast<Eigen::Index>(i - first);
        design(row, 0) = 1.0;
        design(row, 1) = s;
        design(row, 2) = s * s;
        lateral(row) = d.dot(normal);
    }
    const Eigen::Vector3d coefficients = design.colPivHouseholderQr().solve(lateral);
    const double b = coefficients(1);
    return 2.0 * coefficients(2) / std::pow(1.0 + b * b, 1.5);
}

}  // namespace

const char* toString(DetectionFailure failure) {
    switch (failure) {
        case DetectionFailure::None:
            return "found";
        case DetectionFailure::NoNeedleAtStart:
            return "no needle where it was expected";
        case DetectionFailure::TooShort:
            return "only a short dark streak, not a needle";
        case DetectionFailure::LeavesImage:
            return "the needle leaves the image";
        case DetectionFailure::BadInput:
            return "bad input";
    }
    return "?";
}

NeedleDetector::NeedleDetector(const NeedleDetectorConfig& config, double px_per_mm)
    : config_(config), px_per_mm_(px_per_mm) {
    const double width_px = config.needle_diameter_mm * px_per_mm;
    side_offset_px_ = std::max(2.5, 0.5 * width_px + 2.5);
}

bool NeedleDetector::insideImage(const cv::Rect& region, const Eigen::Vector2d& p) const {
    const double margin = side_offset_px_ + 2.0;
    return p.x() >= region.x + margin && p.y() >= region.y + margin &&
           p.x() <= region.x + region.width - 1 - margin &&
           p.y() <= region.y + region.height - 1 - margin;
}

// Relative darkness of the point against the brighter-than-it background on both sides:
// R = (min(I_left, I_right) - I_centre) / min(I_left, I_right). A step edge (one side as
// dark as the centre) gives R <= 0; a multiplicative shadow leaves R unchanged. Samples
// are averaged over three points along the tangent against sensor noise.
double NeedleDetector::ridgeResponse(const cv::Mat& gray, const Eigen::Vector2d& p,
                                     const Eigen::Vector2d& tangent) const {
    const Eigen::Vector2d side = side_offset_px_ * normalOf(tangent);
    double centre = 0.0, left = 0.0, right = 0.0;
    for (int k = -1; k <= 1; ++k) {
        const Eigen::Vector2d q = p + 0.7 * k * tangent;
        centre += sampleAt(gray, q.x(), q.y());
        left += sampleAt(gray, q.x() + side.x(), q.y() + side.y());
        right += sampleAt(gray, q.x() - side.x(), q.y() - side.y());
    }
    const double background = std::min(left, right);
    return (background - centre) / std::max(background, 24.0);
}

NeedleDetector::Ridge NeedleDetector::searchAcross(const cv::Mat& gray, const cv::Rect& region,
                                                   const Eigen::Vector2d& p,
                                                   const Eigen::Vector2d& tangent,
                                                   double half_width_px) const {
    Ridge ridge;
    const Eigen::Vector2d n = normalOf(tangent);
    constexpr double kSpacing = 0.5;
    const int half = std::max(1, static_cast<int>(std::ceil(half_width_px / kSpacing)));
    double responses[256];
    const int count = std::min(2 * half + 1, 255);
    int best = -1;
    for (int k = 0; k < count; ++k) {
        const Eigen::Vector2d q = p + (k - half) * kSpacing * n;
        responses[k] = insideImage(region, q) ? ridgeResponse(gray, q, tangent) : -1.0;
        if (best < 0 || responses[k] > responses[best]) {
            best = k;
        }
    }
    if (best < 0 || responses[best] < config_.min_contrast) {
        return ridge;
    }
    // Sub-pixel centre: the vertex of the parabola through the peak and its neighbours.
    double offset = best - half;
    if (best > 0 && best < count - 1) {
        const double a = responses[best - 1], b = responses[best], c = responses[best + 1];
        const double denominator = a - 2.0 * b + c;
        if (denominator < 0.0) {
            offset += std::clamp(0.5 * (a - c) / denominator, -0.5, 0.5);
        }
    }
    ridge.found = true;
    ridge.centre_px = p + offset * kSpacing * n;
    ridge.contrast = responses[best];
    return ridge;
}

NeedleDetection NeedleDetector::follow(const cv::Mat& gray, const Configuration& start,
                                       double curvature_per_mm, const cv::Rect& asked) const {
    NeedleDetection out;
    const cv::Rect whole(0, 0, gray.cols, gray.rows);
    const cv::Rect region = asked.empty() ? whole : asked & whole;
    if (gray.empty() || gray.type() != CV_8UC1 || !start.position.allFinite() ||
        !std::isfinite(start.angle_rad) || region.empty()) {
        out.failure = DetectionFailure::BadInput;
        return out;
    }
    const double ppm = px_per_mm_;
    const auto to_px = [&](const Eigen::Vector2d& mm) {
        return Eigen::Vector2d((mm * ppm).array() - 0.5);
    };
    const auto to_mm = [&](const Eigen::Vector2d& px) {
        return Eigen::Vector2d((px.array() + 0.5) / ppm);
    };
    const double step_px = config_.step_mm * ppm;
    const double turn_per_step = curvature_per_mm * config_.step_mm;

    // Put the follower on the needle: the start itself may sit at the very base of the
    // needle, so try it and a few steps ahead.
    Eigen::Vector2d tangent = start.heading();
    std::vector<Eigen::Vector2d> centres;
    std::vector<double> contrasts;
    for (int k = 0; k < 4 && centres.empty(); ++k) {
        const Eigen::Vector2d p = to_px(start.position) + k * step_px * tangent;
        if (!insideImage(region, p)) {
            continue;
        }
        const Ridge r = searchAcross(gray, region, p, tangent, config_.start_search_mm * ppm);
        if (r.found) {
            centres.push_back(r.centre_px);
            contrasts.push_back(r.contrast);
        }
    }
    if (centres.empty()) {
        out.failure = DetectionFailure::NoNeedleAtStart;
        return out;
    }

    // Follow the ridge. Centres found after a gap count only once confirm_after_gap_mm of
    // ridge follows: a bubble just beyond the tip must not extend the needle.
    const double gap_limit_px = config_.gap_tolerance_mm * ppm;
    const double max_steps = config_.max_length_mm / config_.step_mm;
    const int confirm_run = std::max(
        2, static_cast<int>(std::ceil(config_.confirm_after_gap_mm / config_.step_mm)) + 1);
    Eigen::Vector2d cursor = centres.back();
    double gap_px = 0.0;
    int run = 1;
    int needed_run = 2;
    std::size_t confirmed = 0;
    bool left_image = false;
    for (int step = 0; step < max_steps; ++step) {
        tangent = rotated(tangent, turn_per_step);
        const Eigen::Vector2d next = cursor + step_px * tangent;
        if (!insideImage(region, next)) {
            left_image = gap_px == 0.0;
            break;
        }
        const Ridge r = searchAcross(gray, region, next, tangent, config_.lateral_search_mm * ppm);
        if (!r.found) {
            gap_px += step_px;
            cursor = next;
            if (gap_px > gap_limit_px) {
                break;
            }
            continue;
        }
        if (gap_px > 0.0) {
            run = 1;
            needed_run = confirm_run;
        } else {
            ++run;
        }
        gap_px = 0.0;
        centres.push_back(r.centre_px);
        contrasts.push_back(r.contrast);
        cursor = r.centre_px;
        if (run >= needed_run) {
            confirmed = centres.size() - 1;
        }
        // Heading from the chord over the last ~2 mm; the chord lags the tangent at its
        // end by half the turn along it.
        std::size_t back = centres.size() - 1;
        double chord_mm = 0.0;
        while (back > 0 && chord_mm < 2.0) {
            --back;
            chord_mm = (centres.back() - centres[back]).norm() / ppm;
        }
        if (chord_mm > 0.5 * config_.step_mm) {
            tangent = rotated((centres.back() - centres[back]).normalized(),
                              0.5 * curvature_per_mm * chord_mm);
        }
    }
    if (left_image) {
        out.failure = DetectionFailure::LeavesImage;
        return out;
    }
    centres.resize(confirmed + 1);
    contrasts.resize(confirmed + 1);

    double length_px = 0.0;
    for (std::size_t i = 1; i < centres.size(); ++i) {
        length_px += (centres[i] - centres[i - 1]).norm();
    }
    out.visible_length_mm = length_px / ppm;
    out.contrast = median(contrasts);
    for (const Eigen::Vector2d& c : centres) {
        out.centreline_mm.push_back(to_mm(c));
    }
    if (out.visible_length_mm < config_.min_visible_length_mm) {
        out.failure = DetectionFailure::TooShort;
        return out;
    }

    // Orientation near the tip: principal axis of the last heading_fit_mm of centres.
    const Eigen::Vector2d end = centres.back();
    std::size_t first = centres.size() - 1;
    double fitted_px = 0.0;
    while (first > 0 && fitted_px < config_.heading_fit_mm * ppm) {
        fitted_px += (centres[first] - centres[first - 1]).norm();
        --first;
    }
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (std::size_t i = first; i < centres.size(); ++i) {
        mean += centres[i];
    }
    mean /= static_cast<double>(centres.size() - first);
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (std::size_t i = first; i < centres.size(); ++i) {
        const Eigen::Vector2d d = centres[i] - mean;
        scatter += d * d.transpose();
    }
    Eigen::Vector2d axis =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvectors().col(1);
    if (axis.dot(end - centres[first]) < 0.0) {
        axis = -axis;
    }

    // Tip along the axis: where the darkness falls to half its level on the shaft.
    const double spacing = 0.25;
    const double from_px = -2.5 * ppm, to_px_ahead = 2.0 * ppm;
    const Eigen::Vector2d n = normalOf(axis);
    std::vector<double> along;
    std::vector<double> positions;
    for (double s = from_px; s <= to_px_ahead; s += spacing) {
        double best = 0.0;
        for (double o = -1.0; o <= 1.0; o += 0.5) {
            const Eigen::Vector2d q = end + s * axis + o * n;
            if (insideImage(region, q)) {
                best = std::max(best, ridgeResponse(gray, q, axis));
            }
        }
        along.push_back(best);
        positions.push_back(s);
    }
    std::vector<double> shaft;
    for (std::size_t i = 0; i < along.size(); ++i) {
        if (positions[i] <= -0.75 * ppm) {
            shaft.push_back(along[i]);
        }
    }
    const double level = std::max(median(shaft), config_.min_contrast);
    double tip_s = 0.0;
    std::size_t crossing = along.size();
    for (std::size_t i = 1; i < along.size(); ++i) {
        if (positions[i] > -0.75 * ppm && along[i] < 0.5 * level) {
            crossing = i;
            const double a = along[i - 1] - 0.5 * level;
            const double b = along[i] - 0.5 * level;
            const double f = a > 0.0 ? a / (a - b) : 0.0;
            tip_s = positions[i - 1] + f * (positions[i] - positions[i - 1]);
            break;
        }
    }
    if (crossing < along.size()) {
        double after = 0.0;
        int count = 0;
        for (std::size_t i = crossing; i < along.size(); ++i) {
            if (positions[i] >= tip_s + 0.6 * ppm && positions[i] <= tip_s + 1.6 * ppm) {
                after += along[i];
                ++count;
            }
        }
        after = count > 0 ? after / count : 0.0;
        out.end_sharpness = std::clamp(1.0 - after / (0.5 * level), 0.0, 1.0);
    }

    const Eigen::Vector2d tip_px = end + tip_s * axis;
    out.measured_curvature_per_mm = localCurvature(centres, axis, ppm, config_.curvature_fit_mm);
    const double kappa = std::isfinite(out.measured_curvature_per_mm)
                             ? out.measured_curvature_per_mm
                             : curvature_per_mm;
    // The principal axis is the chord direction at the middle of the fitted stretch; the
    // tangent at the tip has turned further by kappa times the distance to it.
    const double mid_to_tip_mm = (tip_px - mean).norm() / ppm;
    out.tip.position = to_mm(tip_px);
    out.tip.angle_rad = std::atan2(axis.y(), axis.x()) + kappa * mid_to_tip_mm;
    out.centreline_mm.push_back(out.tip.position);
    out.failure = DetectionFailure::None;
    return out;
}

}  // namespace needlesteer::vision
