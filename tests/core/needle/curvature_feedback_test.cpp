#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/common/angles.h"
#include "core/needle/click_heading_fusion.h"
#include "core/needle/curvature_ratio_estimator.h"

namespace needlesteer {
namespace {

// A needle that curves at 0.875 of the commanded curvature, its heading seen with 0.3 deg of
// noise every 0.1 mm: the fit recovers the ratio to within a percent.
TEST(CurvatureRatioEstimator, RecoversTheRatioFromNoisyHeadings) {
    CurvatureRatioEstimator fit;
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, degToRad(0.3));
    const double commanded = 0.003;  // 1/mm
    double heading = degToRad(92.0);
    EXPECT_FALSE(fit.ratio().has_value());
    for (int i = 0; i < 600; ++i) {  // 60 mm
        fit.addCommanded(0.1, commanded);
        heading += 0.875 * commanded * 0.1;
        fit.addObservation(heading + noise(rng));
    }
    ASSERT_TRUE(fit.ratio().has_value());
    EXPECT_NEAR(*fit.ratio(), 0.875, 0.01);
}

// The ratio the plans use changes only when the fit has moved by more than 2 %: once to the
// needle's 0.875, then not again while the fit stays within it.
TEST(CurvatureRatioEstimator, TheRatioInForceChangesOnlyWhenTheFitMoves) {
    CurvatureRatioEstimator fit;
    EXPECT_EQ(fit.ratioInForce(), 1.0);
    const double commanded = 0.003;
    double heading = degToRad(92.0);
    int changes = 0;
    for (int i = 0; i < 600; ++i) {
        fit.addCommanded(0.1, commanded);
        heading += 0.875 * commanded * 0.1;
        if (const auto r = fit.observe(heading)) {
            ++changes;
            EXPECT_EQ(*r, fit.ratioInForce());
        }
    }
    EXPECT_GE(changes, 1);
    EXPECT_LE(changes, 3);
    EXPECT_NEAR(fit.ratioInForce(), 0.875, 0.021);
    EXPECT_EQ(fit.samples(), 600);
}

TEST(CurvatureRatioEstimator, SaysNothingUntilTheCommandedTurnSpansEnough) {
    CurvatureRatioEstimator fit;
    for (int i = 0; i < 100; ++i) {  // 10 mm at 0.001/mm: 0.01 rad, below the 0.03 needed
        fit.addCommanded(0.1, 0.001);
        fit.addObservation(0.0001 * i);
    }
    EXPECT_FALSE(fit.ratio().has_value());
    EXPECT_EQ(fit.samples(), 100);
}

TEST(CurvatureRatioEstimator, AFitOutsideThePlausibleRangeIsNotReported) {
    CurvatureRatioEstimator fit;
    for (int i = 0; i < 100; ++i) {
        fit.addCommanded(1.0, 0.004);
        fit.addObservation(-0.004 * i);  // turning the other way: ratio -1
    }
    EXPECT_FALSE(fit.ratio().has_value());
}

// A straight needle from (0, 0) to (0, 40), heading +90 deg; the click says 95 deg (5 deg
// off, sigma 3 deg), the chord says 90 deg with sigma sqrt(2) 0.5 / 40 rad = 1.01 deg: by
// their inverse variances the fused heading is 95 - 5 * 0.90 = 90.5 deg.
TEST(ClickHeadingFusion, TheChordFromTheLastKnownPointCorrectsTheDraggedHeading) {
    ClickHeadingFusion fusion({0.0, 0.0});
    fusion.addCommanded(40.0, 0.0);
    Configuration click;
    click.position = {0.0, 40.0};
    click.angle_rad = degToRad(95.0);
    const Configuration fused = fusion.fuse(click);
    EXPECT_EQ(fused.position, click.position);
    EXPECT_NEAR(radToDeg(fused.angle_rad), 90.51, 0.02);
}

// On an arc of curvature k the end heading is the chord's plus half the turn.
TEST(ClickHeadingFusion, OnAnArcTheEndHeadingIsTheChordPlusHalfTheTurn) {
    const double k = 0.004;
    const double s = 50.0;
    // Arc from the origin heading +x: end at (sin(ks)/k, (1 - cos(ks))/k), heading ks.
    Configuration click;
    click.position = {std::sin(k * s) / k, (1.0 - std::cos(k * s)) / k};
    click.angle_rad = k * s;  // an exact click: fusion must not move it
    ClickHeadingFusion fusion({0.0, 0.0});
    fusion.addCommanded(s, k);
    EXPECT_NEAR(fusion.fuse(click).angle_rad, k * s, 1e-9);
}

TEST(ClickHeadingFusion, AShortChordLeavesTheClickAsItIs) {
    ClickHeadingFusion fusion({0.0, 0.0});
    Configuration click;
    click.position = {0.0, 3.0};
    click.angle_rad = 1.0;
    EXPECT_EQ(fusion.fuse(click).angle_rad, 1.0);
}

}  // namespace
}  // namespace needlesteer
