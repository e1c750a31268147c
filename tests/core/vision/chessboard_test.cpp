#include "core/vision/chessboard.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "tests/core/vision/synthetic_images.h"

namespace needlesteer::vision {
namespace {

using test::apply;
using test::chessboardImage;
using test::scaledView;

double maxCornerError(const ChessboardDetection& d, const ChessboardSpec& spec,
                      const Eigen::Matrix3d& board_to_image) {
    double worst = 0.0;
    for (int k = 0; k < spec.cornerCount(); ++k) {
        const Eigen::Vector2d truth = apply(board_to_image, spec.cornerInBoard(k));
        const cv::Point2f p = d.corners[static_cast<std::size_t>(k)];
        worst = std::max(worst, (Eigen::Vector2d(p.x, p.y) - truth).norm());
    }
    return worst;
}

TEST(Chessboard, FindsEveryInnerCornerToSubPixelAccuracy) {
    const ChessboardSpec spec{9, 6, 10.0};
    const Eigen::Matrix3d view = scaledView(3.7, {300.3, 150.6}, 0.05);
    const ChessboardDetection d = detectChessboard(chessboardImage(spec, view), spec);
    ASSERT_TRUE(d.found) << d.reason;
    ASSERT_EQ(d.corners.size(), 54U);
    EXPECT_LT(maxCornerError(d, spec, view), 0.15);  // pixels
}

TEST(Chessboard, OrdersCornersFromTheTopLeftEvenWhenTheBoardIsUpsideDown) {
    const ChessboardSpec spec{7, 5, 12.0};
    // Rotated by 180 degrees: the board's own first corner is now bottom-right.
    const Eigen::Matrix3d view = scaledView(3.5, {900.0, 550.0}, 3.14159265358979);
    const ChessboardDetection d = detectChessboard(chessboardImage(spec, view), spec);
    ASSERT_TRUE(d.found) << d.reason;
    // The first corner is the top-left one in the image, rows run to the right and
    // columns downwards.
    const cv::Point2f first = d.corners.front();
    const cv::Point2f row_end = d.corners[static_cast<std::size_t>(spec.cols - 1)];
    const cv::Point2f col_end = d.corners[static_cast<std::size_t>((spec.rows - 1) * spec.cols)];
    EXPECT_GT(row_end.x - first.x, 0.9 * 6 * 12.0 * 3.5);
    EXPECT_NEAR(row_end.y, first.y, 2.0);
    EXPECT_GT(col_end.y - first.y, 0.9 * 4 * 12.0 * 3.5);
    // It is the image position of the board corner (cols-1, rows-1) of the drawing.
    const Eigen::Vector2d expected = apply(view, spec.cornerInBoard(spec.cornerCount() - 1));
    EXPECT_NEAR(first.x, expected.x(), 0.2);
    EXPECT_NEAR(first.y, expected.y(), 0.2);
}

TEST(Chessboard, ReportsABoardThatIsNotThere) {
    const ChessboardSpec spec{9, 6, 10.0};
    const cv::Mat blank(720, 1280, CV_8UC3, cv::Scalar(120, 130, 140));
    const ChessboardDetection d = detectChessboard(blank, spec);
    EXPECT_FALSE(d.found);
    EXPECT_NE(d.reason.find("not found"), std::string::npos);
    // A board with another corner count is not this board (the quick detector only: the
    // thorough one spends a second to say the same).
    const cv::Mat image = chessboardImage(spec, scaledView(3.0, {300.0, 200.0}));
    EXPECT_FALSE(detectChessboard(image, ChessboardSpec{8, 6, 10.0}, true).found);
}

TEST(Chessboard, RefusesBoardsWithTooFewCornersAndBadImages) {
    EXPECT_NE(validateChessboardSpec({2, 6, 10.0}).find("too few corners"), std::string::npos);
    EXPECT_NE(validateChessboardSpec({9, 6, 0.0}).find("square size"), std::string::npos);
    EXPECT_TRUE(validateChessboardSpec({3, 3, 1.0}).empty());
    const ChessboardDetection d = detectChessboard(cv::Mat(), {9, 6, 10.0});
    EXPECT_FALSE(d.found);
    EXPECT_FALSE(d.reason.empty());
    const ChessboardDetection small = detectChessboard(cv::Mat(100, 100, CV_8UC1), {2, 2, 10.0});
    EXPECT_NE(small.reason.find("too few corners"), std::string::npos);
}

}  // namespace
}  // namespace needlesteer::vision
