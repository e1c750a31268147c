#include "core/vision/plane_calibration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include "core/common/angles.h"

namespace needlesteer::vision {
namespace {

constexpr double kMinBoardAreaFraction = 0.0025;  // of the image
constexpr double kMinQuadAngleDeg = 20.0;         // board not seen edge-on
constexpr double kMaxRectifiedSidePx = 6000.0;

using Views = std::vector<std::vector<cv::Point2f>>;

// Image coordinates normalised to about [-1, 1] (Hartley): keeps the homography's entries
// of similar size, which the least-squares problem needs to be well conditioned.
struct ImageNormalisation {
    Eigen::Vector2d centre;
    double scale = 1.0;

    explicit ImageNormalisation(cv::Size size)
        : centre(0.5 * (size.width - 1), 0.5 * (size.height - 1)),
          scale(2.0 / std::max(size.width, size.height)) {}
    Eigen::Vector2d apply(const cv::Point2f& p) const {
        return (Eigen::Vector2d(p.x, p.y) - centre) * scale;
    }
    Eigen::Matrix3d matrix() const {
        Eigen::Matrix3d n;
        n << scale, 0.0, -scale * centre.x(), 0.0, scale, -scale * centre.y(), 0.0, 0.0, 1.0;
        return n;
    }
};

// The transfer error in millimetres, for Eigen's Levenberg-Marquardt: x holds the eight
// free entries of the normalised homography (h33 = 1) followed by (tx, ty, theta) of
// every view after the first; view 0 sits at the board origin without rotation.
// Residual of corner j in view i: H(u_ij) - (R(theta_i) b_j + t_i).
struct TransferError {
    using Scalar = double;
    using InputType = Eigen::VectorXd;
    using ValueType = Eigen::VectorXd;
    using JacobianType = Eigen::MatrixXd;
    enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

    const std::vector<std::vector<Eigen::Vector2d>>* image;  // normalised pixels
    const std::vector<Eigen::Vector2d>* board;               // corner positions, board mm
    Eigen::Vector2d origin;
    int corner_total = 0;

    int inputs() const { return 8 + 3 * (static_cast<int>(image->size()) - 1); }
    int values() const { return 2 * corner_total; }

    int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
        Eigen::Matrix3d h;
        h << x(0), x(1), x(2), x(3), x(4), x(5), x(6), x(7), 1.0;
        int row = 0;
        for (std::size_t v = 0; v < image->size(); ++v) {
            Eigen::Vector2d t = origin;
            double theta = 0.0;
            if (v > 0) {
                const int k = 8 + 3 * static_cast<int>(v - 1);
                t = Eigen::Vector2d(x(k), x(k + 1));
                theta = x(k + 2);
            }
            const Eigen::Rotation2Dd rotation(theta);
            const auto& corners = (*image)[v];
            for (std::size_t j = 0; j < corners.size(); ++j) {
                const Eigen::Vector2d mapped = (h * corners[j].homogeneous()).hnormalized();
                const Eigen::Vector2d model = rotation * (*board)[j] + t;
                f.segment<2>(row) = mapped - model;
                row += 2;
            }
        }
        return 0;
    }
};

double cross(const cv::Point2f& a, const cv::Point2f& b, const cv::Point2f& c) {
    return static_cast<double>(b.x - a.x) * (c.y - b.y) -
           static_cast<double>(b.y - a.y) * (c.x - b.x);
}

// Why a view's board outline cannot give a good homography; empty when it can.
std::string viewDegeneracy(const std::vector<cv::Point2f>& c, const ChessboardSpec& spec,
                           cv::Size image_size) {
    const int n = spec.cols;
    const std::array<cv::Point2f, 4> quad = {c[0], c[static_cast<std::size_t>(n - 1)], c.back(),
                                             c[static_cast<std::size_t>((spec.rows - 1) * n)]};
    double area = 0.0;
    int positive = 0;
    for (std::size_t k = 0; k < 4; ++k) {
        const cv::Point2f& a = quad[k];
        const cv::Point2f& b = quad[(k + 1) % 4];
        area += static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
        positive += cross(quad[k], quad[(k + 1) % 4], quad[(k + 2) % 4]) > 0.0 ? 1 : 0;
    }
    area = 0.5 * std::abs(area);
    if (positive != 0 && positive != 4) {
        return "degenerate geometry: the board's outline is not convex in the image";
    }
    if (area < kMinBoardAreaFraction * image_size.area()) {
        return "degenerate geometry: the board covers too little of the image (" +
               std::to_string(static_cast<int>(area)) + " px^2)";
    }
    for (std::size_t k = 0; k < 4; ++k) {
        const cv::Point2f a = quad[(k + 3) % 4] - quad[k];
        const cv::Point2f b = quad[(k + 1) % 4] - quad[k];
        const double cos_angle = (static_cast<double>(a.x) * b.x + static_cast<double>(a.y) * b.y) /
                                 (std::hypot(a.x, a.y) * std::hypot(b.x, b.y) + 1e-12);
        const double angle_deg = std::acos(std::clamp(cos_angle, -1.0, 1.0)) * 180.0 / kPi;
        if (angle_deg < kMinQuadAngleDeg) {
            return "degenerate geometry: the board is seen too obliquely (an outline angle of " +
                   std::to_string(static_cast<int>(angle_deg)) + " degrees)";
        }
    }
    return {};
}

Eigen::Vector2d applyH(const Eigen::Matrix3d& h, const cv::Point2f& p) {
    return (h * Eigen::Vector3d(p.x, p.y, 1.0)).hnormalized();
}

}  // namespace

const char* toString(CalibrationRefusal refusal) {
    switch (refusal) {
        case CalibrationRefusal::None:
            return "accepted";
        case CalibrationRefusal::BoardNotFound:
            return "board not found";
        case CalibrationRefusal::TooFewCorners:
            return "too few corners";
        case CalibrationRefusal::Degenerate:
            return "degenerate geometry";
        case CalibrationRefusal::RmsTooHigh:
            return "RMS error above threshold";
    }
    return "?";
}

double resolutionByLeastSquares(const Views& views, const ChessboardSpec& spec) {
    // d(r)/dr of sum (S - r d)^2 = 0  =>  r = S sum d / sum d^2.
    double sum_d = 0.0;
    double sum_d2 = 0.0;
    for (const auto& c : views) {
        for (int j = 0; j < spec.rows; ++j) {
            for (int i = 0; i < spec.cols; ++i) {
                const cv::Point2f p = c[static_cast<std::size_t>(j * spec.cols + i)];
                const auto add = [&](const cv::Point2f& q) {
                    const double d = std::hypot(q.x - p.x, q.y - p.y);
                    sum_d += d;
                    sum_d2 += d * d;
                };
                if (i + 1 < spec.cols) {
                    add(c[static_cast<std::size_t>(j * spec.cols + i + 1)]);
                }
                if (j + 1 < spec.rows) {
                    add(c[static_cast<std::size_t>((j + 1) * spec.cols + i)]);
                }
            }
        }
    }
    return sum_d2 > 0.0 ? spec.square_mm * sum_d / sum_d2 : 0.0;
}

PlaneCalibration calibratePlane(const Views& views, const ChessboardSpec& spec, cv::Size image_size,
                                const PlaneCalibrationOptions& options) {
    PlaneCalibration out;
    const auto refuse = [&](CalibrationRefusal why, std::string reason, int view = -1) {
        out.refusal = why;
        out.reason = std::move(reason);
        out.refused_view = view;
        return out;
    };
    if (const std::string invalid = validateChessboardSpec(spec); !invalid.empty()) {
        return refuse(CalibrationRefusal::TooFewCorners, invalid);
    }
    if (views.empty()) {
        return refuse(CalibrationRefusal::BoardNotFound, "board not found: no view with the board");
    }
    if (image_size.width <= 0 || image_size.height <= 0) {
        return refuse(CalibrationRefusal::Degenerate, "the camera image size is not positive");
    }
    for (std::size_t v = 0; v < views.size(); ++v) {
        if (static_cast<int>(views[v].size()) != spec.cornerCount()) {
            return refuse(CalibrationRefusal::TooFewCorners,
                          "too few corners: view " + std::to_string(v) + " has " +
                              std::to_string(views[v].size()) + " corners, the board has " +
                              std::to_string(spec.cornerCount()),
                          static_cast<int>(v));
        }
        if (std::string why = viewDegeneracy(views[v], spec, image_size); !why.empty()) {
            return refuse(CalibrationRefusal::Degenerate, why, static_cast<int>(v));
        }
    }

    std::vector<Eigen::Vector2d> board(static_cast<std::size_t>(spec.cornerCount()));
    std::vector<cv::Point2f> board_plane0(board.size());
    for (int j = 0; j < spec.cornerCount(); ++j) {
        board[static_cast<std::size_t>(j)] = spec.cornerInBoard(j);
        const Eigen::Vector2d p = spec.cornerInBoard(j) + options.board_origin_mm;
        board_plane0[static_cast<std::size_t>(j)] =
            cv::Point2f(static_cast<float>(p.x()), static_cast<float>(p.y()));
    }

    // Direct linear solution from the reference view, in normalised image coordinates.
    const ImageNormalisation norm(image_size);
    std::vector<std::vector<Eigen::Vector2d>> image(views.size());
    std::vector<cv::Point2f> ref_normalised;
    for (std::size_t v = 0; v < views.size(); ++v) {
        for (const cv::Point2f& p : views[v]) {
            image[v].push_back(norm.apply(p));
        }
    }
    for (const Eigen::Vector2d& p : image[0]) {
        ref_normalised.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
    }
    cv::Mat h0_cv = cv::findHomography(ref_normalised, board_plane0, 0);
    if (h0_cv.empty()) {
        return refuse(CalibrationRefusal::Degenerate,
                      "degenerate geometry: no homography fits the reference view", 0);
    }
    Eigen::Matrix3d h0;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            h0(r, c) = h0_cv.at<double>(r, c);
        }
    }
    h0 /= h0(2, 2);

    const int n_views = static_cast<int>(views.size());
    Eigen::VectorXd x(8 + 3 * (n_views - 1));
    for (int k = 0; k < 8; ++k) {
        x(k) = h0(k / 3, k % 3);
    }
    // Every other view's in-plane pose starts from its corners mapped by the reference
    // homography (rigid Umeyama fit, no scaling).
    for (int v = 1; v < n_views; ++v) {
        Eigen::MatrixXd src(2, spec.cornerCount());
        Eigen::MatrixXd dst(2, spec.cornerCount());
        for (int j = 0; j < spec.cornerCount(); ++j) {
            src.col(j) = board[static_cast<std::size_t>(j)];
            dst.col(j) =
                (h0 * image[static_cast<std::size_t>(v)][static_cast<std::size_t>(j)].homogeneous())
                    .hnormalized();
        }
        const Eigen::MatrixXd rigid = Eigen::umeyama(src, dst, false);
        const int k = 8 + 3 * (v - 1);
        x(k) = rigid(0, 2);
        x(k + 1) = rigid(1, 2);
        x(k + 2) = std::atan2(rigid(1, 0), rigid(0, 0));
    }

    TransferError functor{&image, &board, options.board_origin_mm, spec.cornerCount() * n_views};
    Eigen::NumericalDiff<TransferError> numerical(functor);
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<TransferError>> lm(numerical);
    lm.parameters.maxfev = 4000;
    lm.minimize(x);

    Eigen::VectorXd residual(functor.values());
    functor(x, residual);
    Eigen::Matrix3d h_norm;
    h_norm << x(0), x(1), x(2), x(3), x(4), x(5), x(6), x(7), 1.0;
    Eigen::Matrix3d h = h_norm * norm.matrix();
    h /= h(2, 2);

    out.image_to_plane = h;
    out.views_used = n_views;
    out.resolution_mm_per_px = resolutionByLeastSquares(views, spec);
    out.rms_error_mm = std::sqrt(residual.squaredNorm() / spec.cornerCount() / n_views);
    for (int v = 0; v < n_views; ++v) {
        const auto seg = residual.segment(2 * spec.cornerCount() * v, 2 * spec.cornerCount());
        out.view_rms_mm.push_back(std::sqrt(seg.squaredNorm() / spec.cornerCount()));
        if (v == 0) {
            out.view_pose.emplace_back(options.board_origin_mm.x(), options.board_origin_mm.y(),
                                       0.0);
        } else {
            const int k = 8 + 3 * (v - 1);
            out.view_pose.emplace_back(x(k), x(k + 1), x(k + 2));
        }
    }

    // The plane's vanishing line must stay outside the image: the denominator of the
    // homography keeps one sign over the whole image.
    const std::array<cv::Point2f, 4> image_corners = {
        cv::Point2f(-0.5F, -0.5F), cv::Point2f(image_size.width - 0.5F, -0.5F),
        cv::Point2f(image_size.width - 0.5F, image_size.height - 0.5F),
        cv::Point2f(-0.5F, image_size.height - 0.5F)};
    double max_x = -std::numeric_limits<double>::infinity();
    double max_y = -std::numeric_limits<double>::infinity();
    for (const cv::Point2f& p : image_corners) {
        const double w = h(2, 0) * p.x + h(2, 1) * p.y + h(2, 2);
        if (w <= 0.0) {
            return refuse(CalibrationRefusal::Degenerate,
                          "degenerate geometry: the plane's horizon is inside the image; the "
                          "camera must face the phantom");
        }
        const Eigen::Vector2d q = applyH(h, p);
        max_x = std::max(max_x, q.x());
        max_y = std::max(max_y, q.y());
    }

    out.px_per_mm = options.px_per_mm > 0.0
                        ? options.px_per_mm
                        : std::max(0.5, std::round(2.0 / out.resolution_mm_per_px) / 2.0);
    if (options.rectified_size_mm.x() > 0.0 && options.rectified_size_mm.y() > 0.0) {
        out.rectified_size_mm = options.rectified_size_mm;
    } else {
        if (max_x <= 1.0 || max_y <= 1.0) {
            return refuse(CalibrationRefusal::Degenerate,
                          "degenerate geometry: with this board origin the whole image lies at "
                          "negative plane coordinates; set the board origin");
        }
        const double limit = kMaxRectifiedSidePx / out.px_per_mm;
        out.rectified_size_mm = {std::min(max_x, limit), std::min(max_y, limit)};
    }

    if (out.rms_error_mm > options.max_rms_mm) {
        char text[160];
        std::snprintf(text, sizeof text, "RMS error %.3f mm is above the %.3f mm threshold",
                      out.rms_error_mm, options.max_rms_mm);
        return refuse(CalibrationRefusal::RmsTooHigh, text);
    }
    return out;
}

}  // namespace needlesteer::vision
