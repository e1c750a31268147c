#include "core/vision/chessboard.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace needlesteer::vision {
namespace {

cv::Mat toGray(const cv::Mat& image) {
    if (image.channels() == 1) {
        return image;
    }
    cv::Mat gray;
    cv::cvtColor(image, gray, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    return gray;
}

// OpenCV may return the grid starting at any of its corners (and, for a square board,
// transposed). Re-index it so that rows run left to right and columns top to bottom in
// the image: then the board frame has the plane frame's handedness (x right, y down) for a
// camera facing the phantom, and "the first inner corner" means the same corner in every
// view.
std::vector<cv::Point2f> canonicalOrder(const std::vector<cv::Point2f>& found,
                                        const ChessboardSpec& spec) {
    const int cols = spec.cols;
    const int rows = spec.rows;
    using IndexMap = std::function<int(int, int)>;  // (i, j) of the result -> index in found
    std::vector<IndexMap> candidates = {
        [=](int i, int j) { return j * cols + i; },
        [=](int i, int j) { return (rows - 1 - j) * cols + (cols - 1 - i); },
        [=](int i, int j) { return (rows - 1 - j) * cols + i; },
        [=](int i, int j) { return j * cols + (cols - 1 - i); },
    };
    if (cols == rows) {
        // A square grid can come back transposed: the found array's rows are our columns.
        candidates.push_back([=](int i, int j) { return i * cols + j; });
        candidates.push_back([=](int i, int j) { return (rows - 1 - i) * cols + (cols - 1 - j); });
        candidates.push_back([=](int i, int j) { return (rows - 1 - i) * cols + j; });
        candidates.push_back([=](int i, int j) { return i * cols + (cols - 1 - j); });
    }
    double best_score = -std::numeric_limits<double>::infinity();
    const IndexMap* best = &candidates.front();
    for (const IndexMap& map : candidates) {
        const cv::Point2f origin = found[static_cast<std::size_t>(map(0, 0))];
        cv::Point2f along_row = found[static_cast<std::size_t>(map(cols - 1, 0))] - origin;
        cv::Point2f along_col = found[static_cast<std::size_t>(map(0, rows - 1))] - origin;
        const double row_norm =
            std::max(1e-9, std::hypot(double{along_row.x}, double{along_row.y}));
        const double col_norm =
            std::max(1e-9, std::hypot(double{along_col.x}, double{along_col.y}));
        // Cosines with +x and +y: both near 1 for the wanted order.
        const double score = along_row.x / row_norm + along_col.y / col_norm;
        if (score > best_score) {
            best_score = score;
            best = &map;
        }
    }
    std::vector<cv::Point2f> ordered(found.size());
    for (int j = 0; j < rows; ++j) {
        for (int i = 0; i < cols; ++i) {
            ordered[static_cast<std::size_t>(j * cols + i)] =
                found[static_cast<std::size_t>((*best)(i, j))];
        }
    }
    return ordered;
}

// Smallest distance between neighbouring corners, in pixels: it bounds the sub-pixel
// search window, which must stay inside one square.
double smallestCornerSpacing(const std::vector<cv::Point2f>& corners, const ChessboardSpec& spec) {
    double spacing = std::numeric_limits<double>::infinity();
    for (int j = 0; j < spec.rows; ++j) {
        for (int i = 0; i < spec.cols; ++i) {
            const cv::Point2f p = corners[static_cast<std::size_t>(j * spec.cols + i)];
            if (i + 1 < spec.cols) {
                const cv::Point2f d = corners[static_cast<std::size_t>(j * spec.cols + i + 1)] - p;
                spacing = std::min(spacing, static_cast<double>(std::hypot(d.x, d.y)));
            }
            if (j + 1 < spec.rows) {
                const cv::Point2f d =
                    corners[static_cast<std::size_t>((j + 1) * spec.cols + i)] - p;
                spacing = std::min(spacing, static_cast<double>(std::hypot(d.x, d.y)));
            }
        }
    }
    return spacing;
}

}  // namespace

std::string validateChessboardSpec(const ChessboardSpec& spec) {
    if (spec.cols < 3 || spec.rows < 3) {
        return "too few corners: the board needs at least 3x3 inner corners, got " +
               std::to_string(spec.cols) + "x" + std::to_string(spec.rows);
    }
    if (spec.cols > 64 || spec.rows > 64) {
        return "at most 64 inner corners per side are supported, got " + std::to_string(spec.cols) +
               "x" + std::to_string(spec.rows);
    }
    if (!(spec.square_mm > 0.0) || !std::isfinite(spec.square_mm)) {
        return "the square size must be a positive number of millimetres";
    }
    return {};
}

ChessboardDetection detectChessboard(const cv::Mat& image, const ChessboardSpec& spec, bool fast) {
    ChessboardDetection result;
    if (const std::string invalid = validateChessboardSpec(spec); !invalid.empty()) {
        result.reason = invalid;
        return result;
    }
    if (image.empty() || image.depth() != CV_8U) {
        result.reason = "the image is empty or not 8-bit";
        return result;
    }
    const cv::Mat gray = toGray(image);
    const cv::Size pattern(spec.cols, spec.rows);
    std::vector<cv::Point2f> corners;
    // Cheapest first: a plain global threshold finds a well-lit board in a few ms and the
    // normalised variant copes with uneven light; the quick check rejects a frame without
    // a board before either. (The adaptive-threshold variant is left out: with a board in
    // view but a wrong corner count it can take tens of seconds.) The sector-based
    // detector copes with strong blur and shading at about a second per frame.
    const int attempts[] = {
        cv::CALIB_CB_FAST_CHECK,
        cv::CALIB_CB_FAST_CHECK | cv::CALIB_CB_NORMALIZE_IMAGE,
    };
    bool found = false;
    for (int flags : attempts) {
        if (!found) {
            found = cv::findChessboardCorners(gray, pattern, corners, flags);
        }
    }
    if (!found && !fast) {
        found = cv::findChessboardCornersSB(gray, pattern, corners, 0);
    }
    if (!found || static_cast<int>(corners.size()) != spec.cornerCount()) {
        result.reason = "chessboard of " + std::to_string(spec.cols) + "x" +
                        std::to_string(spec.rows) + " inner corners not found in the image";
        return result;
    }
    corners = canonicalOrder(corners, spec);
    {
        const double spacing = smallestCornerSpacing(corners, spec);
        const int half_window = std::clamp(static_cast<int>(spacing * 0.3), 2, 11);
        cv::cornerSubPix(
            gray, corners, cv::Size(half_window, half_window), cv::Size(-1, -1),
            cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 60, 0.005));
    }
    result.found = true;
    result.corners = std::move(corners);
    return result;
}

}  // namespace needlesteer::vision
