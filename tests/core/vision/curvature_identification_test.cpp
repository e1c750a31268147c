#include "core/vision/curvature_identification.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "tests/core/vision/synthetic_images.h"

namespace needlesteer::vision {
namespace {

std::vector<Eigen::Vector2d> noisyArc(double kappa, double depth, double noise_mm, unsigned seed,
                                      double angle_rad = 1.5707963267948966) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noise_mm);
    auto points = test::arc({40.0, 5.0}, angle_rad, kappa, depth, 1.0);
    for (Eigen::Vector2d& p : points) {
        p += Eigen::Vector2d(noise(rng), noise(rng));
    }
    return points;
}

TEST(CurvatureIdentification, FitsTheArcOfAPureInsertion) {
    // The seed's needle: radius about 250 mm, 120 mm insertions, 0.2 mm tracking noise.
    const InsertionArcFit fit = fitInsertionArc(noisyArc(0.004, 120.0, 0.2, 1));
    EXPECT_NEAR(fit.kappa_per_mm, 0.004, 0.0002);
    // Only the noise across the arc is a residual.
    EXPECT_NEAR(fit.rms_residual_mm, 0.2, 0.03);
    EXPECT_GT(fit.kappa_sigma_per_mm, 0.0);
    EXPECT_LT(fit.kappa_sigma_per_mm, 0.0002);
    EXPECT_FALSE(fit.poor) << fit.flag;
    EXPECT_EQ(fit.points, 121);
}

TEST(CurvatureIdentification, KeepsTheScenarioSignConvention) {
    // Heading down the image (+y), positive curvature turns towards -x (from +x to +y).
    EXPECT_GT(fitInsertionArc(noisyArc(0.01, 80.0, 0.05, 2)).kappa_per_mm, 0.0);
    EXPECT_LT(fitInsertionArc(noisyArc(-0.01, 80.0, 0.05, 2)).kappa_per_mm, 0.0);
    // The same arc walked the other way has the opposite sign.
    auto points = noisyArc(0.01, 80.0, 0.05, 2);
    std::reverse(points.begin(), points.end());
    EXPECT_NEAR(fitInsertionArc(points).kappa_per_mm, -0.01, 0.0005);
    // Exact data, any heading.
    EXPECT_NEAR(fitInsertionArc(test::arc({0, 0}, 2.5, 0.02, 60.0, 1.0)).kappa_per_mm, 0.02, 1e-7);
}

TEST(CurvatureIdentification, CombinesInsertionsIntoKappaMaxWithItsSpread) {
    std::vector<std::vector<Eigen::Vector2d>> insertions;
    const double truths[] = {0.0040, 0.0042, 0.0038, 0.0041, 0.0039};
    for (int i = 0; i < 5; ++i) {
        insertions.push_back(noisyArc(truths[i], 120.0, 0.1, 10 + i));
    }
    const CurvatureIdentification id = identifyCurvature(insertions);
    ASSERT_TRUE(id.valid) << id.reason;
    EXPECT_EQ(id.used, 5);
    EXPECT_NEAR(id.kappa_max_per_mm, 0.0040, 0.0001);
    EXPECT_NEAR(id.std_per_mm, 0.000158, 0.00006);  // the truths' own spread
    ASSERT_EQ(id.insertions.size(), 5U);
}

TEST(CurvatureIdentification, FlagsPoorFits) {
    // Too short to tell the curvature: 15 mm of a 250 mm radius with 0.3 mm noise.
    const InsertionArcFit shallow = fitInsertionArc(noisyArc(0.004, 15.0, 0.3, 3));
    EXPECT_TRUE(shallow.poor);
    EXPECT_NE(shallow.flag.find("uncertain"), std::string::npos);
    // Not one arc: an S-shaped path.
    auto s_shape = test::arc({0, 0}, 0.0, 0.03, 50.0, 1.0);
    const auto second = test::arc(s_shape.back(), 0.03 * 50.0, -0.03, 50.0, 1.0);
    s_shape.insert(s_shape.end(), second.begin() + 1, second.end());
    const InsertionArcFit s = fitInsertionArc(s_shape);
    EXPECT_TRUE(s.poor);
    EXPECT_NE(s.flag.find("rms residual"), std::string::npos);
    // An insertion unlike the others is flagged and left out of the mean.
    std::vector<std::vector<Eigen::Vector2d>> insertions;
    for (int i = 0; i < 4; ++i) {
        insertions.push_back(noisyArc(0.004, 120.0, 0.1, 20 + i));
    }
    insertions.push_back(noisyArc(0.007, 120.0, 0.1, 30));
    const CurvatureIdentification id = identifyCurvature(insertions);
    ASSERT_TRUE(id.valid);
    EXPECT_EQ(id.used, 4);
    EXPECT_TRUE(id.insertions[4].poor);
    EXPECT_NE(id.insertions[4].flag.find("differs from the median"), std::string::npos);
    EXPECT_NEAR(id.kappa_max_per_mm, 0.004, 0.00015);
}

TEST(CurvatureIdentification, RefusesTooFewPoints) {
    try {
        identifyCurvature({noisyArc(0.004, 100.0, 0.1, 1), {{0, 0}, {1, 1}, {2, 3}}});
        FAIL();
    } catch (const InvalidTrajectory& e) {
        EXPECT_NE(std::string(e.what()).find("insertion 2: too few points"), std::string::npos);
        EXPECT_EQ(e.index(), 1);
    }
    EXPECT_THROW(fitInsertionArc(std::vector<Eigen::Vector2d>(10, Eigen::Vector2d(1, 1))),
                 std::invalid_argument);
    const CurvatureIdentification none = identifyCurvature({});
    EXPECT_FALSE(none.valid);
    EXPECT_FALSE(none.reason.empty());
}

}  // namespace
}  // namespace needlesteer::vision
