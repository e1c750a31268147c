#include <gtest/gtest.h>

#include <cmath>

#include "core/common/angles.h"
#include "core/needle/bevel_tip_needle.h"
#include "core/needle/unicycle_model.h"

namespace needlesteer {
namespace {

TEST(EffectiveCurvature, IsTheLinearLawOfEquationTwo) {
    EXPECT_DOUBLE_EQ(effectiveCurvature(0.004, 0.0, 1), 0.004);
    EXPECT_DOUBLE_EQ(effectiveCurvature(0.004, 0.25, 1), 0.003);
    EXPECT_DOUBLE_EQ(effectiveCurvature(0.004, 0.25, -1), -0.003);
    EXPECT_DOUBLE_EQ(effectiveCurvature(0.004, 1.0, 1), 0.0);
    EXPECT_DOUBLE_EQ(effectiveCurvature(0.004, 1.5, 1), 0.0);  // DC is clamped to [0, 1]
}

TEST(PlanarUnicycle, StraightAndQuarterCircle) {
    Configuration start;
    start.position = {40.0, 5.0};
    start.angle_rad = kPi / 2.0;  // pointing down the image
    PlanarUnicycle straight(start, 0.0);
    straight.advanceTo(30.0, 0.0);
    EXPECT_NEAR(straight.tip().position.x(), 40.0, 1e-12);
    EXPECT_NEAR(straight.tip().position.y(), 35.0, 1e-12);

    // Radius 100 mm, a quarter turn: kappa > 0 turns from +x towards +y, so a needle heading
    // down (+y) turns towards -x and ends heading -x, 100 mm down and 100 mm to the left.
    PlanarUnicycle arc(start, 0.0);
    const double quarter = 0.5 * kPi * 100.0;
    arc.advanceTo(quarter / 2.0, 0.01);  // in two pieces: the arcs join exactly
    arc.advanceTo(quarter, 0.01);
    EXPECT_NEAR(arc.tip().position.x(), -60.0, 1e-9);
    EXPECT_NEAR(arc.tip().position.y(), 105.0, 1e-9);
    EXPECT_NEAR(arc.tip().angle_rad, kPi, 1e-12);
    EXPECT_NEAR(arc.depthMm(), quarter, 1e-12);
}

TEST(PlanarUnicycle, NeverMovesBackwards) {
    PlanarUnicycle model(Configuration{}, 10.0);
    model.advanceTo(5.0, 0.01);
    EXPECT_EQ(model.depthMm(), 10.0);
    EXPECT_EQ(model.tip().position, Eigen::Vector2d(0.0, 0.0));
}

TEST(BevelTipNeedle, InsertionFollowsAnArcInTheBevelPlane) {
    BevelTipNeedle needle;  // heading +x, bevel towards +y
    const double kappa = 0.02;
    for (int i = 0; i < 100; ++i) {
        needle.insert(0.5, kappa);
    }
    // 50 mm of a 50 mm radius circle: turned by 1 rad.
    EXPECT_NEAR(needle.position().x(), 50.0 * std::sin(1.0), 1e-9);
    EXPECT_NEAR(needle.position().y(), 50.0 * (1.0 - std::cos(1.0)), 1e-9);
    EXPECT_NEAR(needle.position().z(), 0.0, 1e-12);
    EXPECT_NEAR(std::atan2(needle.heading().y(), needle.heading().x()), 1.0, 1e-12);
}

TEST(BevelTipNeedle, HalfTurnOfSpinInvertsTheBendingSide) {
    BevelTipNeedle needle;
    needle.spin(kPi);
    needle.insert(10.0, 0.02);
    EXPECT_LT(needle.position().y(), -0.9);
    EXPECT_NEAR(needle.position().z(), 0.0, 1e-12);
    BevelTipNeedle quarter;
    quarter.spin(kPi / 2.0);  // bevel now towards +z: bends out of the x-y plane
    quarter.insert(10.0, 0.02);
    EXPECT_NEAR(quarter.position().y(), 0.0, 1e-12);
    EXPECT_GT(quarter.position().z(), 0.9);
}

TEST(BevelTipNeedle, SpinningWhileInsertingIsNearlyStraight) {
    // One full turn per 0.5 mm of insertion (omega >> nu): the path is a helix of torsion
    // tau = 2 pi / 0.5 mm and a radius of kappa / (kappa^2 + tau^2) = 0.13 um, whose axis leans
    // from the initial heading by atan(kappa / tau). Over 50 mm the tip drifts by
    // 50 kappa / tau = 0.08 mm sideways, where without spin it would be 25 mm off.
    BevelTipNeedle needle;
    const double kappa = 0.02;
    const int steps_per_turn = 200;
    for (int turn = 0; turn < 100; ++turn) {
        for (int i = 0; i < steps_per_turn; ++i) {
            needle.spin(2.0 * kPi / steps_per_turn);
            needle.insert(0.5 / steps_per_turn, kappa);
        }
    }
    EXPECT_NEAR(needle.position().x(), 50.0, 1e-3);
    const double tau = 2.0 * kPi / 0.5;
    EXPECT_NEAR(std::hypot(needle.position().y(), needle.position().z()),
                50.0 * std::atan(kappa / tau), 2e-3);
}

TEST(BevelTipNeedle, DutyCyclingGivesTheLinearCurvatureLaw) {
    // DC = 0.25: a quarter of each millimetre inserted while making one full turn, the rest
    // pure insertion. The mean curvature must be kappa (1 - DC) (equation (2)).
    const double kappa = 0.01;
    const double dc = 0.25;
    BevelTipNeedle needle;
    const int cycles = 40;
    for (int c = 0; c < cycles; ++c) {
        const int rot_steps = 250;
        for (int i = 0; i < rot_steps; ++i) {
            needle.spin(2.0 * kPi / rot_steps);
            needle.insert(dc / rot_steps, kappa);
        }
        needle.insert(1.0 - dc, kappa);
    }
    const double turned = std::atan2(needle.heading().y(), needle.heading().x());
    EXPECT_NEAR(turned / cycles, kappa * (1.0 - dc), 2e-5);
}

}  // namespace
}  // namespace needlesteer
