#include "core/vision/needle_detector.h"

#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/common/angles.h"
#include "tests/core/vision/synthetic_images.h"

namespace needlesteer::vision {
namespace {

constexpr double kPxPerMm = 4.0;

Configuration entry() {
    Configuration q;
    q.position = {40.0, 5.0};
    q.angle_rad = degToRad(90.0);
    return q;
}

double angleAt(double kappa, double depth) {
    return entry().angle_rad + kappa * depth;
}

TEST(NeedleDetector, FindsTheTipOfACurvedNeedleThroughAShadow) {
    const NeedleDetector detector({}, kPxPerMm);
    for (const double kappa : {0.0, 0.004, -0.01}) {
        for (const double depth : {20.0, 60.0, 110.0}) {
            const auto needle = test::arc(entry().position, entry().angle_rad, kappa, depth);
            const cv::Mat img = test::rectifiedPhantom(needle, kPxPerMm, 3);
            const NeedleDetection d = detector.follow(img, entry(), kappa);
            ASSERT_TRUE(d.found())
                << toString(d.failure) << " kappa " << kappa << " depth " << depth;
            EXPECT_LT((d.tip.position - needle.back()).norm(), 0.15)
                << "kappa " << kappa << " depth " << depth;
            EXPECT_LT(std::abs(radToDeg(wrapAngle(d.tip.angle_rad - angleAt(kappa, depth)))), 1.0);
            EXPECT_NEAR(d.visible_length_mm, depth, 1.5);
            EXPECT_GT(d.contrast, 0.3);
            EXPECT_GT(d.end_sharpness, 0.8);
        }
    }
}

TEST(NeedleDetector, MeasuresTheCurvatureAndDoesNotNeedTheRightPrior) {
    const NeedleDetector detector({}, kPxPerMm);
    const double kappa = 0.012;
    const auto needle = test::arc(entry().position, entry().angle_rad, kappa, 70.0);
    const cv::Mat img = test::rectifiedPhantom(needle, kPxPerMm, 5);
    const NeedleDetection d = detector.follow(img, entry(), 0.0);  // prior says straight
    ASSERT_TRUE(d.found()) << toString(d.failure);
    EXPECT_NEAR(d.measured_curvature_per_mm, kappa, 0.003);
    EXPECT_LT((d.tip.position - needle.back()).norm(), 0.15);
    EXPECT_LT(std::abs(radToDeg(wrapAngle(d.tip.angle_rad - angleAt(kappa, 70.0)))), 1.0);
}

TEST(NeedleDetector, StartsFromAPointOnTheShaft) {
    const NeedleDetector detector({}, kPxPerMm);
    const double kappa = 0.004;
    const auto needle = test::arc(entry().position, entry().angle_rad, kappa, 90.0);
    const cv::Mat img = test::rectifiedPhantom(needle, kPxPerMm, 9);
    // A start 20 mm behind the tip and 1.2 mm to the side of the shaft.
    Configuration start;
    start.position = needle[140] + Eigen::Vector2d(1.2, 0.0);
    start.angle_rad = angleAt(kappa, 70.0);
    const NeedleDetection d = detector.follow(img, start, kappa);
    ASSERT_TRUE(d.found()) << toString(d.failure);
    EXPECT_LT((d.tip.position - needle.back()).norm(), 0.15);
    EXPECT_NEAR(d.visible_length_mm, 20.0, 1.0);
}

TEST(NeedleDetector, SeesNoNeedleWhereThereIsNone) {
    const NeedleDetector detector({}, kPxPerMm);
    const cv::Mat empty = test::rectifiedPhantom({}, kPxPerMm, 4);
    EXPECT_EQ(detector.follow(empty, entry(), 0.0).failure, DetectionFailure::NoNeedleAtStart);
    // A needle elsewhere is not this needle.
    const auto other = test::arc({80.0, 5.0}, entry().angle_rad, 0.0, 50.0);
    EXPECT_EQ(detector.follow(test::rectifiedPhantom(other, kPxPerMm, 4), entry(), 0.0).failure,
              DetectionFailure::NoNeedleAtStart);
    // A needle just entering (2 mm) is a streak too short to be told from a bubble.
    const auto stub = test::arc(entry().position, entry().angle_rad, 0.0, 2.0);
    EXPECT_EQ(detector.follow(test::rectifiedPhantom(stub, kPxPerMm, 4), entry(), 0.0).failure,
              DetectionFailure::TooShort);
}

TEST(NeedleDetector, GivesNoTipWhenTheNeedleLeavesTheImage) {
    const NeedleDetector detector({}, kPxPerMm);
    // Down to y = 160 mm in a 150 mm tall image: the tip is out of view.
    const auto needle = test::arc(entry().position, entry().angle_rad, 0.0, 155.0);
    const NeedleDetection d =
        detector.follow(test::rectifiedPhantom(needle, kPxPerMm, 6), entry(), 0.0);
    EXPECT_EQ(d.failure, DetectionFailure::LeavesImage);
    EXPECT_FALSE(d.found());
}

// A region is read as the whole image: a needle running out of it leaves the image (never a
// tip at the region's edge), one inside it is found as in the whole image, and a region
// outside the image is refused.
TEST(NeedleDetector, ReadsOnlyItsRegionAndItsEdgeIsTheImagesEdge) {
    const NeedleDetector detector({}, kPxPerMm);
    const auto needle = test::arc(entry().position, entry().angle_rad, 0.0, 80.0);
    const cv::Mat img = test::rectifiedPhantom(needle, kPxPerMm, 8);
    const NeedleDetection whole = detector.follow(img, entry(), 0.0);
    ASSERT_TRUE(whole.found());
    // Down to 50 mm of the 85 mm the needle reaches: it runs out of the region.
    const cv::Rect short_region(100, 0, 120, static_cast<int>(50.0 * kPxPerMm));
    const NeedleDetection cut = detector.follow(img, entry(), 0.0, short_region);
    EXPECT_EQ(cut.failure, DetectionFailure::LeavesImage);
    // A region holding the needle with room to spare gives the whole image's tip exactly.
    const cv::Rect holding(100, 0, 120, static_cast<int>(95.0 * kPxPerMm));
    const NeedleDetection inside = detector.follow(img, entry(), 0.0, holding);
    ASSERT_TRUE(inside.found()) << toString(inside.failure);
    EXPECT_EQ(inside.tip.position, whole.tip.position);
    EXPECT_EQ(inside.tip.angle_rad, whole.tip.angle_rad);
    EXPECT_EQ(detector.follow(img, entry(), 0.0, cv::Rect(-500, -500, 100, 100)).failure,
              DetectionFailure::BadInput);
}

TEST(NeedleDetector, ADarkSpeckJustBeyondTheTipDoesNotExtendTheNeedle) {
    const NeedleDetector detector({}, kPxPerMm);
    const auto needle = test::arc(entry().position, entry().angle_rad, 0.0, 40.0);
    cv::Mat img = test::rectifiedPhantom(needle, kPxPerMm, 7);
    // A bubble of 0.8 mm on the needle's axis, 0.8 mm beyond the tip.
    cv::circle(img, cv::Point(static_cast<int>(40.0 * kPxPerMm), static_cast<int>(46.2 * kPxPerMm)),
               static_cast<int>(0.4 * kPxPerMm), cv::Scalar(80), cv::FILLED, cv::LINE_AA);
    const NeedleDetection d = detector.follow(img, entry(), 0.0);
    ASSERT_TRUE(d.found());
    EXPECT_LT((d.tip.position - needle.back()).norm(), 0.2);
}

TEST(NeedleDetector, AStepEdgeIsNotANeedle) {
    // A dark obstacle whose edge runs down from the entry: one side dark, one side light.
    const NeedleDetector detector({}, kPxPerMm);
    cv::Mat img(600, 400, CV_8UC1, cv::Scalar(190));
    cv::rectangle(img, cv::Point(0, 0), cv::Point(static_cast<int>(40 * kPxPerMm), 599),
                  cv::Scalar(70), cv::FILLED);
    cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
    EXPECT_FALSE(detector.follow(img, entry(), 0.0).found());
}

TEST(NeedleDetector, RefusesBadInput) {
    const NeedleDetector detector({}, kPxPerMm);
    EXPECT_EQ(detector.follow(cv::Mat(), entry(), 0.0).failure, DetectionFailure::BadInput);
    EXPECT_EQ(detector.follow(cv::Mat(10, 10, CV_8UC3), entry(), 0.0).failure,
              DetectionFailure::BadInput);
    Configuration nan = entry();
    nan.position.x() = std::nan("");
    EXPECT_EQ(detector.follow(cv::Mat(600, 400, CV_8UC1, cv::Scalar(190)), nan, 0.0).failure,
              DetectionFailure::BadInput);
}

}  // namespace
}  // namespace needlesteer::vision
