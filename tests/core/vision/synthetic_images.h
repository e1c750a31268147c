#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "core/vision/chessboard.h"

// Images drawn by the tests themselves, with known truth, for the core vision units (the
// full simulated camera lives in hw/ and has its own accuracy tests).
namespace needlesteer::vision::test {

// A chessboard of `spec` seen through `board_to_image` (board mm -> image px), on a grey
// background, rendered from an 8 px/mm drawing of the board with one square of white margin.
inline cv::Mat chessboardImage(const ChessboardSpec& spec, const Eigen::Matrix3d& board_to_image,
                               cv::Size size = {1280, 720}) {
    const double s = spec.square_mm;
    const double scale = 8.0;  // source px per mm
    const double x0 = -2.0 * s, y0 = -2.0 * s;
    const int w = static_cast<int>((spec.cols + 3) * s * scale);
    const int h = static_cast<int>((spec.rows + 3) * s * scale);
    cv::Mat board(h, w, CV_8UC1, cv::Scalar(235));
    for (int j = -1; j < spec.rows; ++j) {
        for (int i = -1; i < spec.cols; ++i) {
            if (((i + j) & 1) != 0) {
                continue;
            }
            const cv::Point a(static_cast<int>(std::lround((i * s - x0) * scale)),
                              static_cast<int>(std::lround((j * s - y0) * scale)));
            const cv::Point b(static_cast<int>(std::lround(((i + 1) * s - x0) * scale)) - 1,
                              static_cast<int>(std::lround(((j + 1) * s - y0) * scale)) - 1);
            cv::rectangle(board, a, b, cv::Scalar(25), cv::FILLED);
        }
    }
    // Source pixel (u, v) covers board [x0 + u / scale, x0 + (u + 1) / scale): its centre is
    // board x0 + (u + 0.5) / scale.
    Eigen::Matrix3d board_from_source;
    board_from_source << 1.0 / scale, 0.0, x0 + 0.5 / scale, 0.0, 1.0 / scale, y0 + 0.5 / scale,
        0.0, 0.0, 1.0;
    const Eigen::Matrix3d m = board_to_image * board_from_source;
    cv::Mat m_cv(3, 3, CV_64F);
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            m_cv.at<double>(r, c) = m(r, c);
        }
    }
    // Band-limit the drawing before it is resampled down to the image's resolution.
    cv::GaussianBlur(board, board, cv::Size(0, 0), 1.5);
    cv::Mat image;
    cv::warpPerspective(board, image, m_cv, size, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                        cv::Scalar(90));
    return image;
}

// A fronto-parallel view: `px_per_mm` image pixels per board mm, board origin at `origin_px`.
inline Eigen::Matrix3d scaledView(double px_per_mm, Eigen::Vector2d origin_px,
                                  double angle_rad = 0.0) {
    Eigen::Matrix3d h = Eigen::Matrix3d::Identity();
    h.topLeftCorner<2, 2>() = px_per_mm * Eigen::Rotation2Dd(angle_rad).toRotationMatrix();
    h.block<2, 1>(0, 2) = origin_px;
    return h;
}

inline Eigen::Vector2d apply(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) {
    return (h * p.homogeneous()).hnormalized();
}

// Draws a needle — a dark band of `width_mm` with flat ends along `centre_mm` (plane mm) —
// into an 8-bit grey rectified image at `px_per_mm`, multiplying the background by
// (1 - opacity * coverage). Coverage by 8x8 supersampling, so the tip is where it is.
inline void drawNeedle(cv::Mat& gray, const std::vector<Eigen::Vector2d>& centre_mm,
                       double px_per_mm, double width_mm = 0.8, double opacity = 0.7) {
    if (centre_mm.size() < 2) {
        return;
    }
    constexpr int k = 8;
    std::vector<Eigen::Vector2d> left, right;
    double x_min = 1e300, y_min = 1e300, x_max = -1e300, y_max = -1e300;
    for (std::size_t i = 0; i < centre_mm.size(); ++i) {
        const std::size_t a = i == 0 ? 0 : i - 1;
        const std::size_t b = std::min(i + 1, centre_mm.size() - 1);
        const Eigen::Vector2d t = (centre_mm[b] - centre_mm[a]).normalized();
        const Eigen::Vector2d n(-t.y(), t.x());
        left.push_back(centre_mm[i] + 0.5 * width_mm * n);
        right.push_back(centre_mm[i] - 0.5 * width_mm * n);
    }
    std::vector<Eigen::Vector2d> outline = left;
    outline.insert(outline.end(), right.rbegin(), right.rend());
    for (const Eigen::Vector2d& p : outline) {
        x_min = std::min(x_min, p.x());
        y_min = std::min(y_min, p.y());
        x_max = std::max(x_max, p.x());
        y_max = std::max(y_max, p.y());
    }
    const cv::Rect box = cv::Rect(cv::Point(static_cast<int>(std::floor(x_min * px_per_mm)) - 2,
                                            static_cast<int>(std::floor(y_min * px_per_mm)) - 2),
                                  cv::Point(static_cast<int>(std::ceil(x_max * px_per_mm)) + 3,
                                            static_cast<int>(std::ceil(y_max * px_per_mm)) + 3)) &
                         cv::Rect(0, 0, gray.cols, gray.rows);
    if (box.area() <= 0) {
        return;
    }
    // Rectified pixel c covers plane [c, c + 1) / px_per_mm; sub-sample q of it has its
    // centre at plane (c + (q + 0.5) / k) / px_per_mm, i.e. fine pixel k c + q.
    std::vector<cv::Point> fine;
    for (const Eigen::Vector2d& p : outline) {
        fine.emplace_back(
            static_cast<int>(std::lround((p.x() * px_per_mm - box.x) * k * 256.0 - 0.5 * 256.0)),
            static_cast<int>(std::lround((p.y() * px_per_mm - box.y) * k * 256.0 - 0.5 * 256.0)));
    }
    cv::Mat big = cv::Mat::zeros(box.height * k, box.width * k, CV_8UC1);
    cv::fillPoly(big, std::vector<std::vector<cv::Point>>{fine}, cv::Scalar(255), cv::LINE_8, 8);
    cv::Mat coverage;
    cv::resize(big, coverage, box.size(), 0.0, 0.0, cv::INTER_AREA);
    cv::Mat roi = gray(box);
    for (int r = 0; r < roi.rows; ++r) {
        for (int c = 0; c < roi.cols; ++c) {
            const double m = coverage.at<std::uint8_t>(r, c) / 255.0;
            roi.at<std::uint8_t>(r, c) =
                cv::saturate_cast<std::uint8_t>(roi.at<std::uint8_t>(r, c) * (1.0 - opacity * m));
        }
    }
}

// The unicycle's arc (section II) from `entry` over `depth_mm`, every `step_mm`.
inline std::vector<Eigen::Vector2d> arc(const Eigen::Vector2d& entry, double angle_rad,
                                        double kappa, double depth_mm, double step_mm = 0.5) {
    std::vector<Eigen::Vector2d> points;
    const int n = std::max(1, static_cast<int>(std::ceil(depth_mm / step_mm)));
    for (int i = 0; i <= n; ++i) {
        const double s = depth_mm * i / n;
        const double phi = angle_rad + kappa * s;
        if (std::abs(kappa * s) < 1e-9) {
            points.push_back(entry + s * Eigen::Vector2d(std::cos(angle_rad), std::sin(angle_rad)));
        } else {
            points.push_back(entry + Eigen::Vector2d(std::sin(phi) - std::sin(angle_rad),
                                                     std::cos(angle_rad) - std::cos(phi)) /
                                         kappa);
        }
    }
    return points;
}

// A rectified phantom at `px_per_mm` over `size_mm`: light, with a soft shadow band across
// y in [50, 75] mm that takes 45 % of the light, the needle, blur and sensor noise.
inline cv::Mat rectifiedPhantom(const std::vector<Eigen::Vector2d>& needle_mm, double px_per_mm,
                                unsigned seed, Eigen::Vector2d size_mm = {100.0, 150.0},
                                double noise_sigma = 3.0) {
    const cv::Size size(static_cast<int>(size_mm.x() * px_per_mm),
                        static_cast<int>(size_mm.y() * px_per_mm));
    cv::Mat img(size, CV_8UC1, cv::Scalar(190));
    drawNeedle(img, needle_mm, px_per_mm);
    cv::Mat shade(size, CV_32FC1, cv::Scalar(0.0F));
    cv::rectangle(shade, cv::Point(0, static_cast<int>(50 * px_per_mm)),
                  cv::Point(size.width, static_cast<int>(75 * px_per_mm)), cv::Scalar(1.0F),
                  cv::FILLED);
    cv::GaussianBlur(shade, shade, cv::Size(0, 0), 2.0 * px_per_mm);
    cv::Mat f;
    img.convertTo(f, CV_32FC1);
    f = f.mul(1.0F - 0.45F * shade);
    cv::GaussianBlur(f, f, cv::Size(0, 0), 0.8);
    cv::Mat noise(size, CV_32FC1);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noise_sigma);
    f += noise;
    cv::Mat out;
    f.convertTo(out, CV_8UC1);
    return out;
}

}  // namespace needlesteer::vision::test
