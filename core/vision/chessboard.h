#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

// The chessboard of section VI-A: "a chess pattern with squares of known size is
// temporarily fixed in the acrylic plane". Its inner corners, found with sub-pixel
// accuracy, are the point correspondences of the metric rectification homography.
namespace needlesteer::vision {

// A board of `cols` x `rows` inner corners (OpenCV's pattern size), squares of `square_mm`.
// Corner (i, j) — column i along the board's first row, row j — lies at
// (i * square_mm, j * square_mm) in the board's own frame.
struct ChessboardSpec {
    int cols = 9;
    int rows = 6;
    double square_mm = 10.0;

    int cornerCount() const { return cols * rows; }
    Eigen::Vector2d cornerInBoard(int index) const {
        return {(index % cols) * square_mm, (index / cols) * square_mm};
    }
};

// Why a board spec cannot be used; empty when it can. A board needs at least 3 x 3 inner
// corners (fewer cannot fix a homography robustly and OpenCV cannot order them), at most
// 64 per side, and a positive finite square size.
std::string validateChessboardSpec(const ChessboardSpec& spec);

struct ChessboardDetection {
    bool found = false;
    // Sub-pixel inner-corner positions in image pixels (OpenCV convention: pixel centres at
    // integer coordinates), row by row, ordered so that the first corner is the one nearest
    // the image's top-left: the board's first row runs left to right and its columns top
    // to bottom in the image (the camera faces the phantom upright, within +-45 degrees).
    std::vector<cv::Point2f> corners;
    std::string reason;  // why not found
};

// Finds the board's inner corners in an 8-bit grey or BGR image and refines them to
// sub-pixel accuracy (cv::findChessboardCorners, or cv::findChessboardCornersSB when the
// classic detector fails, then cv::cornerSubPix with a window sized from the corner
// spacing). `fast` skips the sector-based detector (about a second on a 1280x720 frame
// without a board): for a live preview.
ChessboardDetection detectChessboard(const cv::Mat& image, const ChessboardSpec& spec,
                                     bool fast = false);

}  // namespace needlesteer::vision
