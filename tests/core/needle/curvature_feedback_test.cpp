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
    CurvatureRatioSettings settings;
    settings.heading_error_rad = degToRad(0.3);  // the noise below: the prior weighs 1.5 %
    CurvatureRatioEstimator fit(settings);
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

// The ratio the plans use changes only when the fit has moved by more than 2 %: towards the
// needle's 0.875, then not again while the fit stays within it.
TEST(CurvatureRatioEstimator, TheRatioInForceChangesOnlyWhenTheFitMoves) {
    CurvatureRatioSettings settings;
    settings.heading_error_rad = degToRad(0.3);
    CurvatureRatioEstimator fit(settings);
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
    // The estimate walks from 1 towards 0.875 as the turn grows (the shrinkage), each change
    // more than 2 %: at least one, at most 12.5 / 2 = 6.
    EXPECT_GE(changes, 1);
    EXPECT_LE(changes, 6);
    EXPECT_NEAR(fit.ratioInForce(), 0.875, 0.021);
    EXPECT_EQ(fit.samples(), 600);
}

// The fit is shrunk towards the identification by the variances (header): with the default
// 0.01 rad heading error and a prior sd of 0.15, a needle curving 1.46 times kappa_max seen
// over 0.0301 rad of commanded turn gives sd_fit = sqrt(2) 0.01 / 0.0301 = 0.470,
// w = 0.0225 / (0.0225 + 0.2208) = 0.0925 and r = 1 + 0.0925 * 0.46 = 1.0426; over 0.5 rad
// sd_fit = 0.0283, w = 0.966 and r = 1.444.
TEST(CurvatureRatioEstimator, AShortTurnMovesTheRatioLittleALongOneMuch) {
    const double commanded = 0.01;  // 1/mm, exact headings
    auto fitOver = [&](double turn_rad) {
        CurvatureRatioEstimator fit;
        const int steps = 200;
        for (int i = 0; i <= steps; ++i) {
            fit.addCommanded(i == 0 ? 0.0 : turn_rad / commanded / steps, commanded);
            fit.addObservation(1.46 * turn_rad * i / steps);
        }
        return fit.ratio();
    };
    const auto short_turn = fitOver(0.0301);  // just over the 0.03 the fit needs
    ASSERT_TRUE(short_turn.has_value());
    EXPECT_NEAR(*short_turn, 1.0426, 2e-4);
    const auto long_turn = fitOver(0.5);
    ASSERT_TRUE(long_turn.has_value());
    EXPECT_NEAR(*long_turn, 1.0 + 0.46 * 0.0225 / (0.0225 + 2.0 * 0.0001 / 0.25), 1e-6);
    EXPECT_NEAR(*long_turn, 1.444, 1e-3);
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
