#include "core/vision/tip_kalman_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "core/common/angles.h"

namespace needlesteer::vision {
namespace {

Configuration at(double x, double y, double deg) {
    Configuration q;
    q.position = {x, y};
    q.angle_rad = degToRad(deg);
    return q;
}

Eigen::Matrix3d diag(double mm, double deg) {
    return Eigen::Vector3d(mm * mm, mm * mm, std::pow(degToRad(deg), 2)).asDiagonal();
}

TEST(TipKalmanFilter, PredictsAlongTheArcOfTheInsertionModel) {
    TipKalmanFilter filter;
    filter.reset(at(0.0, 0.0, 0.0), diag(0.1, 1.0));
    // A quarter circle of radius 50 mm in 10 steps: kappa = 0.02, total length 25 pi.
    const double kappa = 0.02;
    const double length = 0.5 * kPi / kappa;
    for (int i = 0; i < 10; ++i) {
        filter.predict(length / 10.0, kappa);
    }
    // Turning from +x towards +y (positive curvature) ends at (50, 50) heading +y.
    EXPECT_NEAR(filter.state().position.x(), 50.0, 1e-9);
    EXPECT_NEAR(filter.state().position.y(), 50.0, 1e-9);
    EXPECT_NEAR(filter.state().angle_rad, 0.5 * kPi, 1e-12);
    // Straight line limit.
    TipKalmanFilter straight;
    straight.reset(at(1.0, 2.0, 30.0), diag(0.1, 1.0));
    straight.predict(10.0, 0.0);
    EXPECT_NEAR(straight.state().position.x(), 1.0 + 10.0 * std::cos(degToRad(30.0)), 1e-9);
    EXPECT_NEAR(straight.state().position.y(), 2.0 + 10.0 * std::sin(degToRad(30.0)), 1e-9);
}

TEST(TipKalmanFilter, UncertaintyGrowsWithInsertionAndShrinksWithMeasurement) {
    TipKalmanFilter filter;
    filter.reset(at(0.0, 0.0, 90.0), diag(0.1, 1.0));
    const double before = filter.covariance().trace();
    filter.predict(5.0, 0.004);
    const double predicted = filter.covariance().trace();
    EXPECT_GT(predicted, before);
    // Along the heading (+y) the depth increment's error dominates the growth.
    EXPECT_GT(filter.covariance()(1, 1), filter.covariance()(0, 0));
    filter.update(filter.state(), diag(0.05, 0.5));
    EXPECT_LT(filter.covariance().trace(), predicted);
    // Stays symmetric positive definite.
    const Eigen::Matrix3d p = filter.covariance();
    EXPECT_TRUE(p.isApprox(p.transpose()));
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(p).eigenvalues().minCoeff(), 0.0);
}

TEST(TipKalmanFilter, WrapsTheAngleInnovation) {
    TipKalmanFilter filter;
    filter.reset(at(0.0, 0.0, 179.0), diag(0.1, 2.0));
    // -179 degrees is 2 degrees away, not 358.
    EXPECT_LT(filter.mahalanobis2(at(0.0, 0.0, -179.0), diag(0.1, 2.0)), 1.0);
    filter.update(at(0.0, 0.0, -179.0), diag(0.1, 2.0));
    EXPECT_NEAR(std::abs(radToDeg(filter.state().angle_rad)), 180.0, 1.01);
}

TEST(TipKalmanFilter, LearnsTheCurvatureTheTissueReallyHas) {
    // The plan expects kappa = 0.004 but the tissue curves at 0.006: measured tips on the
    // true arc teach the filter the difference.
    TipKalmanFilter filter;
    const Configuration start = at(40.0, 5.0, 90.0);
    filter.reset(start, diag(0.1, 1.0));
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 1.0);
    const double truth = 0.006;
    double late_squared_error = 0.0;
    for (int k = 1; k <= 200; ++k) {
        const double s = 0.5 * k;
        filter.predict(0.5, 0.004);
        const double phi = start.angle_rad + truth * s;
        Configuration z;
        z.position = start.position + Eigen::Vector2d(std::sin(phi) - std::sin(start.angle_rad),
                                                      std::cos(start.angle_rad) - std::cos(phi)) /
                                          truth;
        const Eigen::Vector2d exact = z.position;
        z.position += 0.08 * Eigen::Vector2d(noise(rng), noise(rng));
        z.angle_rad = phi + degToRad(0.4) * noise(rng);
        filter.update(z, diag(0.1, 0.6));
        if (k > 100) {
            late_squared_error += (filter.state().position - exact).squaredNorm();
        }
    }
    EXPECT_NEAR(0.004 + filter.curvatureError(), truth, 0.0006);
    // Once learnt, the filter follows the true arc more closely than one measurement does
    // (0.08 mm per axis, 0.11 mm in the plane).
    EXPECT_LT(std::sqrt(late_squared_error / 100.0), 0.08);
}

}  // namespace
}  // namespace needlesteer::vision
