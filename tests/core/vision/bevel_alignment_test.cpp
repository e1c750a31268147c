#include "core/vision/bevel_alignment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "core/common/angles.h"

namespace needlesteer::vision {
namespace {

constexpr double kKappa = 0.004;  // 1/mm: a radius of 250 mm

// kappa cos(theta + phi) at the offsets, each times (1 + relative_noise N(0, 1)).
std::vector<RolledInsertion> seen(double phi_deg, const std::vector<double>& offsets_deg,
                                  double relative_noise = 0.0, unsigned seed = 1) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<RolledInsertion> out;
    for (double t : offsets_deg) {
        const double k = kKappa * std::cos(degToRad(t + phi_deg));
        out.push_back({t, k * (1.0 + relative_noise * n(rng))});
    }
    return out;
}

const std::vector<double> kOffsets = {-20.0, -10.0, 0.0, 10.0, 20.0};

std::string refusal(const std::vector<RolledInsertion>& insertions,
                    const BevelAlignmentOptions& options = {}) {
    try {
        (void)alignBevel(insertions, options);
    } catch (const InvalidBevelData& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(BevelAlignment, RecoversTheMisalignmentExactlyWithoutNoise) {
    for (double phi : {-30.0, -7.0, 0.0, 3.0, 12.5}) {
        const BevelAlignment fit = alignBevel(seen(phi, kOffsets));
        ASSERT_TRUE(fit.valid) << fit.reason;
        EXPECT_NEAR(fit.misalignment_deg, phi, 1e-9);
        EXPECT_NEAR(fit.correction_deg, -phi, 1e-9);
        EXPECT_NEAR(fit.kappa_per_mm, kKappa, 1e-12);
        EXPECT_NEAR(fit.a_per_mm, kKappa * std::cos(degToRad(phi)), 1e-12);
        EXPECT_NEAR(fit.b_per_mm, -kKappa * std::sin(degToRad(phi)), 1e-12);
        EXPECT_LT(fit.rms_residual_per_mm, 1e-12);
        ASSERT_EQ(fit.residuals_per_mm.size(), 5U);
        EXPECT_NEAR(fit.seenKappaAt(-phi), kKappa, 1e-12);  // the peak is at theta = -phi
    }
}

TEST(BevelAlignment, RecoversThreeDegreesWithinOneDegreeFromHalfAPercentNoise) {
    // 0.5 % curvature noise per insertion (a 120 mm tracked pure insertion's circle fit): over
    // 20 seeds the misalignment is within 1 deg, and its standard error says about as much.
    double worst = 0.0;
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const BevelAlignment fit = alignBevel(seen(3.0, kOffsets, 0.005, seed));
        ASSERT_TRUE(fit.valid) << fit.reason;
        worst = std::max(worst, std::abs(fit.misalignment_deg - 3.0));
        EXPECT_NEAR(fit.kappa_per_mm, kKappa, 0.01 * kKappa);
        EXPECT_GT(fit.misalignment_sigma_deg, 0.0);
        EXPECT_LT(fit.misalignment_sigma_deg, 1.5);
        EXPECT_NEAR(fit.rms_residual_per_mm, 0.005 * kKappa, 0.005 * kKappa);
    }
    EXPECT_LT(worst, 1.0);
}

TEST(BevelAlignment, UsesTheMagnitudeOfTheSeenCurvature) {
    // A bevel on the other side bends the other way: the same |kappa| cos(theta + phi).
    std::vector<RolledInsertion> runs = seen(-5.0, kOffsets);
    runs[1].kappa_per_mm = -runs[1].kappa_per_mm;
    runs[3].kappa_per_mm = -runs[3].kappa_per_mm;
    const BevelAlignment fit = alignBevel(runs);
    ASSERT_TRUE(fit.valid) << fit.reason;
    EXPECT_NEAR(fit.misalignment_deg, -5.0, 1e-9);
}

TEST(BevelAlignment, ThreeOffsetsAreEnough) {
    const BevelAlignment fit = alignBevel(seen(4.0, {-15.0, 0.0, 15.0}));
    ASSERT_TRUE(fit.valid) << fit.reason;
    EXPECT_NEAR(fit.misalignment_deg, 4.0, 1e-9);
}

TEST(BevelAlignment, RefusesFewerThanThreeInsertions) {
    EXPECT_EQ(refusal(seen(3.0, {-10.0, 10.0})),
              "bevel alignment: 2 pure insertion(s), expected at least 3 at different roll "
              "offsets (two for the cosine, one more for its residual)");
    EXPECT_NE(refusal({}).find("0 pure insertion(s)"), std::string::npos);
}

TEST(BevelAlignment, RefusesOffsetsSpanningLessThanTenDegrees) {
    EXPECT_EQ(refusal(seen(3.0, {-4.0, 0.0, 4.0})),
              "bevel alignment: the roll offsets span 8 deg, expected at least 10 deg (closer "
              "offsets cannot tell the cosine's peak)");
}

TEST(BevelAlignment, RefusesNumbersThatAreNotFinite) {
    std::vector<RolledInsertion> runs = seen(3.0, kOffsets);
    runs[2].kappa_per_mm = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(refusal(runs),
              "bevel alignment: insertion 3: expected a finite roll offset and curvature, got "
              "0 deg, nan 1/mm");
    runs = seen(3.0, kOffsets);
    runs[0].roll_offset_deg = std::numeric_limits<double>::infinity();
    EXPECT_NE(refusal(runs).find("insertion 1: expected a finite roll offset"), std::string::npos);
}

TEST(BevelAlignment, RefusesOffsetsBeyondTheCosinesHalfPeriod) {
    EXPECT_NE(refusal(seen(0.0, {-100.0, 0.0, 10.0}))
                  .find("roll offset -100 deg, expected one "
                        "in [-90, 90]"),
              std::string::npos);
}

TEST(BevelAlignment, RefusesANeedleThatDidNotBend) {
    EXPECT_EQ(refusal({{-10.0, 0.0}, {0.0, 0.0}, {10.0, 0.0}}),
              "bevel alignment: every measured curvature is zero: the needle did not bend");
}

TEST(BevelAlignment, RefusesAMisalignmentBeyondFortyFiveDegrees) {
    const BevelAlignment fit = alignBevel(seen(60.0, kOffsets));
    EXPECT_FALSE(fit.valid);
    EXPECT_NEAR(fit.misalignment_deg, 60.0, 1e-9);  // the numbers are still there
    EXPECT_EQ(fit.reason,
              "the bevel is rolled 60 deg in the holder, beyond the 45 deg an alignment "
              "corrects: the needle is mounted wrong (check its bevel side and the holder) -- "
              "remount it and calibrate again");
}

TEST(BevelAlignment, RefusesCurvaturesThatDoNotFollowTheCosine) {
    // One insertion 30 % off: the residual is far beyond 5 % of kappa.
    std::vector<RolledInsertion> runs = seen(3.0, kOffsets);
    runs[4].kappa_per_mm *= 1.3;
    const BevelAlignment fit = alignBevel(runs);
    EXPECT_FALSE(fit.valid);
    EXPECT_GT(fit.rms_residual_per_mm, 0.05 * fit.kappa_per_mm);
    EXPECT_NE(fit.reason.find("the curvatures do not follow kappa cos(theta + phi): RMS residual"),
              std::string::npos)
        << fit.reason;
    EXPECT_NE(fit.reason.find("expected at most 5 %"), std::string::npos) << fit.reason;
}

}  // namespace
}  // namespace needlesteer::vision

namespace needlesteer::vision {
namespace {

// The tracked tip of a 100 mm pure insertion with the bending plane tilted by m: the exact
// projection (an ellipse arc), 1 mm apart, heading +y from (40, 5).
std::vector<Eigen::Vector2d> projectedArc(double kappa, double m_deg) {
    std::vector<Eigen::Vector2d> points;
    const double c = std::cos(degToRad(m_deg));
    for (int i = 0; i <= 100; ++i) {
        const double s = i;
        points.emplace_back(40.0 - c * (1.0 - std::cos(kappa * s)) / kappa,
                            5.0 + std::sin(kappa * s) / kappa);
    }
    return points;
}

TEST(BevelAlignmentFromTrajectories, CorrectsTheProjectionsShapeToAHundredthOfADegree) {
    // kappa 0.005 over 100 mm: the circle fit of the projection bends up to 2 % more than
    // kappa cos m at m = 26 deg, which alone pulls phi = 6 deg towards 0 by several tenths.
    const double kappa = 0.005, phi = 6.0;
    std::vector<std::vector<Eigen::Vector2d>> trajectories;
    std::vector<RolledInsertion> raw;
    for (double t : kOffsets) {
        trajectories.push_back(projectedArc(kappa, t + phi));
        raw.push_back({t, fitInsertionArc(trajectories.back()).kappa_per_mm});
    }
    const double uncorrected = alignBevel(raw).misalignment_deg;
    const BevelAlignmentRuns runs = alignBevelFromTrajectories(kOffsets, trajectories);
    ASSERT_TRUE(runs.alignment.valid) << runs.alignment.reason;
    std::printf("phi 6 deg: %.3f deg from the circle fits alone, %.3f deg corrected\n", uncorrected,
                runs.alignment.misalignment_deg);
    EXPECT_GT(std::abs(uncorrected - phi), 0.3);
    EXPECT_NEAR(runs.alignment.misalignment_deg, phi, 0.01);
    EXPECT_NEAR(runs.alignment.kappa_per_mm, kappa, 1e-3 * kappa);
    EXPECT_EQ(runs.arcs.size(), 5U);
}

TEST(BevelAlignmentFromTrajectories, RefusesMismatchedOffsetsAndNamesABadTrajectory) {
    std::vector<std::vector<Eigen::Vector2d>> trajectories(3, projectedArc(0.004, 0.0));
    EXPECT_THROW((void)alignBevelFromTrajectories({-10.0, 10.0}, trajectories), InvalidBevelData);
    trajectories[1].resize(2);
    try {
        (void)alignBevelFromTrajectories({-10.0, 0.0, 10.0}, trajectories);
        ADD_FAILURE() << "accepted";
    } catch (const InvalidTrajectory& e) {
        EXPECT_EQ(e.index(), 1);
        EXPECT_EQ(std::string(e.what()).rfind("insertion 2: ", 0), 0U) << e.what();
    }
}

}  // namespace
}  // namespace needlesteer::vision
